// Base parameters by numeric rank and exact reconstruction (base_parameters.hpp).
#include "dynamics/base_parameters.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <unordered_set>

#include "model/geometry.hpp"
#include "simplification/cse.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

constexpr double kIndependent = 1e-7;  // relative residual of an independent column
constexpr double kZero = 1e-11;        // relative norm of a zero column

// A portable uniform double in [lo, hi) (the standard distributions are implementation-defined).
double uniform(std::mt19937& e, double lo, double hi) { return lo + (hi - lo) * (e() / 4294967296.0); }

bool has_inexact(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return is_inexact(GiNaC::ex_to<GiNaC::numeric>(e));
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_inexact(e.op(i))) return true;
    return false;
}

// `c` as a fraction with a small denominator when it is one to 1e-11 (a coefficient
// fitted to 1.0000000000002 is 1), else itself.
ex snapped(double c) {
    for (int den = 1; den <= 12; ++den) {
        const double num = std::round(c * den);
        if (std::abs(c * den - num) <= 1e-11 * std::max(1.0, std::abs(c * den)))
            return GiNaC::numeric(static_cast<long>(num), den);
    }
    return GiNaC::numeric(c);
}

double to_double(const ex& e) {
    const ex v = e.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) 
        throw BaseParameterError(std::string("base parameters: a value is not numeric (") +
                                 GiNaC::ex_to<GiNaC::basic>(v).class_name() + ")");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// Y at states with rational sines and cosines, exactly, every model parameter kept a
// symbol: entries[state][i * cols + c].
std::vector<ExVector> exact_samples(const Model& model, const Regressor& r, int states, std::mt19937& rng) {
    const int n = model.dof();
    ExVector all;
    for (const auto& row : r.Y) all.insert(all.end(), row.begin(), row.end());
    const Program p = eliminate_common_subexpressions(all, "base_t", Noise::AlreadyRemoved);
    const auto q = model.q(), qd = model.qd(), qdd = model.qdd();
    auto small_rational = [&](int lo, int hi, int den) {
        return GiNaC::numeric(lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)), den);
    };
    std::vector<ExVector> out;
    for (int s = 0; s < states; ++s) {
        GiNaC::exmap trig, values;
        for (int i = 0; i < n; ++i) {
            // sin, cos = 2t/(1+t²), (1−t²)/(1+t²): a point of the unit circle with rational t.
            GiNaC::numeric t = small_rational(-9, 9, 5);
            if (t.is_zero()) t = GiNaC::numeric(7, 5);
            trig[GiNaC::sin(q[i])] = 2 * t / (1 + t * t);
            trig[GiNaC::cos(q[i])] = (1 - t * t) / (1 + t * t);
            values[q[i]] = small_rational(-9, 9, 7);  // a prismatic coordinate (or a spring's stretch)
            values[qd[i]] = small_rational(-12, 12, 7);
            values[qdd[i]] = small_rational(-15, 15, 7);
        }
        // A coupled joint turning by k q (k an integer, |k| > 1): cos k q + i sin k q =
        // (cos q + i sin q)^k, exactly. (Another multiplier's sin(m q) is taken at q's
        // value, as a prismatic coordinate is.)
        for (const Link& l : model.links) {
            if (!l.joint.mimic || l.joint.type != JointType::Revolute) continue;
            const ex a = trig_angle(l.joint.position());
            if (!GiNaC::is_a<GiNaC::mul>(a) || a.nops() != 2 || !GiNaC::is_a<GiNaC::numeric>(a.op(1))) continue;
            const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(a.op(1));
            if (!k.is_integer() || !trig.count(GiNaC::sin(a.op(0)))) continue;
            const ex z = GiNaC::pow(trig[GiNaC::cos(a.op(0))] + GiNaC::I * trig[GiNaC::sin(a.op(0))], k).expand();
            trig[GiNaC::sin(a)] = GiNaC::imag_part(z);
            trig[GiNaC::cos(a)] = GiNaC::real_part(z);
        }
        for (size_t k = 0; k < p.temps.size(); ++k) {
            const ex v = p.definitions[k].subs(trig, GiNaC::subs_options::no_pattern)
                             .subs(values, GiNaC::subs_options::no_pattern)
                             .expand();
            values[p.temps[k]] = v;
        }
        ExVector row;
        row.reserve(p.outputs.size());
        for (const auto& o : p.outputs)
            row.push_back(o.subs(trig, GiNaC::subs_options::no_pattern).subs(values, GiNaC::subs_options::no_pattern).expand());
        out.push_back(std::move(row));
    }
    return out;
}

// The steps of base_parameters (base_parameters.hpp) on one model's regressor: the
// numeric rank (step 1), each dependent column's coefficients solved exactly or
// fitted (step 2), and verified (step 3), then the base parameters assembled.
class BaseParameterSearch {
public:
    BaseParameterSearch(const Model& model, const Regressor& r)
        : model_(model), r_(r), n_(model.dof()), cols_(static_cast<int>(r.standard.size())) {}

    BaseParameters run() {
        if (n_ == 0 || cols_ == 0) return b_;
        find_independent_columns();
        collect_geometry();
        sample_exactly();
        coefficient_.assign(static_cast<size_t>(nb_), GiNaC::exmap{});
        b_.exact = true;
        for (int d = 0; d < cols_; ++d)
            if (!independent_[d]) relate_dependent_column(d);
        assemble();
        return b_;
    }

private:
    struct GeometrySample {
        std::vector<double> values;  // of `geometry_`
        Eigen::MatrixXd W;           // Y stacked over states there
    };

    // Y stacked over `states_` random states drawn from `e`, the parameters as `values`
    // holds them (its first 3n entries, the state, overwritten).
    Eigen::MatrixXd stacked(std::mt19937& e, std::vector<double>& values) const {
        const int n = n_;
        Eigen::MatrixXd out(states_ * n, cols_);
        for (int s = 0; s < states_; ++s) {
            for (int i = 0; i < n; ++i) {
                const bool prismatic = model_.coordinate(i).type == JointType::Prismatic;
                values[i] = prismatic ? uniform(e, -1.0, 1.0) : uniform(e, -M_PI, M_PI);
                values[n + i] = uniform(e, -2.0, 2.0);
                values[2 * n + i] = uniform(e, -3.0, 3.0);
            }
            const std::vector<double> y = (*Y_)(values);
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < cols_; ++c) out(s * n + i, c) = y[i * cols_ + c];
        }
        return out;
    }

    // The scan's order: link by link; within a link the inertia tensor, then the first
    // moments, then the mass, so that (as in Khalil & Dombre's grouping) a mass or a
    // first moment is what gets grouped into inertias (Izz2 + a2^2 m2), not the reverse
    // (which would divide by the lengths); the joints' own parameters last.
    std::vector<int> scan_order() const {
        std::vector<int> scan;
        for (int c = 0; c < cols_; ++c) {
            const bool starts_link = r_.standard[c].name.rfind("m", 0) == 0 && c + 10 <= cols_ &&
                                     r_.standard[c].name == "m" + std::to_string(r_.standard[c].link + 1);
            if (!starts_link) {
                scan.push_back(c);
                continue;
            }
            for (int k : {4, 5, 6, 7, 8, 9, 1, 2, 3, 0}) scan.push_back(c + k);
            c += 9;
        }
        return scan;
    }

    // 1. Y stacked over random states, random generic parameter values; the
    // independent columns by Gram–Schmidt in scan order.
    void find_independent_columns() {
        for (const auto& v : {model_.q(), model_.qd(), model_.qdd()}) inputs_.insert(inputs_.end(), v.begin(), v.end());
        x_.assign(inputs_.size(), 0.0);
        for (const auto& p : model_.parameters) {
            const double d = p.value ? *p.value : 0.0;
            const double v = d != 0.0 ? d * uniform(rng_, 0.8, 1.25) : uniform(rng_, 0.5, 1.5);
            inputs_.push_back(p.symbol);
            x_.push_back(v);
            generic_[p.symbol] = GiNaC::numeric(v);
        }
        for (const auto& row : r_.Y) all_.insert(all_.end(), row.begin(), row.end());
        Y_.emplace(all_, inputs_);
        states_ = std::max(12, 2 * cols_ / n_ + 6);
        W_ = stacked(rng_, x_);
        for (int c = 0; c < cols_; ++c) largest_ = std::max(largest_, W_.col(c).norm());
        std::vector<Eigen::VectorXd> basis;
        independent_.assign(static_cast<size_t>(cols_), false);
        for (int c : scan_order()) {
            Eigen::VectorXd v = W_.col(c);
            const double norm = v.norm();
            if (norm <= kZero * largest_) continue;
            for (int pass = 0; pass < 2; ++pass)
                for (const auto& u : basis) v -= u.dot(v) * u;
            if (v.norm() <= kIndependent * norm) continue;
            basis.push_back(v / v.norm());
            independent_[c] = true;
        }
        for (int c = 0; c < cols_; ++c)
            if (independent_[c]) b_.independent.push_back(c);
        nb_ = static_cast<int>(b_.independent.size());
        WI_.resize(W_.rows(), nb_);
        for (int k = 0; k < nb_; ++k) WI_.col(k) = W_.col(b_.independent[k]);
        qr_.compute(WI_);
    }

    // For floating-point numbers next to symbols in the geometry: the coefficients as
    // polynomials of degree <= 2 in the symbols that Y holds (the geometry, as the
    // parallel-axis terms m a^2 and m a b are), fitted to the numeric coefficients at
    // random values of those symbols and verified at others (fit_coefficients).
    void collect_geometry() {
        // Y's symbols, each shared node of its DAG visited once (the nodes kept alive:
        // op() of a sum or product can make a new object, whose address would be reused).
        std::set<ex, GiNaC::ex_is_less> in_Y;
        std::unordered_set<const GiNaC::basic*> visited;
        std::vector<ex> alive;
        std::function<void(const ex&)> walk = [&](const ex& e) {
            if (!visited.insert(&GiNaC::ex_to<GiNaC::basic>(e)).second) return;
            alive.push_back(e);
            if (GiNaC::is_a<GiNaC::symbol>(e)) in_Y.insert(e);
            for (size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
        };
        for (const auto& e : all_) walk(e);
        for (const auto& p : model_.parameters)
            if (in_Y.count(p.symbol)) geometry_.push_back(p.symbol);
        monomials_ = {1};
        for (size_t a = 0; a < geometry_.size(); ++a) monomials_.push_back(geometry_[a]);
        for (size_t a = 0; a < geometry_.size(); ++a)
            for (size_t c = a; c < geometry_.size(); ++c) monomials_.push_back(geometry_[a] * geometry_[c]);
        fit_points_ = static_cast<int>(2 * monomials_.size() + 8);
    }

    // The geometry's samples, made on first need: fit points, then check points.
    const std::vector<GeometrySample>& geometry_samples() {
        if (!samples_.empty()) return samples_;
        std::mt19937 grng(19700101u);
        std::vector<double> xs = x_;
        for (int j = 0; j < fit_points_ + kCheckPoints; ++j) {
            GeometrySample g;
            for (const auto& sym : geometry_) {
                size_t at = 3 * static_cast<size_t>(n_);
                while (!inputs_[at].is_equal(sym)) ++at;
                const double d = x_[at] != 0.0 ? x_[at] : 1.0;
                xs[at] = d * uniform(grng, 0.5, 1.5);
                g.values.push_back(xs[at]);
            }
            g.W = stacked(grng, xs);
            samples_.push_back(std::move(g));
        }
        return samples_;
    }

    Eigen::VectorXd monomial_values(const GeometrySample& g) const {
        Eigen::VectorXd v(static_cast<int>(monomials_.size()));
        v[0] = 1;
        size_t m = 1;
        for (size_t a = 0; a < geometry_.size(); ++a) v[static_cast<int>(m++)] = g.values[a];
        for (size_t a = 0; a < geometry_.size(); ++a)
            for (size_t c = a; c < geometry_.size(); ++c) v[static_cast<int>(m++)] = g.values[a] * g.values[c];
        return v;
    }

    // The coefficients of dependent column d on the independent columns S (positions
    // in b_.independent), as polynomials in `geometry_`; empty when they are not such.
    ExVector fit_coefficients(int d, const std::vector<int>& S) {
        const std::vector<GeometrySample>& gs = geometry_samples();
        const int s = static_cast<int>(S.size());
        auto numeric_beta = [&](const GeometrySample& g) {
            Eigen::MatrixXd A(g.W.rows(), s);
            for (int k = 0; k < s; ++k) A.col(k) = g.W.col(b_.independent[S[k]]);
            return Eigen::VectorXd(A.colPivHouseholderQr().solve(Eigen::VectorXd(g.W.col(d))));
        };
        Eigen::MatrixXd V(fit_points_, static_cast<int>(monomials_.size())), B(fit_points_, s);
        for (int j = 0; j < fit_points_; ++j) {
            V.row(j) = monomial_values(gs[j]).transpose();
            B.row(j) = numeric_beta(gs[j]).transpose();
        }
        const Eigen::MatrixXd C = V.colPivHouseholderQr().solve(B);  // monomials × s
        for (int j = fit_points_; j < fit_points_ + kCheckPoints; ++j) {
            const Eigen::VectorXd fitted = C.transpose() * monomial_values(gs[j]), actual = numeric_beta(gs[j]);
            if ((fitted - actual).norm() > 1e-7 * std::max(1.0, actual.norm())) return {};
        }
        ExVector beta(s);
        for (int k = 0; k < s; ++k) {
            const double scale = C.col(k).cwiseAbs().maxCoeff();
            ex e = 0;
            for (int m = 0; m < C.rows(); ++m)
                if (std::abs(C(m, k)) > 1e-10 * scale) e += snapped(C(m, k)) * monomials_[static_cast<size_t>(m)];
            beta[k] = e;
        }
        return beta;
    }

    // 2. Y at exact states (and their values at the generic parameters), for the
    // dependent columns' coefficients.
    void sample_exactly() {
        exact_states_ = (nb_ + n_ - 1) / n_ + 3;
        E_ = exact_samples(model_, r_, exact_states_ + kCheckStates, rng_);
        E_num_.assign(E_.size(), {});
        for (size_t s = 0; s < E_.size(); ++s)
            for (const auto& e : E_[s]) E_num_[s].push_back(to_double(e.subs(generic_, GiNaC::subs_options::no_pattern)));
        // The largest column norm over the exact samples: the scale below which a residual
        // is a column judged zero (step 1: 1e-11 of the largest) at these states.
        for (int c = 0; c < cols_; ++c) {
            double norm2 = 0;
            for (const auto& row : E_num_)
                for (int i = 0; i < n_; ++i) norm2 += row[i * cols_ + c] * row[i * cols_ + c];
            largest_exact_ = std::max(largest_exact_, std::sqrt(norm2));
        }
    }

    const ex& entry(int state, int row, int col) const { return E_[state][row * cols_ + col]; }

    // Rows of the exact samples whose block on S is non-singular, picked numerically.
    std::vector<std::pair<int, int>> exact_rows(int d, const std::vector<int>& S) const {
        const int s = static_cast<int>(S.size());
        std::vector<std::pair<int, int>> rows;  // (state, row)
        std::vector<Eigen::VectorXd> row_basis;
        for (int st = 0; st < exact_states_ && static_cast<int>(rows.size()) < s; ++st)
            for (int i = 0; i < n_ && static_cast<int>(rows.size()) < s; ++i) {
                Eigen::VectorXd v(s);
                for (int k = 0; k < s; ++k) v[k] = E_num_[st][i * cols_ + b_.independent[S[k]]];
                const double norm = v.norm();
                for (int pass = 0; pass < 2; ++pass)
                    for (const auto& u : row_basis) v -= u.dot(v) * u;
                if (norm == 0 || v.norm() <= 1e-6 * norm) continue;
                row_basis.push_back(v / v.norm());
                rows.emplace_back(st, i);
            }
        if (static_cast<int>(rows.size()) < s)
            throw BaseParameterError("base parameters: no non-singular exact block for column " + r_.standard[d].name);
        return rows;
    }

    // Column d's coefficients on S: exact (GiNaC's solve), fitted, or numeric; `inexact`
    // tells whether floating-point numbers entered.
    ExVector coefficients(int d, const std::vector<int>& S, const Eigen::VectorXd& beta_num, bool& inexact) {
        const int s = static_cast<int>(S.size());
        const std::vector<std::pair<int, int>> rows = exact_rows(d, S);
        GiNaC::matrix A(s, s), rhs(s, 1), vars(s, 1);
        for (int k = 0; k < s; ++k) {
            vars(k, 0) = GiNaC::symbol("beta" + std::to_string(k));
            rhs(k, 0) = entry(rows[k].first, rows[k].second, d);
            for (int l = 0; l < s; ++l) A(k, l) = entry(rows[k].first, rows[k].second, b_.independent[S[l]]);
        }
        // Floating-point numbers in the model (URDF, CAD exports) make the system
        // floating-point too; without symbols the numeric coefficients are the answer.
        // Floats beside symbols (a symbolic length next to a decimal rpy angle): GiNaC's
        // exact elimination needs rationals (its gcd refuses floats) and with the floats
        // made rationals it is far too slow (minutes for a 4-joint chain), so the
        // coefficients are fitted as polynomials in the geometry's symbols instead.
        inexact = false;
        bool symbolic = false;
        for (int k = 0; k < s; ++k)
            for (int l = 0; l <= s; ++l) {
                const ex& e = l < s ? A(k, l) : rhs(k, 0);
                inexact = inexact || has_inexact(e);
                symbolic = symbolic || !GiNaC::is_a<GiNaC::numeric>(e);
            }
        ExVector beta(s);
        if (inexact && symbolic) {
            beta = fit_coefficients(d, S);
            if (static_cast<int>(beta.size()) != s)
                throw BaseParameterError(
                    "base parameters: the model has floating-point numbers in the geometry next to symbols, and the "
                    "coefficients of column " + r_.standard[d].name +
                    " are no polynomials of degree 2 or less in them; write its decimals as fractions (1107/1000) "
                    "or the symbols as numbers");
        } else if (inexact) {
            for (int k = 0; k < s; ++k) beta[k] = snapped(beta_num[S[k]]);
        } else if (s > 0) {
            const GiNaC::matrix sol = A.solve(vars, rhs);
            for (int k = 0; k < s; ++k) beta[k] = sol(k, 0).normal();
        }
        return beta;
    }

    // 3. Y_d − Y_S β vanishes at every exact sample: identically, or (floating-point
    // numbers in the residual) numerically.
    void verify_relation(int d, const std::vector<int>& S, const ExVector& beta, const std::vector<double>& beta_value,
                         bool inexact) {
        const int s = static_cast<int>(S.size());
        // Floating-point numbers in the residual (a column with entries such as
        // cos(1.5707963268) = -5.1e-12, judged zero or dependent numerically, as its
        // support S may be empty) are tested numerically, over the column: its norm
        // at most 1e-6 of the norm of its terms, or 1e-9 of the largest column (a
        // column judged zero, or a relation negligible beside τ). Geometry typed to 9 digits
        // (3.14159265 for pi) makes a column dependent only to about that order,
        // which step 1 (1e-7) judges dependent (no data could tell such a parameter
        // apart); BaseParameters::relation_error reports the largest such error.
        double residual_norm2 = 0, size_norm2 = 0;
        bool numeric = false;
        for (int st = 0; st < exact_states_ + kCheckStates; ++st)
            for (int i = 0; i < n_; ++i) {
                ex residual = entry(st, i, d);
                for (int k = 0; k < s; ++k) residual -= beta[k] * entry(st, i, b_.independent[S[k]]);
                if (!(inexact || has_inexact(residual))) {
                    if (!residual.normal().is_zero())
                        throw BaseParameterError("base parameters: the relation of column " + r_.standard[d].name +
                                                 " does not hold identically");
                    continue;
                }
                numeric = true;
                const double value = to_double(residual.subs(generic_, GiNaC::subs_options::no_pattern));
                double size = std::abs(E_num_[st][i * cols_ + d]);
                for (int k = 0; k < s; ++k) size += std::abs(beta_value[k] * E_num_[st][i * cols_ + b_.independent[S[k]]]);
                residual_norm2 += value * value;
                size_norm2 += size * size;
            }
        if (!numeric) return;
        const double residual_norm = std::sqrt(residual_norm2), size_norm = std::sqrt(size_norm2);
        if (residual_norm <= 1e-9 * largest_exact_) return;  // negligible beside τ
        if (residual_norm > 1e-6 * size_norm)
            throw BaseParameterError("base parameters: the relation of column " + r_.standard[d].name +
                                     " does not hold identically (to " + std::to_string(residual_norm / size_norm) +
                                     " of its terms)");
        b_.relation_error = std::max(b_.relation_error, residual_norm / size_norm);
    }

    // Steps 2 and 3 for dependent column d: its support, coefficients and check; the
    // coefficients recorded, with their denominators as assumptions.
    void relate_dependent_column(int d) {
        const Eigen::VectorXd beta_num = qr_.solve(Eigen::VectorXd(W_.col(d)));
        const double dnorm = W_.col(d).norm();
        std::vector<int> S;  // positions in b_.independent
        for (int k = 0; k < nb_; ++k)
            if (std::abs(beta_num[k]) * WI_.col(k).norm() > 1e-8 * std::max(dnorm, 1e-300)) S.push_back(k);
        if (dnorm <= kZero * largest_) S.clear();
        const int s = static_cast<int>(S.size());
        bool inexact = false;
        const ExVector beta = coefficients(d, S, beta_num, inexact);
        // Checked against the numeric coefficients first.
        std::vector<double> beta_value(s);  // β at the generic parameter values
        for (int k = 0; k < s; ++k) {
            const double v = beta_value[k] = to_double(beta[k].subs(generic_, GiNaC::subs_options::no_pattern));
            if (std::abs(v - beta_num[S[k]]) > 1e-6 * std::max(1.0, std::abs(v)))
                throw BaseParameterError("base parameters: exact and numeric coefficients differ for " + r_.standard[d].name);
            if (inexact) b_.exact = false;
        }
        verify_relation(d, S, beta, beta_value, inexact);
        for (int k = 0; k < s; ++k) {
            coefficient_[S[k]][r_.standard[d].symbol] = beta[k];
            // The denominator's irreducible factors, each once (a2 for a2^2 and a2*a3).
            if (inexact) continue;  // a floating-point coefficient has no symbolic denominator
            const ex den = GiNaC::factor(beta[k].denom());
            const ex factors = GiNaC::is_a<GiNaC::mul>(den) ? den : GiNaC::ex(GiNaC::lst{den});
            for (size_t f = 0; f < factors.nops(); ++f) {
                ex base = factors.op(f);
                if (GiNaC::is_a<GiNaC::power>(base)) base = base.op(0);
                if (GiNaC::is_a<GiNaC::numeric>(base)) continue;
                if (std::none_of(b_.assumptions.begin(), b_.assumptions.end(), [&](const ex& a) { return a.is_equal(base); }))
                    b_.assumptions.push_back(base);
            }
        }
    }

    // π_base[k] = π_I[k] + Σ_d β π_d, and the independent columns of Y.
    void assemble() {
        for (int k = 0; k < nb_; ++k) {
            ex p = r_.standard[b_.independent[k]].symbol;
            for (int d = 0; d < cols_; ++d) {
                auto it = coefficient_[k].find(r_.standard[d].symbol);
                if (it != coefficient_[k].end()) p += it->second * it->first;
            }
            b_.parameters.push_back(p);
        }
        b_.Y_base.assign(n_, ExVector{});
        for (int i = 0; i < n_; ++i)
            for (int c : b_.independent) b_.Y_base[i].push_back(r_.Y[i][c]);
    }

    static constexpr int kCheckPoints = 8;  // geometry samples that check a fit
    static constexpr int kCheckStates = 2;  // exact states that check a relation only

    const Model& model_;
    const Regressor& r_;
    const int n_, cols_;
    std::mt19937 rng_{20140101u};
    BaseParameters b_;
    // Step 1: the inputs (state, then parameters), generic values, Y as a tape.
    std::vector<GiNaC::symbol> inputs_;
    std::vector<double> x_;
    GiNaC::exmap generic_;
    ExVector all_;
    std::optional<Evaluator> Y_;
    int states_ = 0;
    Eigen::MatrixXd W_, WI_;
    double largest_ = 0;
    std::vector<bool> independent_;
    int nb_ = 0;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
    // The fit of floating-point coefficients in the geometry's symbols.
    std::vector<GiNaC::symbol> geometry_;
    std::vector<ex> monomials_;
    std::vector<GeometrySample> samples_;
    int fit_points_ = 0;
    // Step 2: the exact samples.
    int exact_states_ = 0;
    std::vector<ExVector> E_;
    std::vector<std::vector<double>> E_num_;
    double largest_exact_ = 0;
    std::vector<GiNaC::exmap> coefficient_;  // independent k -> (dependent symbol -> β)
};

}  // namespace

BaseParameters base_parameters(const Model& model, const Regressor& r) { return BaseParameterSearch(model, r).run(); }

ExVector base_values(const Regressor& r, const BaseParameters& b) {
    GiNaC::exmap values;
    for (const auto& p : r.standard) values[p.symbol] = p.value;
    ExVector out;
    for (const auto& p : b.parameters) out.push_back(p.subs(values, GiNaC::subs_options::no_pattern));
    return out;
}

}  // namespace eomgen
