// eomgen check (docs/expected-file.md): the lecture results shipped as models/*.expected.yaml
// pass; deliberately wrong versions (a 1/2 for a 1/3, a flipped sign, a missing
// term) are caught with the entry named; bad input exits 2 with FILE:LINE:COL.
//
// Known answers and the slides' slips (see the comments in the expected files):
// - Lecture 2 says its four centripetal coefficients h11, h12, h21, h22 are "all
//   different". For the 2R arm h11 = h22 = 0 and h21 = -h12 = m2 l1 lc2 S2, and the
//   Coriolis coefficient c21 = 0: h_ii = Γ_iii = ½ ∂M_ii/∂q_i vanishes because M_11
//   and M_22 do not depend on their own coordinate (only on theta2, and M_22 on
//   nothing). exam_Lecture2CentripetalDiagonalVanishes checks it.
// - Lecture 1's cart–spring–pendulum is linearized from the start (bob at x + l θ);
//   the exact equations (with cos θ and θ̇² terms) are what eomgen derives, and
//   their linearization is the slides' (linearize_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dynamics/lagrange.hpp"
#include "simplification/trig_canonical.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace fs = std::filesystem;
using namespace eomgen;
using eomgen::test::run_command;

namespace {

test::CommandResult check(const std::string& model, const std::string& expected) {
    return run_command(test::eomgen_binary() + " check '" + test::model_path(model) + "' '" + expected + "'");
}

std::string write_temp(const std::string& name, const std::string& text) {
    static const std::string dir = test::make_temp_dir("eomgen-check-test");
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST(Check, ExamShippedLectureResultsPass) {
    for (const std::string model : {"two_link_planar", "two_link_general", "cart_spring_pendulum"}) {
        SCOPED_TRACE(model);
        const auto r = check(model + ".yaml", test::model_path(model + ".expected.yaml"));
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_EQ(r.output.find("differs"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("M[1][1]: ok"), std::string::npos) << r.output;
    }
}

TEST(Check, WrongFractionIsCaughtWithTheDifference) {
    // m1/2 typed for the slides' m1/3 in M11.
    const auto path = write_temp("wrong_fraction.yaml",
                                 "M:\n  - [\"(m1/2 + m2)*L1^2 + m2*L1*L2*C2 + m2*L2^2/3\", null]\n  - null\n"
                                 "M22_is_fine: null\n");
    // An unknown key is bad input, so write the file without it first.
    const auto ok_path = write_temp("wrong_fraction_ok.yaml",
                                    "M:\n  - [\"(m1/2 + m2)*L1^2 + m2*L1*L2*C2 + m2*L2^2/3\", null]\n"
                                    "  - [null, \"m2*L2^2/3\"]\n");
    const auto r = check("two_link_planar.yaml", ok_path);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("M[1][1]: differs by m1*L1^2/6"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("M[2][2]: ok"), std::string::npos) << r.output;
    const auto bad = check("two_link_planar.yaml", path);
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("wrong_fraction.yaml:4:1: error: unknown key"), std::string::npos) << bad.output;
}

TEST(Check, FlippedSignIsCaught) {
    const auto path = write_temp("flipped_sign.yaml",
                                 "G:\n  - \"(m1/2 + m2)*g*L1*C1 - m2*g*L2*C12/2\"\n  - \"m2*g*L2*C12/2\"\n");
    const auto r = check("two_link_planar.yaml", path);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("G[1]: differs by -m2*L2*g*C12"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("G[2]: ok"), std::string::npos) << r.output;
}

TEST(Check, MissingTermIsCaught) {
    // H1 without the centripetal term -m2 L1 L2 S2 theta2_dot^2 / 2.
    const auto path = write_temp("missing_term.yaml",
                                 "H: [\"-m2*L1*L2*S2*theta1_dot*theta2_dot\", \"m2*L1*L2*sin(theta2)*theta1_dot^2/2\"]\n");
    const auto r = check("two_link_planar.yaml", path);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("H[1]: differs by m2*L1*L2*S2*theta2_dot^2/2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("H[2]: ok"), std::string::npos) << r.output;
}

TEST(Check, TheSlidesCentripetalClaimWouldFail) {
    // Taking "all four are different" at its word, e.g. a nonzero h11 in H1, fails.
    const auto path = write_temp("h11_nonzero.yaml",
                                 "H:\n  - \"m2*l1*lc2*S2*theta1_dot^2 - m2*l1*lc2*S2*theta2_dot^2 - "
                                 "2*m2*l1*lc2*S2*theta1_dot*theta2_dot\"\n  - null\n");
    const auto r = check("two_link_general.yaml", path);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("H[1]: differs by m2*l1*lc2*S2*theta1_dot^2"), std::string::npos) << r.output;
}

TEST(Check, ExamLecture2CentripetalDiagonalVanishes) {
    const Model model = load_model(test::model_path("two_link_general.yaml"));
    const Dynamics d = derive_lagrange(model);
    EXPECT_TRUE(trig_is_zero(d.centripetal_coefficients[0][0]));
    EXPECT_TRUE(trig_is_zero(d.centripetal_coefficients[1][1]));
    EXPECT_TRUE(trig_is_zero(d.centripetal_coefficients[0][1] + d.centripetal_coefficients[1][0]));
    EXPECT_FALSE(trig_is_zero(d.centripetal_coefficients[0][1]));
    EXPECT_TRUE(trig_is_zero(d.coriolis_coefficients[1][0]));
    EXPECT_TRUE(trig_is_zero(d.coriolis_coefficients[0][0] - 2 * d.centripetal_coefficients[0][1]));
}

TEST(Check, BadInputExitsTwoWithLocation) {
    const auto wrong_size = write_temp("wrong_size.yaml", "G: [\"0\"]\n");
    auto r = check("two_link_planar.yaml", wrong_size);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("wrong_size.yaml:1:4: error:"), std::string::npos) << r.output;
    const auto unknown_name = write_temp("unknown_name.yaml", "T: \"m3*theta1_dot^2\"\n");
    r = check("two_link_planar.yaml", unknown_name);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("unknown_name.yaml:1:4: error: unknown name 'm3'"), std::string::npos) << r.output;
    const auto syntax = write_temp("syntax.yaml", "M: [[\"1\", \"2\"]\n");
    r = check("two_link_planar.yaml", syntax);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("syntax.yaml:"), std::string::npos) << r.output;
}

TEST(Check, PotentialEnergyUpToAConstantPasses) {
    // The slides' V of the cart-spring-pendulum, measured from the bob's lowest point:
    // eomgen's (from the pivot) plus m g l.
    const auto slides = write_temp("slides_v.yaml", "V: \"k*x^2/2 + m*g*l*(1 - cos(theta))\"\n");
    auto r = check("cart_spring_pendulum.yaml", slides);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("V: ok (equal up to the constant "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 entry checked: 1 ok, 0 differ"), std::string::npos) << r.output;
    // A difference that depends on the coordinates still fails.
    const auto wrong = write_temp("wrong_v.yaml", "V: \"k*x^2/2 + m*g*l*(1 - cos(theta)) + x\"\n");
    r = check("cart_spring_pendulum.yaml", wrong);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("V: differs by "), std::string::npos) << r.output;
    // T is not defined up to a constant.
    const auto t = write_temp("wrong_t.yaml",
                              "T: \"m*(x_dot^2 + 2*l*cos(theta)*x_dot*theta_dot + l^2*theta_dot^2)/2 + 1\"\n");
    r = check("cart_spring_pendulum.yaml", t);
    EXPECT_EQ(r.status, 1) << r.output;
}

TEST(Check, AnotherFactorizationOfHPassesUnlessTheChristoffelCIsDemanded) {
    // For the 2R arm with h = m2 L1 L2 S2 / 2, C' = [[-2h qd2, -h qd2], [h qd1, 0]]
    // gives C' qd = H as the Christoffel C = [[-h qd2, -h (qd1 + qd2)], [h qd1, 0]] does.
    const std::string other =
        "C:\n"
        "  - [\"-m2*L1*L2*S2*theta2_dot\", \"-m2*L1*L2*S2*theta2_dot/2\"]\n"
        "  - [\"m2*L1*L2*S2*theta1_dot/2\", \"0\"]\n";
    const auto path = write_temp("other_c.yaml", other);
    auto r = check("two_link_planar.yaml", path);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("C[1][1]: ok (another factorization: it differs from the Christoffel C by "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("C[1][2]: ok (another factorization"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("C[2][1]: ok\n"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("4 entries checked: 4 ok, 0 differ"), std::string::npos) << r.output;
    // --christoffel: the first row fails, and says that it is still a factorization.
    r = run_command(test::eomgen_binary() + " check --christoffel '" + test::model_path("two_link_planar.yaml") +
                    "' '" + path + "'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("C[1][1]: differs by "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(but row 1 gives C q_dot = H: a valid factorization, not the Christoffel one)"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("4 entries checked: 2 ok, 2 differ"), std::string::npos) << r.output;
    // A row whose C q_dot is not H fails.
    const auto wrong = write_temp("wrong_c.yaml",
                                  "C:\n"
                                  "  - [\"-m2*L1*L2*S2*theta2_dot\", \"-m2*L1*L2*S2*theta2_dot\"]\n"
                                  "  - [\"m2*L1*L2*S2*theta1_dot/2\", \"0\"]\n");
    r = check("two_link_planar.yaml", wrong);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("C[1][2]: differs by "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("another factorization"), std::string::npos) << r.output;
    // Part of a row cannot be judged by C q_dot: it must be the Christoffel entry.
    const auto part = write_temp("part_c.yaml", "C:\n  - [\"-m2*L1*L2*S2*theta2_dot\", null]\n  - null\n");
    r = check("two_link_planar.yaml", part);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("(C is not unique: give the whole row 1 to check C q_dot = H instead)"), std::string::npos)
        << r.output;
}

TEST(Check, AbbreviationsForCoordinatesWithoutDigits) {
    // x and theta: S2 is sin(theta) (the coordinates in order), S_theta and C_theta too.
    const auto path = write_temp("cart_abbreviations.yaml",
                                 "M:\n  - [\"m\", \"m*l*C2\"]\n  - [\"m*l*C_theta\", \"m*l^2\"]\n"
                                 "G: [\"k*x\", \"m*g*l*S_theta\"]\n"
                                 "H: [\"-m*l*S2*theta_dot^2\", \"0\"]\n");
    const auto r = check("cart_spring_pendulum.yaml", path);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("8 entries checked: 8 ok, 0 differ"), std::string::npos) << r.output;
}
