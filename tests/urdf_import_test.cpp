// URDF import (src/model/urdf_import.cpp): the shipped arms in URDF and YAML give
// the same joint-space dynamics, and both agree with KDL built straight from
// urdfdom's parse (support/kdl_from_urdf); chain selection, rejected joint types,
// rotated inertial frames, exact numbers and inconsistent inertia (an error, or a
// warning with --allow-inconsistent-inertia).
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <map>
#include <random>

#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "model/model_loader.hpp"
#include "model/urdf_import.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/kdl_from_urdf.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

#include <urdf_parser/urdf_parser.h>

namespace {

using namespace eomgen;
using eomgen::test::close;
using eomgen::test::DynamicsEvaluator;
using Eigen::VectorXd;

constexpr int kStates = 200;
constexpr double kTol = 1e-9;

std::string urdf_path(const std::string& f) { return test::source_dir() + "/tests/urdf/" + f; }

// YAML vs URDF (Lagrange) vs KDL (from the URDF) on M, H, G at random states.
void compare_arm(const std::string& stem, const std::string& yaml, int dof) {
    SCOPED_TRACE(stem);
    const std::string urdf = test::model_path(stem + ".urdf");
    const Model mu = load_any_model(urdf);
    ASSERT_EQ(mu.dof(), dof);
    const Dynamics du = derive_lagrange(mu);
    const DynamicsEvaluator eu(mu, du);
    std::unique_ptr<DynamicsEvaluator> ey;
    Model my;
    Dynamics dy;
    if (!yaml.empty()) {
        my = load_any_model(test::model_path(yaml));
        ASSERT_EQ(my.dof(), dof);
        dy = derive_lagrange(my);
        ey = std::make_unique<DynamicsEvaluator>(my, dy);
    }
    const test::KdlUrdfChain kdl(urdf, "base_link", "flange");
    ASSERT_EQ(kdl.dof(), dof);
    std::mt19937 rng(7);
    for (int k = 0; k < kStates; ++k) {
        const VectorXd q = test::random_vector(rng, dof, M_PI), qd = test::random_vector(rng, dof, 2),
                       qdd = test::random_vector(rng, dof, 3);
        const auto u = eu(q, qd, qdd);
        ASSERT_TRUE(close(u.M, kdl.mass_matrix(q), kTol)) << "M, state " << k;
        ASSERT_TRUE(close(u.H, kdl.coriolis(q, qd), kTol)) << "H, state " << k;
        ASSERT_TRUE(close(u.G, kdl.gravity(q), kTol)) << "G, state " << k;
        if (ey) {
            const auto y = (*ey)(q, qd, qdd);
            ASSERT_TRUE(close(u.M, y.M, kTol)) << "M urdf/yaml, state " << k;
            ASSERT_TRUE(close(u.H, y.H, kTol)) << "H urdf/yaml, state " << k;
            ASSERT_TRUE(close(u.G, y.G, kTol)) << "G urdf/yaml, state " << k;
        }
    }
}

TEST(UrdfImport, Ur5UrdfYamlAndKdlAgree) { compare_arm("ur5", "ur5.yaml", 6); }
TEST(UrdfImport, PandaUrdfYamlAndKdlAgree) { compare_arm("panda", "panda.yaml", 7); }
TEST(UrdfImport, IiwaUrdfYamlAndKdlAgree) { compare_arm("kuka_iiwa7", "kuka_iiwa7.yaml", 7); }

TEST(UrdfImport, NewtonEulerOfUrdfAgreesWithKdl) {
    const std::string urdf = test::model_path("panda.urdf");
    const Model m = load_urdf(urdf);
    const Dynamics d = derive_newton_euler(m);
    const DynamicsEvaluator e(m, d);
    const test::KdlUrdfChain kdl(urdf, "base_link", "flange");
    std::mt19937 rng(3);
    for (int k = 0; k < 50; ++k) {
        const VectorXd q = test::random_vector(rng, 7, M_PI), qd = test::random_vector(rng, 7, 2),
                       qdd = test::random_vector(rng, 7, 3);
        ASSERT_TRUE(close(e(q, qd, qdd).tau, kdl.inverse_dynamics(q, qd, qdd), kTol)) << "state " << k;
    }
}

TEST(UrdfImport, RootAndTipSelectAChain) {
    const std::string urdf = test::model_path("panda.urdf");
    const Model m = load_any_model(urdf, UrdfOptions{"link2", "link5"});
    ASSERT_EQ(m.dof(), 3);
    EXPECT_EQ(m.coordinate(0).name, "joint3");
    EXPECT_EQ(m.coordinate(2).name, "joint5");
    EXPECT_EQ(m.links.size(), 3u);
    EXPECT_EQ(m.links[0].parent, -1);
    const Dynamics d = derive_lagrange(m);
    const DynamicsEvaluator e(m, d);
    const test::KdlUrdfChain kdl(urdf, "link2", "link5");
    std::mt19937 rng(5);
    for (int k = 0; k < 50; ++k) {
        const VectorXd q = test::random_vector(rng, 3, M_PI), qd = test::random_vector(rng, 3, 2),
                       qdd = test::random_vector(rng, 3, 3);
        const auto v = e(q, qd, qdd);
        ASSERT_TRUE(close(v.M, kdl.mass_matrix(q), kTol));
        ASSERT_TRUE(close(v.tau, kdl.inverse_dynamics(q, qd, qdd), kTol));
    }
    // --root alone keeps the subtree, --tip alone the chain from the URDF's root.
    EXPECT_EQ(load_urdf(urdf, UrdfOptions{"link4", ""}).dof(), 3);
    EXPECT_EQ(load_urdf(urdf, UrdfOptions{"", "link3"}).dof(), 3);
}

void expect_error(const std::string& path, const UrdfOptions& o, int line, const std::string& substring) {
    try {
        load_any_model(path, o);
        FAIL() << path << " accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.where().file, path);
        if (line >= 0) {  // -1: some line
            EXPECT_EQ(e.where().line, line) << e.what();
        }
        EXPECT_NE(std::string(e.what()).find(substring), std::string::npos) << e.what();
    }
}

// A text cut off inside a UTF-8 sequence (found by urdf_import_fuzz): tinyxml would
// read past its end; it is refused at the byte, with its line and column.
TEST(UrdfImport, TextThatIsNotUtf8IsRefusedBeforeTheXmlParserReadsIt) {
    const std::string text = "<robot name=\"r\">\n  <link name=\"a\xe4\xe4\x36\xe4";
    try {
        parse_urdf(text, "cut.urdf");
        FAIL() << "accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.where().file, "cut.urdf");
        EXPECT_EQ(e.where().line, 2);
        EXPECT_EQ(e.where().column, 16);
        EXPECT_NE(std::string(e.what()).find("not valid UTF-8 (byte 228 at position 33)"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parse_urdf("<robot name=\"r\">\x01</robot>", "control.urdf"), ModelError);
}

TEST(UrdfImport, RejectsFloatingAndPlanarJointsNamingThem) {
    expect_error(urdf_path("floating_joint.urdf"), {}, 8, "joint 'free_flyer' is floating");
    expect_error(urdf_path("planar_joint.urdf"), {}, 8, "joint 'table_slide' is planar");
}

TEST(UrdfImport, RejectsBadSelections) {
    const std::string urdf = test::model_path("panda.urdf");
    expect_error(urdf, UrdfOptions{"nowhere", ""}, 0, "--root: the URDF has no link 'nowhere'");
    expect_error(urdf, UrdfOptions{"link5", "link2"}, -1, "is not below the root link 'link5'");
    expect_error(test::model_path("ur5.yaml"), UrdfOptions{"", "link3"}, 0, "URDF model only");
}

TEST(UrdfImport, RotatedInertialFrameEqualsPreRotatedTensor) {
    const Model a = load_urdf(urdf_path("rotated_inertia.urdf"));
    const Model b = load_urdf(urdf_path("rotated_inertia_prerotated.urdf"));
    const Dynamics da = derive_lagrange(a), db = derive_lagrange(b);
    const DynamicsEvaluator ea(a, da), eb(b, db);
    std::mt19937 rng(11);
    for (int k = 0; k < 50; ++k) {
        const VectorXd q = test::random_vector(rng, 2, M_PI), qd = test::random_vector(rng, 2, 2),
                       qdd = test::random_vector(rng, 2, 3);
        ASSERT_TRUE(close(ea(q, qd, qdd).M, eb(q, qd, qdd).M, 1e-12));
        ASSERT_TRUE(close(ea(q, qd, qdd).tau, eb(q, qd, qdd).tau, 1e-12));
    }
}

TEST(UrdfImport, KeepsDecimalsAndRightAnglesExact) {
    const Model m = load_urdf(test::model_path("panda.urdf"));
    EXPECT_TRUE(m.links[0].mass.is_equal(GiNaC::numeric(4970684, 1000000)));
    EXPECT_TRUE(m.links[0].pre.p[2].is_equal(GiNaC::numeric(333, 1000)));
    // joint2: rpy (-pi/2, 0, 0) becomes the exact rotation.
    EXPECT_TRUE(m.links[1].pre.R[1][2].is_equal(1));
    EXPECT_TRUE(m.links[1].pre.R[1][1].is_zero());
    // The fixed flange is kept as a fixed-joint link.
    EXPECT_EQ(m.links.back().joint.type, JointType::Fixed);
}

// tests/urdf/inconsistent_inertia.urdf: link 'arm' (its <link> at 7:3) has principal
// moments 0.01, 0.02, 0.05, and 0.01 + 0.02 < 0.05.
const char* const kArmInertia =
    "inertia of link 'arm' breaks the triangle inequality: principal moments 0.01, 0.02, 0.05, and 0.01 + 0.02 < 0.05 "
    "(each principal moment must be at most the sum of the other two)";

// A published tensor that breaks the triangle inequality is a warning;
// --strict-inertia makes it the error a YAML model gives.
TEST(UrdfImport, InconsistentInertiaIsAWarningOrWithStrictInertiaAnError) {
    const std::string path = urdf_path("inconsistent_inertia.urdf");
    Model m;
    ASSERT_NO_THROW(m = load_any_model(path));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0].text(),
              path + ":7:3: warning: " + kArmInertia + "; used as given (--strict-inertia refuses it)");
    ModelOptions strict;
    strict.strict_inertia = true;
    try {
        load_any_model(path, {}, strict);
        FAIL() << "accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(std::string(e.what()), path + ":7:3: error: " + kArmInertia +
                                             "; to use it as given, pass --allow-inconsistent-inertia");
    }
}

TEST(UrdfImport, AllowInconsistentInertiaMakesItAWarning) {
    const std::string path = urdf_path("inconsistent_inertia.urdf");
    ModelOptions allow;
    allow.allow_inconsistent_inertia = true;
    Model m;
    ASSERT_NO_THROW(m = load_any_model(path, {}, allow));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0].text(),
              path + ":7:3: warning: " + kArmInertia + "; used as given (inconsistent inertia allowed)");
    ASSERT_EQ(m.dof(), 1);
    EXPECT_TRUE(m.links[0].inertia[1][1].is_equal(GiNaC::numeric(5, 100)));  // as written
    // The shipped URDF arms are consistent.
    for (const char* arm : {"ur5.urdf", "panda.urdf", "kuka_iiwa7.urdf"})
        EXPECT_TRUE(load_urdf(test::model_path(arm)).warnings.empty()) << arm;
}

TEST(UrdfImport, AllowInconsistentInertiaFlagThroughTheProgram) {
    const std::string path = urdf_path("inconsistent_inertia.urdf");
    const std::string dir = test::make_temp_dir("eomgen-urdf-inertia");
    const std::string json = dir + "/arm.json", err = dir + "/stderr.txt";
    const std::string derive = test::eomgen_binary() + " derive '" + path + "' -q --json '" + json + "'";
    EXPECT_EQ(test::run_command(derive + " --strict-inertia 2>'" + err + "'", false).status, 2);
    EXPECT_EQ(test::read_file(err).rfind(path + ":7:3: error: " + kArmInertia, 0), 0u) << test::read_file(err);
    EXPECT_FALSE(std::filesystem::exists(json));
    EXPECT_EQ(test::run_command(derive + " --strict-inertia --allow-inconsistent-inertia 2>'" + err + "'", false).status, 0);
    EXPECT_EQ(test::read_file(err),
              path + ":7:3: warning: " + kArmInertia + "; used as given (inconsistent inertia allowed)\n");
    EXPECT_TRUE(std::filesystem::exists(json));
    std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------
// Published descriptions: the classes that stopped 45 of 71 of them, each
// in a small file of tests/urdf/.

// tau and M of `path` read with `options` against KDL's tree solver on the URDF itself
// (kdl_tree_from_urdf: urdfdom's parse, none of eomgen's), joints matched by their URDF
// names, the locked joints at `locked` (name -> value; velocity and acceleration 0).
// A <mimic> joint that is not locked follows its leader as urdfdom reads the mimic
// (q = m q_leader + c, through followers of followers): KDL's full tree at q_all = S q + c,
// reduced by the coupling's Jacobian (tau_r = Sᵀ tau, M_r = Sᵀ M S by unit accelerations).
void expect_tau_matches_kdl_tree(const std::string& path, const ModelOptions& options,
                                 const std::map<std::string, double>& locked) {
    SCOPED_TRACE(path);
    const Model m = load_any_model(path, {}, options);
    const DynamicsEvaluator e(m, derive_lagrange(m));
    const auto tree = test::kdl_tree_from_urdf(path);
    KDL::TreeIdSolver_RNE solver(*tree, KDL::Vector(0, 0, -9.81)), no_gravity(*tree, KDL::Vector::Zero());
    std::map<std::string, unsigned> q_nr;
    for (const auto& [name, element] : tree->getSegments())
        if (GetTreeElementSegment(element).getJoint().getType() != KDL::Joint::None)
            q_nr[GetTreeElementSegment(element).getJoint().getName()] = GetTreeElementQNr(element);
    const unsigned nj = tree->getNrOfJoints();
    // Each KDL joint as (coordinate, factor, offset): q_k = factor q_coordinate + offset.
    struct Drive {
        int coordinate = -1;
        double factor = 0, offset = 0;
    };
    std::map<std::string, Drive> by_name;
    for (int i = 0; i < m.dof(); ++i) {
        const Joint& j = m.coordinate(i);
        by_name[j.source_name.empty() ? j.name : j.source_name] = {i, 1, 0};
    }
    for (const auto& [name, value] : locked) by_name[name] = {-1, 0, value};
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
    ASSERT_TRUE(urdf);
    for (bool changed = true; changed;) {  // followers of followers, until nothing changes
        changed = false;
        for (const auto& [name, joint] : urdf->joints_) {
            if (!joint->mimic || joint->type == urdf::Joint::FIXED || by_name.count(name)) continue;
            const auto lead = by_name.find(joint->mimic->joint_name);
            if (lead == by_name.end()) continue;
            const Drive& d = lead->second;
            by_name[name] = {d.coordinate, joint->mimic->multiplier * d.factor,
                             joint->mimic->multiplier * d.offset + joint->mimic->offset};
            changed = true;
        }
    }
    ASSERT_EQ(q_nr.size(), by_name.size()) << "a KDL joint that is neither a coordinate, locked nor coupled";
    std::vector<Drive> drive(nj);
    for (const auto& [name, nr] : q_nr) drive[nr] = by_name.at(name);
    auto reduced_tau = [&](KDL::TreeIdSolver_RNE& s, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
        KDL::JntArray kq(nj), kqd(nj), kqdd(nj), ktau(nj);
        for (unsigned k = 0; k < nj; ++k) {
            const Drive& d = drive[k];
            kq(k) = d.offset + (d.coordinate >= 0 ? d.factor * q(d.coordinate) : 0.0);
            if (d.coordinate >= 0) {
                kqd(k) = d.factor * qd(d.coordinate);
                kqdd(k) = d.factor * qdd(d.coordinate);
            }
        }
        EXPECT_GE(s.CartToJnt(kq, kqd, kqdd, KDL::WrenchMap(), ktau), 0);
        VectorXd tau = VectorXd::Zero(m.dof());
        for (unsigned k = 0; k < nj; ++k)
            if (drive[k].coordinate >= 0) tau(drive[k].coordinate) += drive[k].factor * ktau(k);
        return tau;
    };
    std::mt19937 rng(30);
    const int n = m.dof();
    for (int k = 0; k < 50; ++k) {
        const VectorXd q = test::random_vector(rng, n, M_PI), qd = test::random_vector(rng, n, 2),
                       qdd = test::random_vector(rng, n, 3);
        const auto v = e(q, qd, qdd);
        const VectorXd tau = reduced_tau(solver, q, qd, qdd);
        for (int i = 0; i < n; ++i)
            ASSERT_NEAR(v.tau(i), tau(i), 1e-9 * (1 + std::fabs(tau(i)))) << "tau_" << i << ", state " << k;
        if (k % 5) continue;
        const VectorXd zero = VectorXd::Zero(n);
        for (int j = 0; j < n; ++j) {
            const VectorXd column = reduced_tau(no_gravity, q, zero, VectorXd::Unit(n, j));
            for (int i = 0; i < n; ++i)
                ASSERT_NEAR(v.M(i, j), column(i), 1e-9 * (1 + column.norm())) << "M_" << i << j << ", state " << k;
        }
    }
}

// `base` below the root (ROS-Industrial), `__` (a simulator's prefix), two names that
// map alike: identifiers of their own, the file's names kept and listed; the dynamics
// are KDL's.
TEST(UrdfImport, NamesOfPublishedDescriptionsNeverRefuseTheFile) {
    const std::string path = urdf_path("ros_industrial_names.urdf");
    Model m;
    ASSERT_NO_THROW(m = load_any_model(path));
    EXPECT_EQ(m.name, "ur_like");
    ASSERT_EQ(m.dof(), 3);
    EXPECT_EQ(m.coordinate(0).name, "arm_shoulder_pan_joint");
    EXPECT_EQ(m.coordinate(0).source_name, "arm__shoulder_pan_joint");
    EXPECT_EQ(m.coordinate(1).name, "wrist_1");
    EXPECT_EQ(m.coordinate(2).name, "wrist_1_");
    EXPECT_EQ(m.coordinate(2).source_name, "wrist.1");
    EXPECT_EQ(m.links[0].name, "base_");
    EXPECT_EQ(m.links[0].source_name, "base");
    EXPECT_EQ(m.renamed_text(),
              "link 'base' is base_, joint 'base_link-base_fixed_joint' is base_link_base_fixed_joint, joint "
              "'arm__shoulder_pan_joint' is arm_shoulder_pan_joint, joint 'wrist-1' is wrist_1, joint 'wrist.1' is "
              "wrist_1_");
    expect_tau_matches_kdl_tree(path, {}, {});
    // The summary and the JSON name them.
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + path + "' --json -", false);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("\"source_names\""), std::string::npos);
    EXPECT_NE(r.output.find("\"wrist_1_\": \"wrist.1\""), std::string::npos) << r.output;
    const auto summary = test::run_command(test::eomgen_binary() + " derive '" + path + "'", false);
    EXPECT_NE(summary.output.find("names (the file's names made identifiers): link 'base' is base_"), std::string::npos)
        << summary.output;
}

// A mimic finger: coupled to its leader; a moving link that carries no mass: refused
// at the link, naming its lock; a <mimic> on a fixed joint: a warning; locked, the
// hand's dynamics are KDL's with the locked joints at their values.
TEST(UrdfImport, GripperFingersDeriveWithTheirLocks) {
    const std::string path = urdf_path("gripper_fingers.urdf");
    expect_error(path, {}, 59, "link 'tip' moves on joint 'tip_joint'");
    {
        ModelOptions tip;
        tip.locks = {"tip_joint=0.3"};
        ASSERT_EQ(load_any_model(path, {}, tip).dof(), 2);
        expect_tau_matches_kdl_tree(path, tip, {{"tip_joint", 0.3}});
        // The leader locked: its follower is fixed where the coupling puts it.
        tip.locks.push_back("finger_left_joint=0.013");
        ASSERT_EQ(load_any_model(path, {}, tip).dof(), 1);
        expect_tau_matches_kdl_tree(path, tip, {{"tip_joint", 0.3}, {"finger_left_joint", 0.013}, {"finger_right_joint", 0.013}});
    }
    ModelOptions lock_mimic;
    lock_mimic.locks = {"finger_right_joint"};
    try {
        load_any_model(path, {}, lock_mimic);
        FAIL() << "accepted a massless moving link";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.where().line, 59) << e.what();
        EXPECT_NE(std::string(e.what()).find("link 'tip' moves on joint 'tip_joint'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("lock it (--lock tip_joint)"), std::string::npos) << e.what();
    }
    ModelOptions locked = lock_mimic;
    locked.locks.push_back("tip_joint=0.3");
    Model m;
    ASSERT_NO_THROW(m = load_any_model(path, {}, locked));
    ASSERT_EQ(m.dof(), 2);
    EXPECT_EQ(m.coordinate(0).name, "wrist");
    EXPECT_EQ(m.coordinate(1).name, "finger_left_joint");
    std::string warnings;
    for (const auto& w : m.warnings) warnings += w.text() + "\n";
    EXPECT_NE(warnings.find(path + ":53:3: warning: fixed joint 'camera_joint' mimics joint 'wrist': a fixed joint "
                                   "does not move, the <mimic> is ignored"),
              std::string::npos)
        << warnings;
    EXPECT_NE(warnings.find("inertia of link 'finger_right' breaks the triangle inequality"), std::string::npos)
        << warnings;
    expect_tau_matches_kdl_tree(path, locked, {{"finger_right_joint", 0.0}, {"tip_joint", 0.3}});
    // At another value, through the program.
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + path +
                                         "' -q --lock finger_right_joint=0.021 --lock tip_joint --json -",
                                     false);
    EXPECT_EQ(r.status, 0) << r.output;
    locked.locks = {"finger_right_joint=0.021", "tip_joint"};
    expect_tau_matches_kdl_tree(path, locked, {{"finger_right_joint", 0.021}, {"tip_joint", 0.0}});
    // --lock-subtree: the fingers and the tip go together; the palm's subtree holds
    // the mimic finger two levels down from the wrist.
    ModelOptions subtree;
    subtree.locked_subtrees = {"finger_left", "finger_right"};
    ASSERT_NO_THROW(m = load_any_model(path, {}, subtree));
    ASSERT_EQ(m.dof(), 1);
    expect_tau_matches_kdl_tree(path, subtree, {{"finger_left_joint", 0.0}, {"finger_right_joint", 0.0}, {"tip_joint", 0.0}});
    ModelOptions palm;
    palm.locked_subtrees = {"palm"};
    palm.locks = {"wrist=0.4"};
    try {
        load_any_model(path, {}, palm);
        FAIL() << "accepted with every joint locked";
    } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("every moving joint is locked"), std::string::npos) << e.what();
    }
    // Names that lock nothing.
    ModelOptions wrong;
    wrong.locks = {"finger_right_joint", "tip_joint", "no_such_joint"};
    try {
        load_any_model(path, {}, wrong);
        FAIL();
    } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("--lock no_such_joint: the model has no moving joint 'no_such_joint'"),
                  std::string::npos)
            << e.what();
    }
}

// A <mimic> finger is a coupled joint: one coordinate for both fingers, the dynamics
// KDL's full tree reduced by the coupling; on a selected chain without its leader it
// is an error at the joint; off the chain it is dropped with its link.
TEST(UrdfImport, MimicJointsAreCoupledToTheirLeaders) {
    const std::string path = urdf_path("mimic_joint.urdf");
    const Model m = load_any_model(path);
    ASSERT_EQ(m.dof(), 1);
    EXPECT_EQ(m.coordinate(0).name, "finger_left_joint");
    EXPECT_EQ(m.couplings_text(), "finger_right_joint = finger_left_joint");
    expect_tau_matches_kdl_tree(path, {}, {});
    EXPECT_EQ(load_urdf(path, UrdfOptions{"palm", "finger_left"}).dof(), 1);
    expect_error(path, UrdfOptions{"palm", "finger_right"}, 18,
                 "joint 'finger_right_joint' mimics 'finger_left_joint', which is no moving joint of the model");
}

// XML is read by its content: a URDF saved as .xml derives (its visual's near right
// angle is no warning, its joint's is, at the attribute); xacro source is refused at
// its first xacro element with the way to expand it.
TEST(UrdfImport, UrdfByContentAndXacroSourceLocated) {
    const std::string xml = urdf_path("robot_description.xml");
    Model m;
    ASSERT_NO_THROW(m = load_any_model(xml));
    ASSERT_EQ(m.dof(), 1);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0].text(),
              xml + ":20:27: warning: 1.57079632679 is within 4.9e-12 of pi/2: the rotation keeps entries of that "
                    "size where the right angle gives exact zeros (results differ from the right angle's by about "
                    "1e-13, relative); write 1.5707963267948966 (the double nearest pi/2) to make them exact");
    const std::string xacro = urdf_path("arm_source.urdf.xacro");
    expect_error(xacro, {}, 4, "a xacro file, not a URDF: expand it first (xacro FILE > robot.urdf");
    EXPECT_EQ(test::run_command(test::eomgen_binary() + " derive -q '" + xacro + "'").status, 2);
    // Within 1e-12, a right angle is exact already (the published Atlas writes pi as
    // 3.14159265359): no warning.
    EXPECT_TRUE(load_any_model(urdf_path("ros_industrial_names.urdf")).warnings.empty());
}

// Published descriptions (tests/urdf/published/, unchanged): the iiwa, HyQ and Atlas
// derive with the default command and agree with KDL's tree solver.
TEST(UrdfImport, PublishedDescriptionsAgreeWithKdlTree) {
    for (const char* file : {"rbd_iiwa.urdf", "rbd_hyq.urdf", "rbd_atlas.urdf"})
        expect_tau_matches_kdl_tree(urdf_path(std::string("published/") + file), {}, {});
}

}  // namespace

namespace {

// urdfdom's errors are located at the element they name: a visual without
// geometry, a revolute joint without limits, a joint of no known type.
TEST(UrdfImport, UrdfdomErrorsAreLocatedAtTheElementTheyName) {
    struct Case {
        std::string text;
        int line;
        std::string says;
    };
    const std::string head = "<robot name=\"r\">\n  <link name=\"base_link\"/>\n";
    for (const Case& c :
         {Case{head + "  <link name=\"bob\">\n    <visual><origin xyz=\"0 0 1\"/></visual>\n  </link>\n</robot>\n", 3,
               "Could not parse visual element for Link [bob]"},
          Case{head + "  <link name=\"bob\"/>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"base_link\"/>"
                      "<child link=\"bob\"/></joint>\n</robot>\n",
               4, "Joint [j] is of type REVOLUTE but it does not specify limits"},
          Case{head + "  <link name=\"bob\"/>\n  <joint name=\"j\" type=\"revolte\"><parent link=\"base_link\"/>"
                      "<child link=\"bob\"/></joint>\n</robot>\n",
               4, "Joint [j] has no known type [revolte]"}}) {
        try {
            parse_urdf(c.text, "bad.urdf");
            ADD_FAILURE() << "accepted: " << c.text;
        } catch (const ModelError& e) {
            EXPECT_EQ(e.where().line, c.line) << e.what();
            EXPECT_EQ(e.where().column, 3) << e.what();
            EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
        }
    }
}

}  // namespace

namespace {

// Names that no appended ending makes declarable (urdf_import_fuzz found the import
// looping forever on one): a prefix of the C library's macros (M_PI, DBL_MAX) gets "n"
// before it, a trailing '_' goes before a number is added (no "__").
TEST(UrdfImport, NamesWithMacroPrefixesAndTrailingUnderscoresTerminate) {
    const std::string link = "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" "
                             "ixz=\"0\" iyz=\"0\"/></inertial>";
    std::string text = "<robot name=\"M_robot\">\n  <link name=\"base_link\"/>\n";
    const char* names[] = {"M_PI", "DBL_MAX", "q-", "q_", "EIGEN_x"};
    std::string parent = "base_link";
    for (int i = 0; i < 5; ++i) {
        const std::string l = "l" + std::to_string(i);
        text += "  <link name=\"" + l + "\">" + link + "</link>\n";
        text += "  <joint name=\"" + std::string(names[i]) + "\" type=\"continuous\"><parent link=\"" + parent +
                "\"/><child link=\"" + l + "\"/><axis xyz=\"0 0 1\"/></joint>\n";
        parent = l;
    }
    text += "</robot>\n";
    Model m;
    ASSERT_NO_THROW(m = parse_urdf(text, "macros.urdf"));
    ASSERT_EQ(m.dof(), 5);
    EXPECT_EQ(m.name, "robotM_robot_");
    EXPECT_EQ(m.coordinate(0).name, "nM_PI_");
    EXPECT_EQ(m.coordinate(1).name, "nDBL_MAX_");
    EXPECT_EQ(m.coordinate(2).name, "q_");   // q-
    EXPECT_EQ(m.coordinate(3).name, "q_2");  // q_, taken: q then _2, never q__
    EXPECT_EQ(m.coordinate(4).name, "nEIGEN_x_");
}

}  // namespace
