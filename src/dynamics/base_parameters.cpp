// Base parameters by numeric rank and exact reconstruction (base_parameters.hpp).
#include "dynamics/base_parameters.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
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

}  // namespace

BaseParameters base_parameters(const Model& model, const Regressor& r) {
    BaseParameters b;
    const int n = model.dof();
    const int cols = static_cast<int>(r.standard.size());
    if (n == 0 || cols == 0) return b;
    std::mt19937 rng(20140101u);

    // 1. Y stacked over random states, random generic parameter values.
    std::vector<GiNaC::symbol> inputs;
    for (const auto& v : {model.q(), model.qd(), model.qdd()}) inputs.insert(inputs.end(), v.begin(), v.end());
    GiNaC::exmap generic;
    std::vector<double> x(inputs.size(), 0.0);
    for (const auto& p : model.parameters) {
        const double d = p.value ? *p.value : 0.0;
        const double v = d != 0.0 ? d * uniform(rng, 0.8, 1.25) : uniform(rng, 0.5, 1.5);
        inputs.push_back(p.symbol);
        x.push_back(v);
        generic[p.symbol] = GiNaC::numeric(v);
    }
    ExVector all;
    for (const auto& row : r.Y) all.insert(all.end(), row.begin(), row.end());
    const Evaluator Y(all, inputs);
    const int states = std::max(12, 2 * cols / n + 6);
    // Y stacked over `states` random states drawn from `e`, the parameters as `values`
    // holds them (its first 3n entries, the state, overwritten).
    auto stacked = [&](std::mt19937& e, std::vector<double>& values) {
        Eigen::MatrixXd out(states * n, cols);
        for (int s = 0; s < states; ++s) {
            for (int i = 0; i < n; ++i) {
                const bool prismatic = model.coordinate(i).type == JointType::Prismatic;
                values[i] = prismatic ? uniform(e, -1.0, 1.0) : uniform(e, -M_PI, M_PI);
                values[n + i] = uniform(e, -2.0, 2.0);
                values[2 * n + i] = uniform(e, -3.0, 3.0);
            }
            const std::vector<double> y = Y(values);
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < cols; ++c) out(s * n + i, c) = y[i * cols + c];
        }
        return out;
    };
    const Eigen::MatrixXd W = stacked(rng, x);
    double largest = 0;
    for (int c = 0; c < cols; ++c) largest = std::max(largest, W.col(c).norm());
    // The scan's order: link by link; within a link the inertia tensor, then the first
    // moments, then the mass, so that (as in Khalil & Dombre's grouping) a mass or a
    // first moment is what gets grouped into inertias (Izz2 + a2^2 m2), not the reverse
    // (which would divide by the lengths); the joints' own parameters last.
    std::vector<int> scan;
    for (int c = 0; c < cols; ++c) {
        const bool starts_link = r.standard[c].name.rfind("m", 0) == 0 && c + 10 <= cols &&
                                 r.standard[c].name == "m" + std::to_string(r.standard[c].link + 1);
        if (!starts_link) {
            scan.push_back(c);
            continue;
        }
        for (int k : {4, 5, 6, 7, 8, 9, 1, 2, 3, 0}) scan.push_back(c + k);
        c += 9;
    }
    std::vector<Eigen::VectorXd> basis;
    std::vector<bool> independent(cols, false);
    for (int c : scan) {
        Eigen::VectorXd v = W.col(c);
        const double norm = v.norm();
        if (norm <= kZero * largest) continue;
        for (int pass = 0; pass < 2; ++pass)
            for (const auto& u : basis) v -= u.dot(v) * u;
        if (v.norm() <= kIndependent * norm) continue;
        basis.push_back(v / v.norm());
        independent[c] = true;
    }
    for (int c = 0; c < cols; ++c)
        if (independent[c]) b.independent.push_back(c);
    const int nb = static_cast<int>(b.independent.size());
    Eigen::MatrixXd WI(W.rows(), nb);
    for (int k = 0; k < nb; ++k) WI.col(k) = W.col(b.independent[k]);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(WI);

    // For floating-point numbers next to symbols in the geometry: the coefficients as
    // polynomials of degree <= 2 in the symbols that Y holds (the geometry, as the
    // parallel-axis terms m a^2 and m a b are), fitted to the numeric coefficients at
    // random values of those symbols and verified at others (fit_coefficients).
    std::vector<GiNaC::symbol> geometry;  // model order
    {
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
        for (const auto& e : all) walk(e);
        for (const auto& p : model.parameters)
            if (in_Y.count(p.symbol)) geometry.push_back(p.symbol);
    }
    std::vector<ex> monomials{1};
    for (size_t a = 0; a < geometry.size(); ++a) monomials.push_back(geometry[a]);
    for (size_t a = 0; a < geometry.size(); ++a)
        for (size_t c = a; c < geometry.size(); ++c) monomials.push_back(geometry[a] * geometry[c]);
    struct GeometrySample {
        std::vector<double> values;      // of `geometry`
        Eigen::MatrixXd W;               // Y stacked over states there
    };
    std::vector<GeometrySample> samples;  // made on first need: fit points, then check points
    const int fit_points = static_cast<int>(2 * monomials.size() + 8), check_points = 8;
    auto geometry_samples = [&]() -> const std::vector<GeometrySample>& {
        if (!samples.empty()) return samples;
        std::mt19937 grng(19700101u);
        std::vector<double> xs = x;
        for (int j = 0; j < fit_points + check_points; ++j) {
            GeometrySample g;
            for (const auto& sym : geometry) {
                size_t at = 3 * static_cast<size_t>(n);
                while (!inputs[at].is_equal(sym)) ++at;
                const double d = x[at] != 0.0 ? x[at] : 1.0;
                xs[at] = d * uniform(grng, 0.5, 1.5);
                g.values.push_back(xs[at]);
            }
            g.W = stacked(grng, xs);
            samples.push_back(std::move(g));
        }
        return samples;
    };
    // The coefficients of dependent column d on the independent columns S (positions
    // in b.independent), as polynomials in `geometry`; empty when they are not such.
    auto fit_coefficients = [&](int d, const std::vector<int>& S) -> ExVector {
        const std::vector<GeometrySample>& gs = geometry_samples();
        const int s = static_cast<int>(S.size());
        auto numeric_beta = [&](const GeometrySample& g) {
            Eigen::MatrixXd A(g.W.rows(), s);
            for (int k = 0; k < s; ++k) A.col(k) = g.W.col(b.independent[S[k]]);
            return Eigen::VectorXd(A.colPivHouseholderQr().solve(Eigen::VectorXd(g.W.col(d))));
        };
        auto monomial_values = [&](const GeometrySample& g) {
            Eigen::VectorXd v(static_cast<int>(monomials.size()));
            v[0] = 1;
            size_t m = 1;
            for (size_t a = 0; a < geometry.size(); ++a) v[static_cast<int>(m++)] = g.values[a];
            for (size_t a = 0; a < geometry.size(); ++a)
                for (size_t c = a; c < geometry.size(); ++c) v[static_cast<int>(m++)] = g.values[a] * g.values[c];
            return v;
        };
        Eigen::MatrixXd V(fit_points, static_cast<int>(monomials.size())), B(fit_points, s);
        for (int j = 0; j < fit_points; ++j) {
            V.row(j) = monomial_values(gs[j]).transpose();
            B.row(j) = numeric_beta(gs[j]).transpose();
        }
        const Eigen::MatrixXd C = V.colPivHouseholderQr().solve(B);  // monomials × s
        for (int j = fit_points; j < fit_points + check_points; ++j) {
            const Eigen::VectorXd fitted = C.transpose() * monomial_values(gs[j]), actual = numeric_beta(gs[j]);
            if ((fitted - actual).norm() > 1e-7 * std::max(1.0, actual.norm())) return {};
        }
        ExVector beta(s);
        for (int k = 0; k < s; ++k) {
            const double scale = C.col(k).cwiseAbs().maxCoeff();
            ex e = 0;
            for (int m = 0; m < C.rows(); ++m)
                if (std::abs(C(m, k)) > 1e-10 * scale) e += snapped(C(m, k)) * monomials[static_cast<size_t>(m)];
            beta[k] = e;
        }
        return beta;
    };

    // 2. The dependent columns' coefficients, exactly.
    const int exact_states = (nb + n - 1) / n + 3, check_states = 2;
    const std::vector<ExVector> E = exact_samples(model, r, exact_states + check_states, rng);
    auto entry = [&](int state, int row, int col) -> const ex& { return E[state][row * cols + col]; };
    // The numeric values of the exact samples at the generic parameter values.
    std::vector<std::vector<double>> E_num(E.size());
    for (size_t s = 0; s < E.size(); ++s)
        for (const auto& e : E[s]) E_num[s].push_back(to_double(e.subs(generic, GiNaC::subs_options::no_pattern)));

    // The largest column norm over the exact samples: the scale below which a residual
    // is a column judged zero (step 1: 1e-11 of the largest) at these states.
    double largest_exact = 0;
    for (int c = 0; c < cols; ++c) {
        double norm2 = 0;
        for (const auto& row : E_num)
            for (int i = 0; i < n; ++i) norm2 += row[i * cols + c] * row[i * cols + c];
        largest_exact = std::max(largest_exact, std::sqrt(norm2));
    }
    std::vector<GiNaC::exmap> coefficient(nb);  // independent k -> (dependent symbol -> β)
    b.exact = true;
    for (int d = 0; d < cols; ++d) {
        if (independent[d]) continue;
        const Eigen::VectorXd beta_num = qr.solve(Eigen::VectorXd(W.col(d)));
        const double dnorm = W.col(d).norm();
        std::vector<int> S;  // positions in b.independent
        for (int k = 0; k < nb; ++k)
            if (std::abs(beta_num[k]) * WI.col(k).norm() > 1e-8 * std::max(dnorm, 1e-300)) S.push_back(k);
        if (dnorm <= kZero * largest) S.clear();
        const int s = static_cast<int>(S.size());
        // Rows of the exact samples whose block on S is non-singular, picked numerically.
        std::vector<std::pair<int, int>> rows;  // (state, row)
        std::vector<Eigen::VectorXd> row_basis;
        for (int st = 0; st < exact_states && static_cast<int>(rows.size()) < s; ++st)
            for (int i = 0; i < n && static_cast<int>(rows.size()) < s; ++i) {
                Eigen::VectorXd v(s);
                for (int k = 0; k < s; ++k) v[k] = E_num[st][i * cols + b.independent[S[k]]];
                const double norm = v.norm();
                for (int pass = 0; pass < 2; ++pass)
                    for (const auto& u : row_basis) v -= u.dot(v) * u;
                if (norm == 0 || v.norm() <= 1e-6 * norm) continue;
                row_basis.push_back(v / v.norm());
                rows.emplace_back(st, i);
            }
        if (static_cast<int>(rows.size()) < s)
            throw BaseParameterError("base parameters: no non-singular exact block for column " + r.standard[d].name);
        GiNaC::matrix A(s, s), rhs(s, 1), vars(s, 1);
        for (int k = 0; k < s; ++k) {
            vars(k, 0) = GiNaC::symbol("beta" + std::to_string(k));
            rhs(k, 0) = entry(rows[k].first, rows[k].second, d);
            for (int l = 0; l < s; ++l) A(k, l) = entry(rows[k].first, rows[k].second, b.independent[S[l]]);
        }
        // Floating-point numbers in the model (URDF, CAD exports) make the system
        // floating-point too; without symbols the numeric coefficients are the answer.
        // Floats beside symbols (a symbolic length next to a decimal rpy angle): GiNaC's
        // exact elimination needs rationals (its gcd refuses floats) and with the floats
        // made rationals it is far too slow (minutes for a 4-joint chain), so the
        // coefficients are fitted as polynomials in the geometry's symbols instead.
        bool inexact = false, symbolic = false;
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
                    "coefficients of column " + r.standard[d].name +
                    " are no polynomials of degree 2 or less in them; write its decimals as fractions (1107/1000) "
                    "or the symbols as numbers");
        } else if (inexact) {
            for (int k = 0; k < s; ++k) beta[k] = snapped(beta_num[S[k]]);
        } else if (s > 0) {
            const GiNaC::matrix sol = A.solve(vars, rhs);
            for (int k = 0; k < s; ++k) beta[k] = sol(k, 0).normal();
        }
        // 3. Verified: against the numeric coefficients, and Y_d − Y_S β at every exact sample.
        std::vector<double> beta_value(s);  // β at the generic parameter values
        for (int k = 0; k < s; ++k) {
            const double v = beta_value[k] = to_double(beta[k].subs(generic, GiNaC::subs_options::no_pattern));
            if (std::abs(v - beta_num[S[k]]) > 1e-6 * std::max(1.0, std::abs(v)))
                throw BaseParameterError("base parameters: exact and numeric coefficients differ for " + r.standard[d].name);
            if (inexact) b.exact = false;
        }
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
        for (int st = 0; st < exact_states + check_states; ++st)
            for (int i = 0; i < n; ++i) {
                ex residual = entry(st, i, d);
                for (int k = 0; k < s; ++k) residual -= beta[k] * entry(st, i, b.independent[S[k]]);
                if (!(inexact || has_inexact(residual))) {
                    if (!residual.normal().is_zero())
                        throw BaseParameterError("base parameters: the relation of column " + r.standard[d].name +
                                                 " does not hold identically");
                    continue;
                }
                numeric = true;
                const double value = to_double(residual.subs(generic, GiNaC::subs_options::no_pattern));
                double size = std::abs(E_num[st][i * cols + d]);
                for (int k = 0; k < s; ++k) size += std::abs(beta_value[k] * E_num[st][i * cols + b.independent[S[k]]]);
                residual_norm2 += value * value;
                size_norm2 += size * size;
            }
        if (numeric) {
            const double residual_norm = std::sqrt(residual_norm2), size_norm = std::sqrt(size_norm2);
            if (residual_norm > 1e-9 * largest_exact) {  // not negligible beside τ
                if (residual_norm > 1e-6 * size_norm)
                    throw BaseParameterError("base parameters: the relation of column " + r.standard[d].name +
                                             " does not hold identically (to " + std::to_string(residual_norm / size_norm) +
                                             " of its terms)");
                b.relation_error = std::max(b.relation_error, residual_norm / size_norm);
            }
        }
        for (int k = 0; k < s; ++k) {
            coefficient[S[k]][r.standard[d].symbol] = beta[k];
            // The denominator's irreducible factors, each once (a2 for a2^2 and a2*a3).
            if (inexact) continue;  // a floating-point coefficient has no symbolic denominator
            const ex den = GiNaC::factor(beta[k].denom());
            const ex factors = GiNaC::is_a<GiNaC::mul>(den) ? den : GiNaC::ex(GiNaC::lst{den});
            for (size_t f = 0; f < factors.nops(); ++f) {
                ex base = factors.op(f);
                if (GiNaC::is_a<GiNaC::power>(base)) base = base.op(0);
                if (GiNaC::is_a<GiNaC::numeric>(base)) continue;
                if (std::none_of(b.assumptions.begin(), b.assumptions.end(), [&](const ex& a) { return a.is_equal(base); }))
                    b.assumptions.push_back(base);
            }
        }
    }

    for (int k = 0; k < nb; ++k) {
        ex p = r.standard[b.independent[k]].symbol;
        for (int d = 0; d < cols; ++d) {
            auto it = coefficient[k].find(r.standard[d].symbol);
            if (it != coefficient[k].end()) p += it->second * it->first;
        }
        b.parameters.push_back(p);
    }
    b.Y_base.assign(n, ExVector{});
    for (int i = 0; i < n; ++i)
        for (int c : b.independent) b.Y_base[i].push_back(r.Y[i][c]);
    return b;
}

ExVector base_values(const Regressor& r, const BaseParameters& b) {
    GiNaC::exmap values;
    for (const auto& p : r.standard) values[p.symbol] = p.value;
    ExVector out;
    for (const auto& p : b.parameters) out.push_back(p.subs(values, GiNaC::subs_options::no_pattern));
    return out;
}

}  // namespace eomgen
