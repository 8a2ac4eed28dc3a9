#include "dynamics/equations.hpp"

#include "dynamics/christoffel.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simplification/program_derivative.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

const std::string& method_name(Method method) {
    static const std::string lagrange = "lagrange", newton_euler = "newton-euler";
    switch (method) {
        case Method::Lagrange: break;
        case Method::NewtonEuler: return newton_euler;
    }
    return lagrange;
}

void remove_rounding_noise(Dynamics& d) {
    std::vector<GiNaC::ex*> fields;
    auto matrix = [&](ExMatrix& m) {
        for (auto& row : m)
            for (auto& e : row) fields.push_back(&e);
    };
    auto vector = [&](ExVector& v) {
        for (auto& e : v) fields.push_back(&e);
    };
    matrix(d.M);
    matrix(d.C);
    matrix(d.centripetal_coefficients);
    matrix(d.coriolis_coefficients);
    vector(d.H);
    vector(d.G);
    vector(d.D);
    vector(d.tau);
    vector(d.Q);
    fields.push_back(&d.T);
    fields.push_back(&d.V);
    for (auto& s : d.steps)
        for (GiNaC::ex* e : {&s.dL_dqd, &s.ddt_dL_dqd, &s.dL_dq, &s.tau}) fields.push_back(e);
    for (auto& r : d.reactions) {
        for (auto& e : r.force) fields.push_back(&e);
        for (auto& e : r.moment) fields.push_back(&e);
    }
    std::vector<GiNaC::ex> values;
    values.reserve(fields.size());
    for (const auto* f : fields) values.push_back(*f);
    values = with_short_fractions(without_rounding_noise(values));
    for (size_t i = 0; i < fields.size(); ++i) *fields[i] = values[i];
}

int coriolis_pair_index(int n, int j, int k) {
    // Pairs (0,1), (0,2), ..., (0,n-1), (1,2), ...
    return j * n - j * (j + 1) / 2 + (k - j - 1);
}

void christoffel_terms(const Model& model, Dynamics& d, size_t budget) {
    const int n = model.dof();
    const auto q = model.q(), qd = model.qd();
    auto canon = [&](const GiNaC::ex& e) { return d.simplified ? trig_canonical(e, budget) : e; };
    std::vector<ExMatrix> dM(n, ExMatrix(n, ExVector(n, 0)));  // dM[k][i][j] = ∂M_ij/∂q_k
    if (d.simplified) {
        for (int k = 0; k < n; ++k)
            for (int i = 0; i < n; ++i)
                for (int j = 0; j <= i; ++j) {
                    dM[k][i][j] = d.M[i][j].diff(q[k]);
                    dM[k][j][i] = dM[k][i][j];
                }
    } else {
        // Shared (unexpanded) M: differentiate it as a program, keeping the sharing.
        ExVector lower;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j <= i; ++j) lower.push_back(d.M[i][j]);
        const auto dlower = differentiate_shared(lower, q);
        for (int k = 0; k < n; ++k) {
            size_t e = 0;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j <= i; ++j, ++e) dM[k][i][j] = dM[k][j][i] = dlower[k][e];
        }
    }
    const MassMatrixDerivative dM_at = [&](int k, int i, int j) { return dM[k][i][j]; };
    d.C.assign(n, ExVector(n, 0));
    d.centripetal_coefficients.assign(n, ExVector(n, 0));
    d.coriolis_coefficients.assign(n, ExVector(n * (n - 1) / 2, 0));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            GiNaC::ex c = 0;
            for (int k = 0; k < n; ++k) {
                const GiNaC::ex gamma = christoffel_symbol(dM_at, i, j, k);
                c += gamma * qd[k];
                if (k == j)
                    d.centripetal_coefficients[i][j] = canon(gamma);
                else if (k > j)
                    d.coriolis_coefficients[i][coriolis_pair_index(n, j, k)] = canon(2 * gamma);
            }
            d.C[i][j] = canon(c);
        }
}

GiNaC::ex reflected_inertia(const Joint& joint) {
    if (!joint.rotor) return 0;
    return joint.rotor->gear_ratio * joint.rotor->gear_ratio * joint.rotor->inertia;
}

GiNaC::ex joint_dissipation(const Joint& joint, const GiNaC::ex& qd) {
    GiNaC::ex f = 0;
    if (joint.damping) f += *joint.damping * qd;
    if (joint.friction) {
        const Friction& fr = *joint.friction;
        if (!fr.viscous.is_zero()) f += fr.viscous * qd;
        if (!fr.coulomb.is_zero() && !qd.is_zero())
            // csgn is GiNaC's sign of a real number (csgn(0) = 0).
            f += fr.coulomb * (fr.model == CoulombModel::Smooth ? GiNaC::tanh(qd / fr.smoothing) : GiNaC::csgn(qd));
    }
    return f;
}

bool has_joint_dissipation(const Model& model) {
    for (int i = 0; i < model.dof(); ++i)
        if (!joint_dissipation(model.coordinate(i), model.coordinate(i).qd).is_zero()) return true;
    return false;
}

void add_actuator_terms(const Model& model, Dynamics& d) {
    const int n = model.dof();
    const auto qd = model.qd();
    d.D.assign(n, 0);
    for (int i = 0; i < n; ++i) {
        const Joint& j = model.coordinate(i);
        const GiNaC::ex r = reflected_inertia(j);
        if (!r.is_zero()) d.M[i][i] = d.simplified ? trig_canonical(d.M[i][i] + r) : d.M[i][i] + r;
        d.D[i] = joint_dissipation(j, qd[i]);
    }
}

std::string coulomb_friction_statement(const Model& model) {
    bool smooth = false, sign = false;
    for (int i = 0; i < model.dof(); ++i) {
        const auto& f = model.coordinate(i).friction;
        if (!f || f->coulomb.is_zero()) continue;
        (f->model == CoulombModel::Smooth ? smooth : sign) = true;
    }
    std::string s;
    if (smooth) s += "Coulomb friction (smooth model): f_c*tanh(qdot/eps) in D\n";
    if (sign) s += "Coulomb friction (sign model): f_c*csgn(qdot) in D, csgn = sign (csgn(0) = 0)\n";
    return s;
}

GiNaC::ex potential_energy(const Model& model, const Kinematics& kin) {
    GiNaC::ex V = 0;
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& link = model.links[i];
        if (!link.mass.is_zero()) V -= link.mass * dot(model.gravity, kin.links[i].com);
        if (link.joint.spring_stiffness) {
            const GiNaC::ex stretch = link.joint.q - link.joint.spring_rest;
            V += *link.joint.spring_stiffness * stretch * stretch / 2;
        }
    }
    return V;
}

}  // namespace eomgen
