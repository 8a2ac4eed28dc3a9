#include "support/numeric_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eomgen::test {

GiNaC::exmap parameter_values(const Model& model, const std::map<std::string, double>& overrides) {
    for (const auto& [name, value] : overrides) {
        (void)value;
        if (!model.find_parameter(name))
            throw std::invalid_argument("model '" + model.name + "' has no parameter '" + name + "'");
    }
    GiNaC::exmap m;
    for (const auto& p : model.parameters) {
        auto it = overrides.find(p.name);
        if (it != overrides.end())
            m[p.symbol] = GiNaC::numeric(it->second);
        else if (p.value)
            m[p.symbol] = GiNaC::numeric(*p.value);
    }
    return m;
}

double evaluate(const GiNaC::ex& e, const GiNaC::exmap& values, const std::string& what) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(values));
    if (GiNaC::is_a<GiNaC::numeric>(v)) {
        const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
        if (n.is_real()) {
            const double d = n.to_double();
            if (std::isfinite(d)) return d;
        }
    }
    std::ostringstream s;
    s << "cannot evaluate " << what << " = " << e << " to a finite real number (got " << v
      << "; does a parameter lack a value?)";
    throw std::runtime_error(s.str());
}

namespace {

Eigen::Vector3d vec(const Vec3& v, const GiNaC::exmap& values, const std::string& what) {
    return Eigen::Vector3d(evaluate(v[0], values, what), evaluate(v[1], values, what),
                           evaluate(v[2], values, what));
}

Eigen::Matrix3d mat(const Mat3& A, const GiNaC::exmap& values, const std::string& what) {
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = evaluate(A[i][j], values, what);
    return r;
}

Eigen::Isometry3d iso(const Transform& t, const GiNaC::exmap& values, const std::string& what) {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.linear() = mat(t.R, values, what + " rotation");
    x.translation() = vec(t.p, values, what + " translation");
    return x;
}

}  // namespace

NumericModel::NumericModel(const Model& model, const std::map<std::string, double>& overrides) {
    // A reference for coupled joints is the full model reduced by the coupling
    // (joint_coupling_test.cpp), not one that reads eomgen's resolution of it.
    if (model.has_couplings())
        throw std::invalid_argument("model '" + model.name + "' has coupled joints: compare it with the full model, "
                                    "reduced by the coupling's Jacobian");
    const GiNaC::exmap values = parameter_values(model, overrides);
    name = model.name;
    for (const auto& [sym, val] : values)
        parameters[GiNaC::ex_to<GiNaC::symbol>(sym).get_name()] = GiNaC::ex_to<GiNaC::numeric>(val).to_double();
    gravity = vec(model.gravity, values, "gravity");
    coordinate_links = model.coordinate_links;
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& l = model.links[i];
        const std::string w = "link '" + l.name + "' ";
        NumericLink n;
        n.name = l.name;
        n.parent = l.parent;
        n.type = l.joint.type;
        n.coordinate = model.coordinate_index(static_cast<int>(i));
        if (l.joint.type != JointType::Fixed) n.coordinate_name = l.joint.name;
        n.axis = vec(l.joint.axis, values, w + "joint axis");
        if (n.axis.norm() > 0) n.axis.normalize();
        n.pre = iso(l.pre, values, w + "pre");
        n.post = iso(l.post, values, w + "post");
        n.mass = evaluate(l.mass, values, w + "mass");
        n.com = vec(l.com, values, w + "com");
        n.inertia = mat(l.inertia, values, w + "inertia");
        if (l.joint.spring_stiffness) {
            n.has_spring = true;
            n.spring_stiffness = evaluate(*l.joint.spring_stiffness, values, w + "spring stiffness");
            n.spring_rest = evaluate(l.joint.spring_rest, values, w + "spring rest");
        }
        if (l.joint.damping) n.damping = evaluate(*l.joint.damping, values, w + "damping");
        if (l.joint.rotor) {
            n.rotor_inertia = evaluate(l.joint.rotor->inertia, values, w + "rotor inertia");
            n.gear_ratio = evaluate(l.joint.rotor->gear_ratio, values, w + "gear ratio");
        }
        if (l.joint.friction) {
            n.friction_viscous = evaluate(l.joint.friction->viscous, values, w + "viscous friction");
            n.friction_coulomb = evaluate(l.joint.friction->coulomb, values, w + "Coulomb friction");
            n.coulomb_sign = l.joint.friction->model == CoulombModel::Sign;
            n.friction_smoothing = evaluate(l.joint.friction->smoothing, values, w + "friction smoothing");
        }
        links.push_back(n);
    }
    for (int l : coordinate_links) coordinate_names.push_back(links[l].coordinate_name);
    for (const Frame& f : model.frames) frames.push_back({f.name, f.parent, iso(f.origin, values, "frame '" + f.name + "'")});
}

bool NumericModel::is_chain() const {
    for (size_t i = 0; i < links.size(); ++i)
        if (links[i].parent != static_cast<int>(i) - 1) return false;
    return true;
}

bool NumericModel::has_massless_link() const {
    for (const auto& l : links)
        if (!(l.mass > 0)) return true;
    return false;
}

}  // namespace eomgen::test
