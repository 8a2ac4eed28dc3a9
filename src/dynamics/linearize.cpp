#include "dynamics/linearize.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "model/expression.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/ginac_syntax.hpp"
#include "simplification/program_derivative.hpp"
#include "simplification/shared_expression.hpp"
#include "simplification/trig_canonical.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    const size_t b = s.find_last_not_of(" \t");
    return s.substr(a, b - a + 1);
}

// Parameter-only symbol table: an operating point may use parameters and pi.
GiNaC::symtab parameter_table(const Model& model) {
    GiNaC::symtab t;
    for (const auto& p : model.parameters) t[p.name] = p.symbol;
    return t;
}

std::vector<std::vector<double>> numeric_matrix(const ExMatrix& A, const GiNaC::exmap& values, bool& ok) {
    std::vector<std::vector<double>> out(A.size(), std::vector<double>(A.size(), 0));
    for (size_t i = 0; i < A.size(); ++i)
        for (size_t j = 0; j < A.size(); ++j) {
            const ex v = GiNaC::evalf(A[i][j].subs(values));
            if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
                ok = false;
                return out;
            }
            out[i][j] = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        }
    return out;
}

// The size of G, for telling round-off from a real generalized force: the
// largest |G_i| over a few seeded random configurations at the parameters'
// defaults (1 when that is not known).
double gravity_scale(const Model& model, const Dynamics& d) {
    std::vector<GiNaC::symbol> inputs = model.q();
    std::vector<ex> outputs(d.G.begin(), d.G.end());
    GiNaC::exmap defaults = model.default_values();
    for (const auto& p : model.parameters)
        if (!p.value) defaults[p.symbol] = 1;
    double scale = 1;
    try {
        const Evaluator eval(outputs, inputs, defaults);
        std::vector<double> x(inputs.size()), y(outputs.size());
        for (int k = 0; k < 8; ++k) {
            for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(1.7 * (k + 1) + 2.3 * static_cast<double>(i)) * 2.5;
            eval.evaluate(x.data(), y.data());
            for (double v : y)
                if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
        }
    } catch (const std::invalid_argument&) {
    }
    return scale;
}

}  // namespace

std::vector<std::pair<std::string, ex>> parse_operating_point(const Model& model, const std::string& spec) {
    std::vector<std::pair<std::string, ex>> point;
    for (int i = 0; i < model.dof(); ++i) point.emplace_back(model.coordinate(i).name, ex(0));
    const GiNaC::symtab table = parameter_table(model);
    const SourceLocation where{"--at", 0, 0};
    std::stringstream in(spec);
    std::string item;
    while (std::getline(in, item, ',')) {
        item = trim(item);
        if (item.empty()) continue;
        const size_t eq = item.find('=');
        if (eq == std::string::npos)
            throw ModelError(where, "expected NAME=VALUE, got '" + item + "'");
        const std::string name = trim(item.substr(0, eq));
        auto it = std::find_if(point.begin(), point.end(), [&](const auto& p) { return p.first == name; });
        if (it == point.end()) throw ModelError(where, "'" + name + "' is not a coordinate of " + model.name);
        it->second = parse_expression(item.substr(eq + 1), table, where);
    }
    return point;
}

std::vector<double> generalized_frequencies_squared(const std::vector<std::vector<double>>& Kv,
                                                    const std::vector<std::vector<double>>& Mv) {
    const int n = static_cast<int>(Kv.size());
    Eigen::MatrixXd K(n, n), M(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            K(i, j) = Kv[i][j];
            M(i, j) = Mv[i][j];
        }
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> out;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.isInvertible()) {
        // K⁻¹ M0 v = μ v with μ = 1/ω²: a singular M0 gives μ = 0, an infinite ω.
        const Eigen::MatrixXd A = lu.solve(M);
        Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
        const Eigen::VectorXd mu = es.eigenvalues().real();
        const double scale = std::max(mu.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
        for (int i = 0; i < n; ++i) out.push_back(std::abs(mu(i)) <= 1e-10 * scale ? inf : 1.0 / mu(i));
    } else {
        // K singular (a zero frequency): QZ on the pencil (K, M0); β = 0 is infinite.
        Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> ges(K, M, false);
        const double scale = std::max(M.cwiseAbs().maxCoeff(), 1.0);
        for (int i = 0; i < n; ++i) {
            const double beta = ges.betas()(i);
            out.push_back(std::abs(beta) <= 1e-12 * scale ? inf : ges.alphas()(i).real() / beta);
        }
    }
    // Zeros as +0, also those that round-off left slightly off (-1e-17 is no instability).
    double largest = 0;
    for (double w2 : out)
        if (std::isfinite(w2)) largest = std::max(largest, std::abs(w2));
    for (double& w2 : out)
        if (std::isfinite(w2) && std::abs(w2) <= 1e-12 * largest) w2 = 0.0;
    std::sort(out.begin(), out.end());
    return out;
}

namespace {

// √e, without the root when e is a perfect square of a rational expression (its
// factors all to even powers, a square number in front): (k − m ω)² gives k − m ω,
// whose sign does not matter where ± both roots are taken.
ex square_root(const ex& e) {
    const ex f = GiNaC::factor(e);
    ex root = 1;
    auto take = [&](const ex& factor) {
        if (GiNaC::is_a<GiNaC::numeric>(factor)) {
            const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(factor);
            if (!x.is_rational() || x.is_negative()) return false;
            const ex r = GiNaC::sqrt(factor);
            if (!GiNaC::is_a<GiNaC::numeric>(r)) return false;
            root *= r;
            return true;
        }
        if (GiNaC::is_a<GiNaC::power>(factor) && GiNaC::is_a<GiNaC::numeric>(factor.op(1)) &&
            GiNaC::ex_to<GiNaC::numeric>(factor.op(1)).is_even()) {
            root *= GiNaC::pow(factor.op(0), factor.op(1) / 2);
            return true;
        }
        return false;
    };
    bool square = true;
    if (GiNaC::is_a<GiNaC::mul>(f))
        for (size_t i = 0; i < f.nops() && square; ++i) square = take(f.op(i));
    else
        square = take(f);
    return square ? root : GiNaC::sqrt(e);
}

using Numbers = std::vector<std::vector<double>>;

Eigen::MatrixXd eigen_of(const Numbers& v) {
    const int r = static_cast<int>(v.size()), c = r ? static_cast<int>(v[0].size()) : 0;
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
        for (int j = 0; j < c; ++j) m(i, j) = v[i][j];
    return m;
}

Numbers numbers_of(const Eigen::MatrixXd& m) {
    Numbers v(m.rows(), std::vector<double>(m.cols()));
    for (int i = 0; i < m.rows(); ++i)
        for (int j = 0; j < m.cols(); ++j) v[i][j] = m(i, j) == 0 ? 0.0 : m(i, j);
    return v;
}

// D0 = ∂D/∂q̇ at q̇ = 0: per joint its viscous damping and viscous friction (the
// Coulomb term has no derivative there).
ExMatrix damping_matrix(const Model& model, bool& coulomb) {
    const int n = model.dof();
    ExMatrix D0(n, ExVector(n, 0));
    coulomb = false;
    for (int i = 0; i < n; ++i) {
        const Joint& j = model.coordinate(i);
        if (j.damping) D0[i][i] += *j.damping;
        if (j.friction) {
            D0[i][i] += j.friction->viscous;
            coulomb = coulomb || !j.friction->coulomb.is_zero();
        }
    }
    return D0;
}

// The state-space A and B from M0, K, D0 (exact), or nothing when M0 is singular.
void exact_state_space(Linearization& lin, int n) {
    GiNaC::matrix M(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) M(i, j) = lin.M0[i][j];
    if (trig_is_zero(GiNaC::normal(M.determinant()))) return;
    const GiNaC::matrix Minv = M.inverse();
    lin.A.assign(2 * n, ExVector(2 * n, 0));
    lin.B.assign(2 * n, ExVector(n, 0));
    for (int i = 0; i < n; ++i) {
        lin.A[i][n + i] = 1;
        for (int j = 0; j < n; ++j) {
            ex k = 0, c = 0;
            for (int l = 0; l < n; ++l) {
                k += Minv(i, l) * lin.K[l][j];
                c += Minv(i, l) * lin.D0[l][j];
            }
            lin.A[n + i][j] = trig_canonical(GiNaC::normal(-k));
            lin.A[n + i][n + j] = trig_canonical(GiNaC::normal(-c));
            lin.B[n + i][j] = trig_canonical(GiNaC::normal(Minv(i, j)));
        }
    }
}

// Exact damping ratios when every coordinate is a mode of its own.
void exact_decoupled_modes(Linearization& lin, int n) {
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (i != j && !(trig_is_zero(lin.M0[i][j]) && trig_is_zero(lin.K[i][j]) && trig_is_zero(lin.D0[i][j])))
                return;
    for (int i = 0; i < n; ++i) {
        if (trig_is_zero(lin.K[i][i]) || trig_is_zero(lin.M0[i][i])) continue;
        const ex zeta = GiNaC::normal(lin.D0[i][i] / (2 * GiNaC::sqrt(lin.K[i][i] * lin.M0[i][i])));
        lin.exact_modes.push_back({i, GiNaC::normal(lin.K[i][i] / lin.M0[i][i]), zeta});
    }
}

// Everything at the parameters' defaults: A, B, the mode shapes, the modal damping.
void numeric_analysis(Linearization& lin, const Numbers& Mv, const Numbers& Kv, const Numbers& Dv) {
    const int n = static_cast<int>(Mv.size());
    lin.M0_numeric = Mv;
    lin.K_numeric = Kv;
    lin.D0_numeric = Dv;
    const Eigen::MatrixXd M = eigen_of(Mv), K = eigen_of(Kv), D = eigen_of(Dv);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
    if (lu.isInvertible()) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n), B = Eigen::MatrixXd::Zero(2 * n, n);
        A.topRightCorner(n, n).setIdentity();
        A.bottomLeftCorner(n, n) = -lu.solve(K);
        A.bottomRightCorner(n, n) = -lu.solve(D);
        B.bottomRows(n) = lu.inverse();
        lin.A_numeric = numbers_of(A);
        lin.B_numeric = numbers_of(B);
        Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
        for (int i = 0; i < 2 * n; ++i) lin.eigenvalues.push_back(es.eigenvalues()(i));
        const double scale = std::max(es.eigenvalues().cwiseAbs().maxCoeff(), 1e-300);
        for (auto& l : lin.eigenvalues) {  // round-off to exact zeros: no -0 or 1e-17 i
            if (std::abs(l.real()) <= 1e-12 * scale) l.real(0.0);
            if (std::abs(l.imag()) <= 1e-12 * scale) l.imag(0.0);
        }
        std::sort(lin.eigenvalues.begin(), lin.eigenvalues.end(), [](auto a, auto b) {
            return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
        });
    }
    // Mode shapes: M0 symmetric positive definite.
    const Eigen::MatrixXd Ms = 0.5 * (M + M.transpose()), Ks = 0.5 * (K + K.transpose());
    Eigen::LLT<Eigen::MatrixXd> llt(Ms);
    if (llt.info() != Eigen::Success || lin.omega2_numeric.size() != static_cast<size_t>(n)) return;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(Ks, Ms);
    if (ges.info() != Eigen::Success) return;
    const Eigen::MatrixXd Phi = ges.eigenvectors();  // Φᵀ M0 Φ = I
    const Eigen::MatrixXd C = Phi.transpose() * D * Phi;
    const double cscale = C.cwiseAbs().maxCoeff();
    lin.proportional = true;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (i != j && std::abs(C(i, j)) > 1e-9 * cscale) lin.proportional = false;
    for (int k = 0; k < n; ++k) {
        Eigen::VectorXd v = Phi.col(k);
        Eigen::Index at = 0;
        v.cwiseAbs().maxCoeff(&at);
        v /= v(at);
        Linearization::Mode mode;
        mode.omega2 = lin.omega2_numeric[k];
        for (int i = 0; i < n; ++i) mode.shape.push_back(std::abs(v(i)) < 1e-12 ? 0.0 : v(i));
        mode.zeta = lin.proportional && mode.omega2 > 0 ? C(k, k) / (2 * std::sqrt(mode.omega2))
                                                         : std::numeric_limits<double>::quiet_NaN();
        lin.modes.push_back(mode);
    }
}

// The steps of linearize (linearize.hpp): the values the point is taken at, the
// equilibrium check, M0, D0 and K there, then the frequencies and modes, numerically
// or (small simplified models) exactly.
class Linearizer {
public:
    Linearizer(const Model& model, const Dynamics& d, const std::vector<std::pair<std::string, ex>>& point)
        : model_(model), d_(d), n_(model.dof()), q_(model.q()) {
        lin_.point = point;
        for (int i = 0; i < n_; ++i) at_[q_[i]] = point[i].second;
        for (const auto& p : model.parameters)
            if (!p.value) missing_ += (missing_.empty() ? "" : ", ") + p.name;
    }

    Linearization run() {
        // Results kept as shared graphs (large models) are evaluated at the parameters'
        // defaults: every walk below is then proportional to the graph, and M0, K are
        // numbers. Small (simplified) results stay exact and symbolic.
        lin_.exact = d_.simplified;
        if (!lin_.exact) {
            if (!missing_.empty())
                throw ModelError(SourceLocation{model_.source, 0, 0},
                                 "--linearize of a model this large works at the parameters' default values, and " +
                                     missing_ + " ha" + (missing_.find(',') == std::string::npos ? "s" : "ve") +
                                     " none (give it a value under parameters)");
            use_defaults();
        }
        require_equilibrium();
        const GiNaC::matrix pencil = matrices_at_point();
        if (!lin_.exact) {
            numeric_result();
            return lin_;
        }
        exact_result(pencil);
        return lin_;
    }

private:
    void use_defaults() {
        for (const auto& [symbol, value] : model_.default_values()) at_[symbol] = value;
    }

    ex at_point(const ex& e) const {
        const ex v = substitute_shared(e, at_);
        if (lin_.exact) return trig_canonical(v);
        // evalf walks a tree: only for what substitution already made a number.
        return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::evalf(v) : v;
    }

    // The entries of G(q0) that do not vanish, as text ("" at an equilibrium): exactly
    // for exact data, up to round-off (relative to the size of G) otherwise.
    std::string offending_entries(double g_scale) const {
        std::vector<ex> G0(n_);
        for (int i = 0; i < n_; ++i) G0[i] = at_point(d_.G[i]);
        std::string offending;
        for (int i = 0; i < n_; ++i) {
            // (Shared results are numbers here; evalf of anything else would walk a tree.)
            const ex v = lin_.exact || GiNaC::is_a<GiNaC::numeric>(G0[i]) ? GiNaC::evalf(G0[i]) : G0[i];
            const bool numeric_value = GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real();
            const bool zero = numeric_value && !(lin_.exact && GiNaC::is_a<GiNaC::numeric>(G0[i]) &&
                                                  GiNaC::ex_to<GiNaC::numeric>(G0[i]).is_rational())
                                  ? std::abs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) <= 1e-9 * g_scale
                                  : trig_is_zero(G0[i]);
            if (!zero) {
                std::ostringstream s;
                // In structural order: GiNaC's own printer orders terms differently from run to run.
                s << (offending.empty() ? "" : ", ") << "G" << i + 1 << " = " << ginac_syntax(G0[i]);
                offending += s.str();
            }
        }
        return offending;
    }

    // The point must be an equilibrium: G(q0) = 0 (with q̇ = 0, H and D vanish too).
    void require_equilibrium() {
        const double g_scale = gravity_scale(model_, d_);
        std::string offending = offending_entries(g_scale);
        // A point that is an equilibrium only at the parameters' default values (a spring
        // that balances gravity's g, the point given in numbers): linearized there, as a
        // large model is, when every parameter has a default.
        if (!offending.empty() && lin_.exact && missing_.empty()) {
            const GiNaC::exmap exact_at = at_;
            lin_.exact = false;
            use_defaults();
            if (offending_entries(g_scale).empty()) {
                offending.clear();
            } else {
                lin_.exact = true;
                at_ = exact_at;
            }
        }
        if (offending.empty()) return;
        std::ostringstream s;
        s << "the point (";
        for (int i = 0; i < n_; ++i)
            s << (i ? ", " : "") << lin_.point[i].first << " = " << ginac_syntax(lin_.point[i].second);
        s << ") is not an equilibrium: " << offending << " (G(q0) must vanish; choose the point with --at)";
        throw ModelError(SourceLocation{model_.source, 0, 0}, s.str());
    }

    // M0, D0 and K = ∂G/∂q at the point; the pencil K − λ M0.
    GiNaC::matrix matrices_at_point() {
        lin_.M0.assign(n_, ExVector(n_, 0));
        lin_.K.assign(n_, ExVector(n_, 0));
        lin_.D0 = damping_matrix(model_, lin_.coulomb_left_out);
        for (auto& row : lin_.D0)
            for (auto& e : row) e = at_point(e);
        const auto dG = differentiate_shared(d_.G, q_);  // dG[j][i] = ∂G_i/∂q_j, shared
        GiNaC::matrix pencil(n_, n_);
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < n_; ++j) {
                lin_.M0[i][j] = at_point(d_.M[i][j]);
                lin_.K[i][j] = at_point(dG[j][i]);
                pencil(i, j) = lin_.K[i][j] - lin_.lambda * lin_.M0[i][j];
            }
        return pencil;
    }

    // Numbers only: the frequencies from the generalized eigenproblem, and the
    // state-space matrices as the numbers themselves.
    void numeric_result() {
        bool ok = true;
        const auto Kn = numeric_matrix(lin_.K, {}, ok);
        const auto Mn = numeric_matrix(lin_.M0, {}, ok);
        const auto Dn = numeric_matrix(lin_.D0, {}, ok);
        if (!ok) return;
        lin_.omega2_numeric = generalized_frequencies_squared(Kn, Mn);
        lin_.infinite = static_cast<int>(std::count(lin_.omega2_numeric.begin(), lin_.omega2_numeric.end(),
                                                    std::numeric_limits<double>::infinity()));
        numeric_analysis(lin_, Mn, Kn, Dn);
        if (lin_.A_numeric.empty()) return;
        auto as_ex = [](const Numbers& v) {
            ExMatrix m(v.size(), ExVector(v.empty() ? 0 : v[0].size()));
            for (size_t i = 0; i < v.size(); ++i)
                for (size_t j = 0; j < v[i].size(); ++j) m[i][j] = v[i][j];
            return m;
        };
        lin_.A = as_ex(lin_.A_numeric);
        lin_.B = as_ex(lin_.B_numeric);
    }

    // det(K − λ M0) as a polynomial in λ (itself, not the numerator of its normal
    // form, which is a multiple of it); the degree drop is the number of infinite
    // frequencies. Returns the degree (-1: none).
    int characteristic(const GiNaC::matrix& pencil) {
        const ex det = GiNaC::normal(pencil.determinant());
        const ex nd = GiNaC::numer_denom(det);
        const ex P = bounded_expand(nd.op(0), "the linearization");
        std::vector<ex> c(n_ + 1, 0);
        int degree = -1;
        for (int k = 0; k <= n_; ++k) {
            c[k] = trig_canonical(GiNaC::normal(P.coeff(lin_.lambda, k) / nd.op(1)));
            if (!trig_is_zero(c[k])) degree = k;
        }
        lin_.characteristic = 0;
        for (int k = 0; k <= n_; ++k) lin_.characteristic += c[k] * GiNaC::pow(lin_.lambda, k);
        if (degree < 0) return degree;
        lin_.infinite = n_ - degree;
        if (degree == 1) {
            lin_.omega2.push_back(GiNaC::normal(-c[0] / c[1]));
        } else if (degree == 2) {
            const ex root = square_root(GiNaC::normal(c[1] * c[1] - 4 * c[2] * c[0]));
            for (int sign : {-1, 1}) lin_.omega2.push_back(GiNaC::normal((-c[1] + sign * root) / (2 * c[2])));
        }
        lin_.symbolic = degree <= 2;
        return degree;
    }

    // Exact data: the characteristic polynomial and its roots, the exact state space
    // and decoupled modes, then the numbers at the parameters' defaults.
    void exact_result(const GiNaC::matrix& pencil) {
        const int degree = characteristic(pencil);
        exact_state_space(lin_, n_);
        exact_decoupled_modes(lin_, n_);
        bool ok = true;
        const GiNaC::exmap defaults = model_.default_values();
        const auto Kn = numeric_matrix(lin_.K, defaults, ok);
        const auto Mn = numeric_matrix(lin_.M0, defaults, ok);
        const auto Dn = numeric_matrix(lin_.D0, defaults, ok);
        if (!ok) return;
        lin_.omega2_numeric = generalized_frequencies_squared(Kn, Mn);
        if (degree < 0)
            lin_.infinite = static_cast<int>(std::count(lin_.omega2_numeric.begin(), lin_.omega2_numeric.end(),
                                                        std::numeric_limits<double>::infinity()));
        numeric_analysis(lin_, Mn, Kn, Dn);
    }

    const Model& model_;
    const Dynamics& d_;
    const int n_;
    const std::vector<GiNaC::symbol> q_;
    Linearization lin_;
    GiNaC::exmap at_;       // the coordinates at the point (and the parameters at their defaults)
    std::string missing_;  // the parameters without a default value
};

}  // namespace

double damping_ratio(std::complex<double> lambda) {
    const double r = std::abs(lambda);
    return r == 0 ? std::numeric_limits<double>::quiet_NaN() : -lambda.real() / r;
}

Linearization linearize(const Model& model, const Dynamics& d, const std::vector<std::pair<std::string, ex>>& point) {
    return Linearizer(model, d, point).run();
}

GiNaC::ex factored_characteristic(const Linearization& lin) {
    if (!lin.symbolic) return lin.characteristic;
    // Only while it is a polynomial of the parameters and ω² (no sines at an angle
    // that is not a multiple of π/2), where GiNaC's factor applies.
    const std::function<bool(const ex&)> has_function = [&](const ex& e) {
        if (GiNaC::is_a<GiNaC::function>(e)) return true;
        for (size_t i = 0; i < e.nops(); ++i)
            if (has_function(e.op(i))) return true;
        return false;
    };
    const ex normal = GiNaC::normal(lin.characteristic);
    if (has_function(normal)) return lin.characteristic;
    const ex f = GiNaC::factor(normal);
    return GiNaC::is_a<GiNaC::mul>(f) || GiNaC::is_a<GiNaC::power>(f) ? f : lin.characteristic;
}

}  // namespace eomgen
