// The names a header template declares (src/emitters/cpp_declared_names.cpp), which a
// coordinate's local in the generated header may not hide.
#include <gtest/gtest.h>

#include "emitters/cpp_declared_names.hpp"
#include "emitters/templates.hpp"

namespace {

using eomgen::cpp_declared_names;

TEST(CppDeclaredNames, ReadsTheOutermostNamespacesDeclarationsOnly) {
    const std::string text = R"(// do not edit: mass_matrix_in_a_comment
#pragma once
#define EOMGEN_MACRO(x) x
namespace {{namespace}} {
constexpr int dof = {{dof}};
using Vector = Eigen::Matrix<double, dof, 1>;
template <typename Scalar>
struct ParametersT {
    Scalar member = 1;
};
namespace detail {
inline double helper(double inner) { return inner; }
}  // namespace detail
inline Vector mass_matrix(const Vector& q, const ParametersT<double>& p = default_values) {
    const double local = 2 * q[0];
    const char* s = "string_name(";
    return Vector::Constant(local);
}
template <typename Scalar>
inline Eigen::Matrix<Scalar, 4, 4> frame_pose(int frame, const Vector& q);
const Parameters default_values{};
}  // namespace {{namespace}}
)";
    const std::set<std::string> expected = {"dof", "Vector", "ParametersT", "detail", "mass_matrix", "frame_pose",
                                            "default_values"};
    EXPECT_EQ(cpp_declared_names(text), expected);
}

// A fragment for another header's namespace (no namespace of its own): its top level.
TEST(CppDeclaredNames, AFragmentDeclaresAtItsTopLevel) {
    EXPECT_EQ(cpp_declared_names("constexpr int n_base = 3;\ninline void base_regressor(int k) { int j = k; }\n"),
              (std::set<std::string>{"n_base", "base_regressor"}));
}

// The shipped templates: every function, type and constant of the generated API.
TEST(CppDeclaredNames, TheHeaderTemplatesDeclareTheGeneratedApi) {
    const std::set<std::string> header = cpp_declared_names(eomgen::cpp_header_template());
    for (const char* name : {"mass_matrix", "bias", "gravity", "coriolis", "inverse_dynamics", "forward_dynamics",
                             "kinetic_energy", "potential_energy", "inverse_dynamics_derivatives",
                             "forward_dynamics_derivatives", "frame_pose", "frame_jacobian", "frame_jacobian_dot_qd",
                             "center_of_mass", "Parameters", "ParametersT", "Vector", "Matrix", "dof", "n_links",
                             "frame_names", "default_parameters", "detail"})
        EXPECT_TRUE(header.count(name)) << name;
    for (const char* local : {"i", "k", "x", "s"}) EXPECT_FALSE(header.count(local)) << local;
    const std::set<std::string> regressor = cpp_declared_names(eomgen::regressor_template());
    EXPECT_TRUE(regressor.count("regressor") && regressor.count("standard_parameters") && regressor.count("n_standard"));
}

}  // namespace
