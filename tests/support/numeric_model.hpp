// A numeric instance of an eomgen::Model: every expression of the parsed model
// evaluated (GiNaC subs + evalf) at a parameter assignment, stored as doubles in
// Eigen types. This is the input of the independent references (numeric_rne,
// kdl_oracle); it uses the Model struct only, no code of src/kinematics or
// src/dynamics.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen::test {

struct NumericLink {
    std::string name;
    int parent = -1;                  // index into NumericModel::links, -1 = base
    JointType type = JointType::Revolute;
    int coordinate = -1;              // index of the joint's coordinate in q, -1 when fixed
    std::string coordinate_name;      // "" when fixed
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
    Eigen::Isometry3d pre = Eigen::Isometry3d::Identity();   // parent frame -> joint frame
    Eigen::Isometry3d post = Eigen::Isometry3d::Identity();  // moved joint frame -> link frame
    double mass = 0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();      // link frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the com, link-frame axes
    bool has_spring = false;
    double spring_stiffness = 0;
    double spring_rest = 0;
    double damping = 0;               // viscous coefficient b (0 when none)
    double rotor_inertia = 0;         // J_m of the joint's rotor (0 when none)
    double gear_ratio = 1;            // r: the rotor turns r times as fast as the joint
    double friction_viscous = 0;      // b_v of `friction:`
    double friction_coulomb = 0;      // f_c of `friction:`
    bool coulomb_sign = false;        // sign(qd) instead of tanh(qd / smoothing)
    double friction_smoothing = 1e-3; // epsilon of the smooth model
};

/// An extra frame (`frames:`), fixed to link `parent`: X_frame = X_parent · origin.
struct NumericFrame {
    std::string name;
    int parent = -1;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

struct NumericModel {
    std::string name;
    std::vector<NumericLink> links;     // parents precede children (as in the model)
    std::vector<NumericFrame> frames;   // the model's extra frames, in order
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // base frame
    std::vector<int> coordinate_links;  // q_i moves links[coordinate_links[i]]
    std::vector<std::string> coordinate_names;
    std::map<std::string, double> parameters;  // the values used (defaults + overrides)

    NumericModel() = default;
    /// Evaluates `model` at its parameters' defaults, each overridden by `overrides`
    /// where given. Throws std::invalid_argument when an override names no parameter
    /// and std::runtime_error when an expression needs a parameter without a value.
    explicit NumericModel(const Model& model, const std::map<std::string, double>& overrides = {});

    int dof() const { return static_cast<int>(coordinate_links.size()); }
    /// True when every link hangs from the one before it (the first from the base).
    bool is_chain() const;
    /// True when some link has zero mass (M may then be singular).
    bool has_massless_link() const;
};

/// The substitution map parameter symbol -> value for `model` with `overrides`
/// (parameters without a value in either are left out). Throws like NumericModel.
GiNaC::exmap parameter_values(const Model& model, const std::map<std::string, double>& overrides = {});

/// The value of `e` after substituting `values`; throws std::runtime_error (naming
/// `what`) when the result is not a finite real number, e.g. a parameter has no value.
double evaluate(const GiNaC::ex& e, const GiNaC::exmap& values, const std::string& what = "expression");

}  // namespace eomgen::test
