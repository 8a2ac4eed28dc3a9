#include "support/kdl_denavit.hpp"

#include <ginac/ginac.h>
#include <kdl/frames.hpp>
#include <kdl/segment.hpp>
#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace eomgen::test {

namespace {

KDL::RigidBodyInertia inertia_of(const NumericLink& l) {
    const Eigen::Matrix3d& I = l.inertia;
    return KDL::RigidBodyInertia(l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
                                 KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

}  // namespace

bool is_denavit_model(const std::string& path) {
    const YAML::Node links = YAML::LoadFile(path)["links"];
    if (!links || !links.IsSequence() || links.size() == 0) return false;
    for (const auto& l : links)
        if (!l["dh"] && !l["mdh"]) return false;
    return true;
}

KDL::Chain kdl_chain_from_denavit(const std::string& path, const Model& model, const NumericModel& m,
                                  bool swap_conventions) {
    const YAML::Node links = YAML::LoadFile(path)["links"];
    if (!links || links.size() != m.links.size())
        throw std::invalid_argument(path + ": the YAML links do not match the model's");
    GiNaC::symtab table = model.symbols();
    table["pi"] = GiNaC::Pi;
    const GiNaC::exmap values = parameter_values(model, m.parameters);  // the values m was evaluated at
    KDL::Chain chain;
    for (size_t i = 0; i < links.size(); ++i) {
        const YAML::Node l = links[i];
        const NumericLink& nl = m.links[i];
        const std::string name = l["name"].as<std::string>();
        if (name != nl.name) throw std::invalid_argument(path + ": link " + name + " out of order");
        if (l["parent"] && (i == 0 || l["parent"].as<std::string>() != m.links[i - 1].name))
            throw std::invalid_argument(path + ": not a chain at link " + name);
        const bool modified = static_cast<bool>(l["mdh"]);
        const YAML::Node row = modified ? l["mdh"] : l["dh"];
        if (!row) throw std::invalid_argument(path + ": link " + name + " is not placed by dh or mdh");
        auto value = [&](const char* key) {
            if (!row[key]) return 0.0;
            GiNaC::parser reader(table, true);
            return evaluate(reader(row[key].as<std::string>()), values, name + " " + key);
        };
        const double a = value("a"), alpha = value("alpha"), d = value("d"), theta = value("theta");
        const std::string type = l["joint"] && l["joint"]["type"] ? l["joint"]["type"].as<std::string>() : "revolute";
        KDL::Joint joint(name + "_fixed", KDL::Joint::None);
        if (type == "revolute")
            joint = KDL::Joint(nl.coordinate_name, KDL::Joint::RotZ);
        else if (type == "prismatic")
            joint = KDL::Joint(nl.coordinate_name, KDL::Joint::TransZ);
        else if (type != "fixed")
            throw std::invalid_argument(path + ": joint type " + type);
        if (modified == swap_conventions) {
            chain.addSegment(KDL::Segment(name, joint, KDL::Frame::DH(a, alpha, d, theta), inertia_of(nl)));
        } else {
            chain.addSegment(KDL::Segment(name + "_mdh", KDL::Joint(name + "_mdh_fixed", KDL::Joint::None),
                                          KDL::Frame::DH_Craig1989(a, alpha, d, theta)));
            chain.addSegment(KDL::Segment(name, joint, KDL::Frame::Identity(), inertia_of(nl)));
        }
    }
    if (static_cast<int>(chain.getNrOfJoints()) != m.dof())
        throw std::invalid_argument(path + ": the chain's joint count differs from the model's");
    return chain;
}

}  // namespace eomgen::test
