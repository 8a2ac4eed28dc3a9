#include "emitters/linearize_summary.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>
#include <vector>

#include "emitters/notation.hpp"

namespace eomgen {

namespace {

// A rational expression as (numerator)/(denominator), not x*y^(-1), in the
// summary's notation (terms in structural order).
std::string fraction_text(const Notation& notation, const GiNaC::ex& e) {
    const GiNaC::ex nd = GiNaC::numer_denom(GiNaC::normal(e));
    if (nd.op(1).is_equal(1)) return notation.text(nd.op(0));
    const bool sum_above = GiNaC::is_a<GiNaC::add>(nd.op(0));
    const bool compound_below = GiNaC::is_a<GiNaC::add>(nd.op(1)) || GiNaC::is_a<GiNaC::mul>(nd.op(1));
    const std::string above = notation.text(nd.op(0)), below = notation.text(nd.op(1));
    return (sum_above ? "(" + above + ")" : above) + "/" + (compound_below ? "(" + below + ")" : below);
}

// A product (factored_characteristic) factor by factor: the notation's text of the
// whole would multiply it out again.
std::string product_text(const Notation& notation, const GiNaC::ex& f) {
    if (!GiNaC::is_a<GiNaC::mul>(f) && !GiNaC::is_a<GiNaC::power>(f)) return notation.text(f);
    auto factor_text = [&](const GiNaC::ex& x) {
        if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<GiNaC::numeric>(x.op(1))) {
            const std::string base = notation.text(x.op(0));
            const bool atom = GiNaC::is_a<GiNaC::symbol>(x.op(0));
            return (atom ? base : "(" + base + ")") + "^" + notation.text(x.op(1));
        }
        const std::string t = notation.text(x);
        return GiNaC::is_a<GiNaC::add>(x) ? "(" + t + ")" : t;
    };
    GiNaC::numeric coefficient = 1;
    std::vector<std::string> above, below;
    const std::vector<GiNaC::ex> factors = GiNaC::is_a<GiNaC::mul>(f) ? std::vector<GiNaC::ex>(f.begin(), f.end())
                                                                        : std::vector<GiNaC::ex>{f};
    // Each sum in the sign whose text does not start with '-' (the smaller text when
    // both do or neither does): GiNaC's factor spreads the signs differently from
    // run to run.
    auto signed_sum = [&](const GiNaC::ex& sum, bool& flipped) {
        const std::string plus = notation.text(sum), minus = notation.text(-sum);
        const bool p = plus.rfind('-', 0) == 0, q = minus.rfind('-', 0) == 0;
        flipped = p != q ? p : minus < plus;
        return flipped ? GiNaC::ex(-sum) : sum;
    };
    std::vector<GiNaC::ex> normalized;
    for (const auto& x : factors) {
        bool flipped = false;
        if (GiNaC::is_a<GiNaC::add>(x)) {
            normalized.push_back(signed_sum(x, flipped));
            if (flipped) coefficient = -coefficient;
        } else if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<GiNaC::add>(x.op(0)) &&
                   GiNaC::is_a<GiNaC::numeric>(x.op(1)) && GiNaC::ex_to<GiNaC::numeric>(x.op(1)).is_integer()) {
            const GiNaC::ex base = signed_sum(x.op(0), flipped);
            normalized.push_back(GiNaC::pow(base, x.op(1)));
            if (flipped && GiNaC::ex_to<GiNaC::numeric>(x.op(1)).is_odd()) coefficient = -coefficient;
        } else {
            normalized.push_back(x);
        }
    }
    for (const auto& x : normalized) {
        if (GiNaC::is_a<GiNaC::numeric>(x)) {
            coefficient *= GiNaC::ex_to<GiNaC::numeric>(x);
        } else if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<GiNaC::numeric>(x.op(1)) &&
                   GiNaC::ex_to<GiNaC::numeric>(x.op(1)).is_negative()) {
            below.push_back(factor_text(GiNaC::pow(x.op(0), -x.op(1))));
        } else {
            above.push_back(factor_text(x));
        }
    }
    // In a fixed order (GiNaC's order of the factors varies from run to run).
    std::sort(above.begin(), above.end());
    std::sort(below.begin(), below.end());
    std::string s = coefficient.is_equal(-1) ? "-" : coefficient.is_equal(1) ? "" : notation.text(coefficient) + "*";
    for (size_t i = 0; i < above.size(); ++i) s += (i ? "*" : "") + above[i];
    if (above.empty()) s += "1";
    if (!below.empty()) {
        std::string d;
        for (size_t i = 0; i < below.size(); ++i) d += (i ? "*" : "") + below[i];
        s += "/" + (below.size() > 1 ? "(" + d + ")" : d);
    }
    return s;
}

// A double for the summary: 0 for -0.
double no_negative_zero(double x) { return x == 0 ? 0.0 : x; }

bool any_nonzero(const ExMatrix& m) {
    for (const auto& row : m)
        for (const auto& e : row)
            if (!e.is_zero()) return true;
    return false;
}

std::string complex_text(std::complex<double> l) {
    std::ostringstream s;
    s << std::setprecision(8) << no_negative_zero(l.real());
    if (l.imag() != 0) s << (l.imag() < 0 ? " - " : " + ") << std::abs(l.imag()) << "i";
    return s.str();
}

// D0, the state-space A and B, and the damping of the modes.
void damping_and_state_space(std::ostringstream& out, const Notation& notation, const Linearization& lin, int n) {
    const bool damped = any_nonzero(lin.D0);
    if (!damped)
        out << "D0 = 0 (no joint damping)\n";
    else
        for (int i = 0; i < n; ++i)
            if (!lin.D0[i][i].is_zero()) out << "D0_" << i + 1 << i + 1 << " = " << notation.text(lin.D0[i][i]) << "\n";
    if (lin.coulomb_left_out)
        out << "(Coulomb friction is left out of D0: it has no derivative at qdot = 0)\n";
    if (lin.A.empty()) {
        out << "no state-space form: M0 is singular\n";
    } else if (!lin.exact) {
        out << "state space, x = (dq, dq_dot): x_dot = A*x + B*tau, A = [[0, I], [-M0^-1*K, -M0^-1*D0]], B = [[0], [M0^-1]] (numeric A below)\n";
    } else {
        out << "state space, x = (dq, dq_dot): x_dot = A*x + B*tau, A = [[0, I], [-M0^-1*K, -M0^-1*D0]], B = [[0], [M0^-1]]\n";
        for (int i = n; i < 2 * n; ++i)
            for (int j = 0; j < 2 * n; ++j)
                out << "A_" << i + 1 << "," << j + 1 << " = " << fraction_text(notation, lin.A[i][j]) << "\n";
        for (int i = n; i < 2 * n; ++i)
            for (int j = 0; j < n; ++j)
                out << "B_" << i + 1 << "," << j + 1 << " = " << fraction_text(notation, lin.B[i][j]) << "\n";
    }
    if (damped)
        for (const auto& m : lin.exact_modes)
            out << "zeta (" << lin.point[m.coordinate].first << " mode, omega^2 = " << fraction_text(notation, m.omega2)
                << ") = " << notation.text(m.zeta) << "\n";
}

// The numeric damping: modal ratios (proportional D0) or A's eigenvalues.
void numeric_damping(std::ostringstream& out, const Linearization& lin) {
    if (!any_nonzero(lin.D0)) return;
    if (lin.modes.empty()) {
        out << "  modal damping: not defined (M0 is not positive definite: no mode shapes)\n";
    } else if (lin.proportional) {
        out << "  modal damping (D0 is proportional: Phi^T*D0*Phi is diagonal):";
        for (size_t k = 0; k < lin.modes.size(); ++k) {
            out << "\n    mode " << k + 1 << ": zeta = ";
            if (std::isnan(lin.modes[k].zeta))
                out << "not defined (omega^2 <= 0)";
            else
                out << std::setprecision(8) << lin.modes[k].zeta;
        }
        out << "\n";
    } else {
        out << "  modal damping: not defined, D0 is not proportional (Phi^T*D0*Phi is not diagonal, the modes do "
               "not decouple); the damping ratios of A's eigenvalues instead, zeta = -Re(lambda)/|lambda|\n";
    }
}

}  // namespace

std::string emit_linearize_summary(const Model& model, const Linearization& lin) {
    const int n = model.dof();
    Notation notation(model);
    std::ostringstream out;
    out << "\nsmall oscillations about (";
    for (int i = 0; i < n; ++i) out << (i ? ", " : "") << lin.point[i].first << " = " << notation.text(lin.point[i].second);
    out << "): M0 * dq_ddot + D0 * dq_dot + K * dq = 0" << (lin.exact ? "" : " (M0, D0 and K at the parameters' defaults)") << "\n";
    for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) out << "M0_" << i + 1 << j + 1 << " = " << notation.text(lin.M0[i][j]) << "\n";
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) out << "K_" << i + 1 << j + 1 << " = " << notation.text(lin.K[i][j]) << "\n";
    damping_and_state_space(out, notation, lin, n);
    // The characteristic polynomial while it is short (degree 2 at most); its roots.
    if (lin.exact && lin.symbolic)
        out << "det(K - omega^2*M0) = " << product_text(notation, factored_characteristic(lin)) << "   (omega2 = omega^2)\n";
    if (!lin.exact)
        ;
    else if (lin.symbolic)
        for (size_t k = 0; k < lin.omega2.size(); ++k)
            out << "omega^2 = " << fraction_text(notation, lin.omega2[k]) << "\n";
    else
        out << "omega^2: det(K - omega^2*M0) has degree " << n - lin.infinite
            << " in omega^2; its roots are given numerically only\n";
    if (lin.infinite > 0)
        out << lin.infinite << " infinite frequenc" << (lin.infinite == 1 ? "y" : "ies")
            << " (M0 is singular: a massless coordinate follows the others instantly)\n";
    if (!lin.omega2_numeric.empty()) {
        out << "at the defaults:";
        for (double w2 : lin.omega2_numeric) {
            w2 = no_negative_zero(w2);
            out << "\n  omega^2 = ";
            if (std::isinf(w2))
                out << "inf (omega = inf)";
            else if (w2 < 0)
                out << std::setprecision(10) << w2 << " (unstable: exponential growth rate " << std::sqrt(-w2)
                    << " 1/s)";
            else
                out << std::setprecision(10) << w2 << ", omega = " << std::sqrt(w2) << " rad/s, f = "
                    << std::sqrt(w2) / (2 * M_PI) << " Hz";
        }
        out << "\n";
        out << "  mode shapes (largest component 1):";
        if (lin.modes.empty()) out << " not defined (M0 is not positive definite)";
        for (size_t k = 0; k < lin.modes.size(); ++k) {
            out << "\n    mode " << k + 1 << ": (";
            for (size_t i = 0; i < lin.modes[k].shape.size(); ++i)
                out << (i ? ", " : "") << std::setprecision(8) << lin.modes[k].shape[i];
            out << ")";
        }
        out << "\n";
        numeric_damping(out, lin);
        if (!lin.A_numeric.empty()) {
            out << "  A =";
            for (const auto& row : lin.A_numeric) {
                out << "\n   ";
                for (double v : row) out << " " << std::setw(12) << std::setprecision(6) << no_negative_zero(v);
            }
            out << "\n  eigenvalues of A:";
            for (const auto& l : lin.eigenvalues) {
                out << "\n    " << complex_text(l);
                const double z = damping_ratio(l);
                if (any_nonzero(lin.D0) && l.imag() > 0 && !std::isnan(z))
                    out << " (omega_n = " << std::setprecision(8) << std::abs(l) << ", zeta = " << z << ")";
            }
            out << "\n";
        }
    } else {
        out << "at the defaults: not every parameter has a value, no numeric frequencies\n";
    }
    return out.str();
}

}  // namespace eomgen
