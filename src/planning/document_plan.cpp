#include "planning/document_plan.hpp"

#include "dynamics/lagrange.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/expansion_budget.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

bool latex_shows_steps(const Model& model, const Dynamics& d) {
    return d.simplified && model.dof() <= kMaxStepsDof && static_cast<int>(d.steps.size()) == model.dof();
}

namespace {

Vec3 canonical(const Vec3& v) { return {trig_canonical(v[0]), trig_canonical(v[1]), trig_canonical(v[2])}; }

// The document's expressions without rounding noise and with their floating-point
// numbers that are short fractions written as fractions, as the results are
// (dynamics/equations.cpp): otherwise GiNaC's order of arithmetic, which varies from
// run to run, decides whether a coefficient reads 1.0 or 1.
void clean(const std::vector<GiNaC::ex*>& fields) {
    std::vector<GiNaC::ex> values;
    values.reserve(fields.size());
    for (const GiNaC::ex* f : fields) values.push_back(without_rounding_noise(*f));
    values = with_short_fractions(values);
    for (size_t i = 0; i < fields.size(); ++i) *fields[i] = values[i];
}
void add_fields(std::vector<GiNaC::ex*>& fields, Vec3& v) {
    for (auto& e : v) fields.push_back(&e);
}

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
        motion.push_back({canonical(omega), canonical(omega_dot), canonical(a), {}, {}});
    }
    return motion;
}

}  // namespace

RegressorDocument plan_regressor_document(const Model& model, const RegressorResult& regressor) {
    RegressorDocument doc;
    doc.standard_parameters = regressor.regressor.standard.size();
    for (const GiNaC::ex& parameter : regressor.base.parameters) {
        const GiNaC::ex p = bounded_expand(parameter, "the document's inertial parameters");
        std::vector<ParameterTerm> terms;
        for (const auto& sp : regressor.regressor.standard) {
            const GiNaC::ex c = p.coeff(sp.symbol, 1);
            if (!c.is_zero()) terms.push_back({c, sp.name});
        }
        doc.base.push_back(std::move(terms));
    }
    doc.assumptions = regressor.base.assumptions;
    doc.adaptive = regressor.adaptive.has_value();
    doc.damped = has_joint_dissipation(model);
    return doc;
}

DocumentPlan plan_document(const Model& model, const Dynamics& d, const RegressorResult* regressor) {
    DocumentPlan plan;
    if (regressor) plan.regressor = plan_regressor_document(model, *regressor);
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
    std::vector<GiNaC::ex*> fields;
    for (LinkEnergy& e : plan.energies) {
        for (Vec3* v : {&e.com, &e.velocity, &e.omega}) add_fields(fields, *v);
        for (GiNaC::ex* x : {&e.v2, &e.T, &e.V}) fields.push_back(x);
    }
    for (LinkMotion& m : plan.motion)
        for (Vec3* v : {&m.omega, &m.omega_dot, &m.acceleration}) add_fields(fields, *v);
    for (AppliedLoad& l : plan.loads)
        for (Vec3* v : {&l.force, &l.point, &l.torque}) add_fields(fields, *v);
    clean(fields);
    // As the results are: canonical, without the cleaning above.
    if (!plan.energies.empty()) plan.lagrangian = trig_canonical(d.T - d.V);
    for (size_t i = 0; i < plan.motion.size(); ++i) {
        plan.motion[i].force = canonical(d.reactions[i].force);
        plan.motion[i].moment = canonical(d.reactions[i].moment);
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

