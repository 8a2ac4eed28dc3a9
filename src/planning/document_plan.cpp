#include "planning/document_plan.hpp"

#include "dynamics/lagrange.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

bool latex_shows_steps(const Model& model, const Dynamics& d) {
    return d.simplified && model.dof() <= kMaxStepsDof && static_cast<int>(d.steps.size()) == model.dof();
}

namespace {

Vec3 canonical(const Vec3& v) { return {trig_canonical(v[0]), trig_canonical(v[1]), trig_canonical(v[2])}; }

std::vector<LinkMotion> link_motion(const Model& m) {
    const Kinematics kin = forward_kinematics(m);
    const auto qd = m.qd();
    std::vector<LinkMotion> motion;
    for (const LinkKinematics& lk : kin.links) {
        Vec3 omega{0, 0, 0}, v{0, 0, 0};
        for (int j = 0; j < m.dof(); ++j) {
            omega = add(omega, scale(qd[j], lk.Jw[j]));
            v = add(v, scale(qd[j], lk.Jv[j]));
        }
        Vec3 omega_dot, a;
        for (int c = 0; c < 3; ++c) {
            omega_dot[c] = time_derivative(m, omega[c]);
            a[c] = time_derivative(m, v[c]);
        }
        motion.push_back({canonical(omega), canonical(omega_dot), canonical(a)});
    }
    return motion;
}

}  // namespace

DocumentPlan plan_document(const Model& model, const Dynamics& d) {
    DocumentPlan plan;
    if (d.method == Method::NewtonEuler) {
        if (d.simplified && model.dof() <= kMaxStepsDof && d.reactions.size() == model.links.size())
            plan.motion = link_motion(model);
    } else if (latex_shows_steps(model, d)) {
        plan.energies = link_energies(model);
    }
    if (!model.loads.empty()) {
        plan.loads = applied_loads(model, forward_kinematics(model));
        if (d.simplified)
            for (auto& l : plan.loads) {
                l.force = canonical(l.force);
                l.point = canonical(l.point);
                l.torque = canonical(l.torque);
            }
    }
    return plan;
}

std::vector<std::pair<EquationLabel, GiNaC::ex>> link_energy_equations(const LinkEnergy& e, int k) {
    static const char* comp[3] = {"x", "y", "z"};
    const std::string n = std::to_string(k);
    std::vector<std::pair<EquationLabel, GiNaC::ex>> eqs;
    if (e.has_mass || e.has_inertia) {
        for (int c = 0; c < 3; ++c) eqs.push_back({{comp[c], "c" + n}, e.com[c]});
        for (int c = 0; c < 3; ++c) eqs.push_back({{comp[c], "c" + n, true}, e.velocity[c]});
        eqs.push_back({{"v", "c" + n, false, 2}, e.v2});
        if (e.has_inertia)
            for (int c = 0; c < 3; ++c)
                if (!e.omega[c].is_zero()) eqs.push_back({{"omega", n + comp[c]}, e.omega[c]});
    }
    eqs.push_back({{"T", n}, e.T});
    eqs.push_back({{"V", n}, e.V});
    return eqs;
}

std::vector<std::pair<int, int>> coriolis_pairs(int n) {
    std::vector<std::pair<int, int>> pair_of(static_cast<size_t>(n * (n - 1) / 2));
    for (int j = 0; j < n; ++j)
        for (int k = j + 1; k < n; ++k) pair_of[static_cast<size_t>(coriolis_pair_index(n, j, k))] = {j, k};
    return pair_of;
}

std::vector<CoefficientEquation> coefficient_equations(const Dynamics& d, int n, int& zeros) {
    std::vector<CoefficientEquation> eqs;
    zeros = 0;
    auto add = [&](CoefficientEquation::Kind kind, int i, int j, const GiNaC::ex& e) {
        if (n > kMaxStepsDof && e.is_zero()) ++zeros;
        else eqs.push_back({kind, i, j, e});
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) add(CoefficientEquation::Centripetal, i, j, d.centripetal_coefficients[i][j]);
    const int pairs = n * (n - 1) / 2;
    for (int i = 0; i < n; ++i)
        for (int p = 0; p < pairs; ++p) add(CoefficientEquation::Coriolis, i, p, d.coriolis_coefficients[i][p]);
    for (int i = 0; i < n; ++i) eqs.push_back({CoefficientEquation::Gravity, i, 0, d.G[i]});
    return eqs;
}

}  // namespace eomgen

