#include "dynamics/link_energy.hpp"

#include "dynamics/lagrange.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

using GiNaC::ex;

std::vector<LinkEnergy> link_energies(const Model& model) {
    const Kinematics kin = forward_kinematics(model);
    std::vector<LinkEnergy> out;
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& link = model.links[i];
        const LinkKinematics& lk = kin.links[i];
        LinkEnergy e;
        e.link = link.name;
        e.has_mass = !link.mass.is_zero();
        e.has_inertia = link.has_inertia;
        for (int c = 0; c < 3; ++c) {
            e.com[c] = trig_canonical(lk.com[c]);
            e.velocity[c] = trig_canonical(time_derivative(model, lk.com[c]));
        }
        e.v2 = trig_canonical(dot(e.velocity, e.velocity));
        Mat3 Rdot;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) Rdot[r][c] = time_derivative(model, lk.R[r][c]);
        const Mat3 W = mul(transpose(lk.R), Rdot);  // [ω]× in link axes
        e.omega = {trig_canonical(W[2][1]), trig_canonical(W[0][2]), trig_canonical(W[1][0])};
        ex T = 0, V = 0;
        if (e.has_mass) {
            T += link.mass * e.v2 / 2;
            V -= link.mass * dot(model.gravity, lk.com);
        }
        if (e.has_inertia) T += dot(e.omega, mul(link.inertia, e.omega)) / 2;
        if (link.joint.spring_stiffness) {
            const ex stretch = link.joint.q - link.joint.spring_rest;
            V += *link.joint.spring_stiffness * stretch * stretch / 2;
        }
        e.T = trig_canonical(T);
        e.V = trig_canonical(V);
        out.push_back(e);
    }
    return out;
}

}  // namespace eomgen
