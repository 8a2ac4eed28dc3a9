// Hostile input: files written to crash, hang or mislead eomgen are
// refused with `FILE:LINE:COL: error: ...` and exit status 2, quickly, and no
// output is written. Malformed models with one located error each are in
// tests/malformed/ (model_parser_test); this file has what needs more than a
// location: timings, values, the program's exit status and its output files.
//
// Test names all contain `hostile_input` (for `ctest -R hostile_input`).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "simplification/evaluator.hpp"
#include "emitters/pdf.hpp"
#include "model/model_loader.hpp"
#include "model/model.hpp"
#include "model/physical_checks.hpp"
#include "model/urdf_import.hpp"
#include "support/random_chain.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"
#include "support/compare.hpp"

namespace fs = std::filesystem;
using eomgen::ModelError;

namespace {

void write(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// Seconds taken by `f`.
template <class F>
double seconds(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Writes `text` to DIR/FILE, runs `eomgen derive -q DIR/FILE OPTION DIR/out` and
// expects exit status 2, `DIR/FILE:` + `located` on stderr and no DIR/out.
void expect_refused(const std::string& dir, const std::string& file, const std::string& text,
                    const std::string& option, const std::string& located) {
    write(dir + "/" + file, text);
    const auto r = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q " + dir + "/" + file + " " +
                                             option + " " + dir + "/out");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(dir + "/" + file + ":" + located), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out"));
}

}  // namespace

// ---------------------------------------------------------------------------
// YAML aliases.

// Ten levels of ten aliases each stand for 10^10 nodes in 600 bytes: refused on the
// parser's events before any walk, in well under a second.
TEST(HostileInputYaml, AliasBombIsRefusedQuickly) {
    std::string text = "name: h\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 10; ++i) {
        text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
        text += "]\n";
    }
    text += "links: []\n";
    double t = seconds([&] {
        try {
            eomgen::parse_model(text, "bomb.yaml");
            ADD_FAILURE() << "the alias bomb was accepted";
        } catch (const ModelError& e) {
            EXPECT_NE(std::string(e.what()).find("YAML nodes"), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("bomb.yaml:", 0), 0u) << e.what();
        }
    });
    EXPECT_LT(t, 2.0);
}

// Aliases within the limits still work (a shared inertia, say).
TEST(HostileInputYaml, OrdinaryAliasesStillWork) {
    const eomgen::Model m = eomgen::parse_model(
        "name: h\nlinks:\n  - name: l1\n    joint: {name: q1}\n    mass: 1\n    com: [1, 0, 0]\n"
        "    inertia: &i {ixx: 1, iyy: 1, izz: 1}\n  - name: l2\n    joint: {name: q2}\n    mass: 1\n"
        "    inertia: *i\n",
        "alias.yaml");
    ASSERT_EQ(m.links.size(), 2u);
    EXPECT_TRUE(m.links[1].has_inertia);
    EXPECT_TRUE((m.links[1].inertia[2][2] - 1).is_zero());
}

// The program itself: a self-referencing alias (which crashed it) is exit status 2.
TEST(HostileInputYaml, SelfReferencingAliasIsExitStatus2) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    expect_refused(dir, "cycle.yaml", "name: h\nx: &x [*x]\nlinks: []\n", "--json",
                   "2:8: error: a YAML alias refers to a node that contains it");
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// Expressions.

// Names that GiNaC's parser reads as its constants are ordinary parameters.
TEST(HostileInputExpression, GinacConstantNamesAreTheUsersParameters) {
    const eomgen::Model m = eomgen::parse_model(
        "name: h\nparameters:\n  Catalan: 2\n  Euler: 3\nlinks:\n  - name: l1\n    joint: {name: q1}\n"
        "    mass: Catalan\n    com: [Euler, 0, 0]\n",
        "constants.yaml");
    const eomgen::Dynamics d = eomgen::derive_lagrange(m);
    const auto value = eomgen::value_at_defaults(d.M[0][0], m.default_values());
    ASSERT_TRUE(value.has_value());
    EXPECT_DOUBLE_EQ(*value, 2.0 * 3.0 * 3.0);  // m * r^2 with the user's values
}

// The limits leave ordinary expressions alone.
TEST(HostileInputExpression, OrdinaryPowersAndNestingAreAccepted) {
    const eomgen::Model m = eomgen::parse_model(
        "name: h\nparameters:\n  a: 2\nlinks:\n  - name: l1\n    joint: {name: q1}\n"
        "    mass: ((((a))))^(-2) + 2^a + sqrt(a)^3 - (-a) + 10^3 + (1+a)^1000 - (1+a)^1000 + 2^-1+3\n",
        "powers.yaml");
    const auto value = eomgen::value_at_defaults(m.links[0].mass, m.default_values());
    ASSERT_TRUE(value.has_value());
    EXPECT_NEAR(*value, 0.25 + 4 + std::pow(2.0, 1.5) + 2 + 1000 + 4, 1e-12);  // GiNaC: 2^-1+3 = 2^(-1+3)
}

// A function called with no argument crashed GiNaC's evaluation (found by
// tests/fuzz/expression_fuzz): refused, at the value, before GiNaC sees it.
TEST(HostileInputExpression, CallWithoutArgumentIsRefused) {
    for (const std::string call : {"sin()", "cos( )", "tan()", "sqrt()", "exp()", "sin(cos(tan()))"}) {
        try {
            eomgen::parse_model("name: h\nlinks:\n  - name: l1\n    joint: {name: q1}\n    mass: " + call + "\n",
                                "call.yaml");
            ADD_FAILURE() << call << " was accepted";
        } catch (const ModelError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("call.yaml:5:11: error: ", 0), 0u) << e.what();
            EXPECT_NE(std::string(e.what()).find("called without an argument"), std::string::npos) << e.what();
        }
    }
}

// ---------------------------------------------------------------------------
// URDF.

namespace {

// A serial chain of `n` revolute links, `extra` appended to the first link's inertial.
std::string urdf_chain(int n, const std::string& first_mass = "1.5", const std::string& first_ixx = "0.01") {
    std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"base_link\"/>\n";
    for (int i = 1; i <= n; ++i) {
        const std::string k = std::to_string(i);
        s += "  <link name=\"link" + k + "\">\n    <inertial>\n      <origin xyz=\"0.1 0 0\" rpy=\"0 0 0\"/>\n" +
             "      <mass value=\"" + (i == 1 ? first_mass : "1.5") + "\"/>\n      <inertia ixx=\"" +
             (i == 1 ? first_ixx : "0.01") + "\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"/>\n" +
             "    </inertial>\n  </link>\n";
        s += "  <joint name=\"j" + k + "\" type=\"revolute\">\n    <parent link=\"" +
             (i == 1 ? std::string("base_link") : "link" + std::to_string(i - 1)) + "\"/>\n    <child link=\"link" + k +
             "\"/>\n    <origin xyz=\"0.2 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>\n" +
             "    <limit effort=\"1\" velocity=\"1\" lower=\"-1\" upper=\"1\"/>\n  </joint>\n";
    }
    return s + "</robot>\n";
}

}  // namespace

// Finding the elements of 400 links and joints in the text was quadratic (a regular
// expression searched from the start for each): 60 s, now well under a second.
TEST(HostileInputUrdf, FourHundredLinkChainImportsQuickly) {
    const std::string text = urdf_chain(400);
    eomgen::Model m;
    const double t = seconds([&] { m = eomgen::parse_urdf(text, "chain.urdf"); });
    EXPECT_EQ(m.links.size(), 400u);
    EXPECT_LT(t, 5.0) << "400-link URDF import took " << t << " s";
    std::cout << "400-link URDF import: " << t << " s\n";
}

namespace {

// The ModelError of parse_urdf(text), "" when it is accepted.
std::string urdf_error(const std::string& text) {
    try {
        eomgen::parse_urdf(text, "robot.urdf");
    } catch (const ModelError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

// urdfdom accepts joints that close a loop; the walk of the tree never ended (a
// stack overflow, found by tests/fuzz/urdf_import_fuzz). Refused at the joint.
TEST(HostileInputUrdf, JointClosingALoopIsRefused) {
    const std::string link = "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" "
                             "ixz=\"0\" iyz=\"0\"/></inertial>";
    auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
        return "  <joint name=\"" + name + "\" type=\"continuous\"><parent link=\"" + parent + "\"/><child link=\"" +
               child + "\"/><axis xyz=\"0 0 1\"/></joint>\n";
    };
    const std::string base = "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"a\">" + link + "</link>\n";
    EXPECT_EQ(urdf_error(base + joint("j1", "base", "a") + joint("j2", "a", "a") + "</robot>\n"),
              "robot.urdf:5:3: error: joint 'j2' closes a loop through link 'a' (a URDF describes a tree)");
    const std::string two = base + "  <link name=\"b\">" + link + "</link>\n";
    const std::string head = two + joint("j1", "base", "a");
    EXPECT_EQ(urdf_error(head + joint("j2", "a", "b") + joint("j3", "b", "a") + "</robot>\n"),
              "robot.urdf:7:3: error: link 'a' is the child of joint 'j1' and of joint 'j3' (a URDF describes a tree)");
    // urdfdom keeps the parent of the joint it reads last (by name): the self-loop
    // named before the real joint left no loop in the parent links.
    EXPECT_EQ(urdf_error(base + joint("z1", "base", "a") + joint("j2", "a", "a") + "</robot>\n"),
              "robot.urdf:5:3: error: joint 'j2' closes a loop through link 'a' (a URDF describes a tree)");
    // A loop apart from the root: every link has one parent.
    EXPECT_EQ(urdf_error(two + joint("j1", "a", "b") + joint("j2", "b", "a") + "</robot>\n"),
              "robot.urdf:6:3: error: joint 'j2' closes a loop through link 'a' (a URDF describes a tree)");
    EXPECT_EQ(urdf_error(head + joint("j2", "a", "b") + "</robot>\n"), "");  // the same tree without the loop
}

// urdfdom logs an error for these and goes on with a massless link or a zero inertia.
TEST(HostileInputUrdf, NonFiniteNumbersAreRefusedAtTheirAttribute) {
    EXPECT_EQ(urdf_error(urdf_chain(2, "nan")), "robot.urdf:7:13: error: <mass value=\"nan\">: 'nan' is not a finite number");
    EXPECT_EQ(urdf_error(urdf_chain(2, "inf")), "robot.urdf:7:13: error: <mass value=\"inf\">: 'inf' is not a finite number");
    EXPECT_EQ(urdf_error(urdf_chain(2, "1e999")),
              "robot.urdf:7:13: error: <mass value=\"1e999\">: '1e999' is not a finite number");
    EXPECT_EQ(urdf_error(urdf_chain(2, "1.5", "nan")),
              "robot.urdf:8:16: error: <inertia ixx=\"nan\">: 'nan' is not a finite number");
    EXPECT_EQ(urdf_error(urdf_chain(2)), "");
}

// A value urdfdom cannot read at all is an error too, not a silent zero.
TEST(HostileInputUrdf, UnreadableNumberIsAnError) {
    EXPECT_EQ(urdf_error(urdf_chain(2, "heavy")), "robot.urdf:7:13: error: <mass value=\"heavy\">: 'heavy' is not a number");
}

// A 40 KB attribute before a joint's name overflowed std::regex's recursion.
TEST(HostileInputUrdf, LongAttributeIsScannedWithoutRecursion) {
    std::string text = urdf_chain(2);
    const std::string joint = "<joint name=\"j2\"";
    text.replace(text.find(joint), joint.size(), "<joint note=\"" + std::string(40000, 'x') + "\" name=\"j2\"");
    const eomgen::Model m = eomgen::parse_urdf(text, "robot.urdf");
    ASSERT_EQ(m.links.size(), 2u);
    EXPECT_EQ(m.links[1].name, "link2");
    // A located error still finds the joint (line 25 of the chain).
    text.replace(text.find("type=\"revolute\"", text.find("name=\"j2\"")), 15, "type=\"planar\"");
    EXPECT_EQ(urdf_error(text).rfind("robot.urdf:25:3: error: joint 'j2' is planar", 0), 0u) << urdf_error(text);
}

// ---------------------------------------------------------------------------
// Physically impossible models.

// More moving joints than any arm or humanoid has: refused at the first link beyond
// the limit, at once (the derivation would take hours), in YAML and in URDF.
TEST(HostileInputLimits, TooManyMovingJointsAreRefusedAtTheLink) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    // A tree of short chains (every link on the base): the count of moving joints.
    std::string text = "name: h\nlinks:\n";
    const int n = eomgen::kMaxCoordinates + 1;
    for (int k = 1; k <= n; ++k)
        text += "  - name: l" + std::to_string(k) + "\n    parent: base\n    joint: {name: q" + std::to_string(k) +
                "}\n    mass: 1\n    com: [1, 0, 0]\n";
    const int line = 3 + 5 * (n - 1);  // the last link's entry
    const double t = seconds([&] {
        expect_refused(dir, "many.yaml", text, "--json",
                       std::to_string(line) + ":5: error: link 'l" + std::to_string(n) +
                           "' moves on the model's moving joint number " + std::to_string(n));
    });
    EXPECT_LT(t, 30.0);
    fs::remove_all(dir);
}

// A serial chain longer than the chain limit, in YAML and URDF, at the first link
// beyond it; one at the limit is accepted (--lock takes one joint out).
TEST(HostileInputLimits, TooLongAChainIsRefusedAtTheLink) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    std::string text = "name: h\nlinks:\n";
    const int n = eomgen::kMaxChainCoordinates + 1;
    for (int k = 1; k <= n; ++k)
        text += "  - name: l" + std::to_string(k) + "\n    joint: {name: q" + std::to_string(k) +
                "}\n    mass: 1\n    com: [1, 0, 0]\n";
    const int line = 3 + 4 * (n - 1);
    expect_refused(dir, "chain.yaml", text, "--json",
                   std::to_string(line) + ":5: error: link 'l" + std::to_string(n) + "' is " + std::to_string(n) +
                       " moving joints from the base; eomgen derives chains of at most " +
                       std::to_string(eomgen::kMaxChainCoordinates));
    write(dir + "/chain.urdf", urdf_chain(n));
    const auto r = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q " + dir + "/chain.urdf");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("link 'link" + std::to_string(n) + "' is " + std::to_string(n) + " moving joints from the base"),
              std::string::npos)
        << r.output;
    // Locked to the limit, the same file is a model (loaded, not derived: that is the
    // benchmark's business).
    const eomgen::Model m = eomgen::load_any_model(dir + "/chain.yaml", {}, [] {
        eomgen::ModelOptions o;
        o.locks = {"q1"};
        return o;
    }());
    EXPECT_EQ(m.dof(), eomgen::kMaxChainCoordinates);
    fs::remove_all(dir);
}

// A leaf link without mass or inertia on a revolute joint: M has a zero row.
TEST(HostileInputPhysics, MasslessMovingLeafIsRefusedAtTheLink) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    expect_refused(dir, "massless.yaml",
                   "name: h\nlinks:\n  - name: l1\n    joint: {name: q1}\n    mass: 1\n    com: [1, 0, 0]\n"
                   "  - name: l2\n    joint: {name: q2}\n    origin: {xyz: [1, 0, 0]}\n",
                   "--json",
                   "7:5: error: link 'l2' moves on joint 'q2', but it and the links it carries have no mass and no inertia");
    // A massless link that carries a massive one, or a rotor on the joint, is fine.
    write(dir + "/carried.yaml",
          "name: h\nlinks:\n  - name: l1\n    joint: {name: q1}\n  - name: l2\n    joint: {name: q2, rotor: {inertia: 1}}\n"
          "  - name: l3\n    joint: {type: fixed}\n    mass: 1\n    com: [1, 0, 0]\n");
    const auto ok = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q " + dir + "/carried.yaml");
    EXPECT_EQ(ok.status, 0) << ok.output;
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// Output streams and files.

namespace {

std::string eomgen_cmd() { return eomgen::test::eomgen_binary(); }
std::string model_cmd() { return eomgen::test::model_path("two_link_planar.yaml"); }

}  // namespace

// Output lost on stdout (a full device, a closed stdout) is an error, not exit 0
// (stderr goes to the captured pipe, stdout to the lost place).
TEST(HostileInputOutput, LostStdoutIsAnError) {
    for (const std::string& options : {std::string("--json - -q"), std::string("")}) {
        const auto full = eomgen::test::run_command(eomgen_cmd() + " derive " + model_cmd() + " " + options + " 2>&1 > /dev/full", false);
        EXPECT_NE(full.status, 0) << options << ": " << full.output;
        EXPECT_NE(full.output.find("stdout: write failed"), std::string::npos) << full.output;
        const auto closed = eomgen::test::run_command(eomgen_cmd() + " derive " + model_cmd() + " " + options + " 2>&1 >&-", false);
        EXPECT_NE(closed.status, 0) << options << ": " << closed.output;
        EXPECT_NE(closed.output.find("stdout: write failed"), std::string::npos) << closed.output;
    }
}

// The temporary was OUT.tmp-eomgen-PID, opened without O_EXCL: a link planted at
// that name (exec keeps the shell's PID) made eomgen write through it.
TEST(HostileInputOutput, PlantedTemporaryLinkIsNotFollowed) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    write(dir + "/victim", "precious\n");
    const auto r = eomgen::test::run_command("cd " + dir + " && sh -c 'ln -s victim out.json.tmp-eomgen-$$; exec " +
                                             eomgen_cmd() + " derive -q " + model_cmd() + " --json out.json'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(eomgen::test::read_file(dir + "/victim"), "precious\n");
    EXPECT_NE(eomgen::test::read_file(dir + "/out.json").find("\"M\""), std::string::npos);
    // Nothing is left beside the output but the planted link.
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename() != "victim";
    EXPECT_EQ(entries, 2);  // out.json and the planted link
    fs::remove_all(dir);
}

// A FIFO (or /dev/null) is written to, not replaced by a regular file.
TEST(HostileInputOutput, NonRegularTargetIsWrittenInPlace) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    const auto r = eomgen::test::run_command("cd " + dir + " && mkfifo out.fifo && (cat out.fifo > got &) && " +
                                             eomgen_cmd() + " derive -q " + model_cmd() + " --json out.fifo; s=$?; sleep 0.5; exit $s");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_fifo(dir + "/out.fifo"));
    EXPECT_NE(eomgen::test::read_file(dir + "/got").find("\"M\""), std::string::npos);
    // As root, a device node (a copy of /dev/null's) was replaced by a regular file.
    if (::geteuid() == 0 && eomgen::test::run_command("mknod " + dir + "/null c 1 3").status == 0) {
        const auto n = eomgen::test::run_command(eomgen_cmd() + " derive -q " + model_cmd() + " --json " + dir + "/null");
        EXPECT_EQ(n.status, 0) << n.output;
        EXPECT_TRUE(fs::is_character_file(dir + "/null"));
    }
    fs::remove_all(dir);
}

// One file for two outputs, or the input model as an output: nothing is written.
TEST(HostileInputOutput, SameFileTwiceOrTheInputIsRefused) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    write(dir + "/same", "old\n");
    auto r = eomgen::test::run_command(eomgen_cmd() + " derive -q " + model_cmd() + " --json " + dir + "/same --cpp " +
                                       dir + "/./same");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(dir + "/same: given for two outputs"), std::string::npos) << r.output;
    EXPECT_EQ(eomgen::test::read_file(dir + "/same"), "old\n");
    fs::copy_file(model_cmd(), dir + "/model.yaml");
    const std::string model = eomgen::test::read_file(dir + "/model.yaml");
    for (const std::string& out : {std::string("model.yaml"), std::string("./model.yaml")}) {
        r = eomgen::test::run_command("cd " + dir + " && " + eomgen_cmd() + " derive -q model.yaml --cpp x.hpp --json " + out);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("is the input model"), std::string::npos) << r.output;
        EXPECT_EQ(eomgen::test::read_file(dir + "/model.yaml"), model);
        EXPECT_FALSE(fs::exists(dir + "/x.hpp"));
    }
    fs::remove_all(dir);
}

// An output that cannot be written (a missing directory, a directory as the file) is
// refused before the work that makes the outputs, and nothing is written: `simulate`
// does not even compile the dynamics into its cache.
TEST(HostileInputOutput, UnwritableTargetIsRefusedBeforeAnyWork) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    auto r = eomgen::test::run_command(eomgen_cmd() + " derive -q " + model_cmd() + " --json " + dir + "/ok.json --cpp " +
                                       dir + "/missing/x.hpp");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(dir + "/missing/x.hpp: no such directory"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/ok.json"));
    r = eomgen::test::run_command(eomgen_cmd() + " derive -q " + model_cmd() + " --json " + dir + "/ok.json --latex " + dir);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(dir + ": is a directory"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/ok.json"));
    r = eomgen::test::run_command(eomgen_cmd() + " simulate " + model_cmd() + " --to '1, 1' --duration 0.1 --cache-dir " +
                                  dir + "/cache --out " + dir + "/missing/run.csv");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("run.csv: no such directory"), std::string::npos) << r.output;
    EXPECT_TRUE(!fs::exists(dir + "/cache") || fs::is_empty(dir + "/cache"));
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// pdflatex.

// A TeX loop (which a latex: name can no longer smuggle in) is stopped after the
// timeout, and the temporary directory is removed.
TEST(HostileInputPdf, TexLoopIsStoppedAndTheTemporaryDirectoryRemoved) {
    const std::string tmp = eomgen::test::make_temp_dir("eomgen_hostile_tmp");
    const char* old = std::getenv("TMPDIR");
    const std::string saved = old ? old : "";
    ::setenv("TMPDIR", tmp.c_str(), 1);
    const double t = seconds([&] {
        try {
            eomgen::render_pdf("\\documentclass{article}\\begin{document}\\def\\x{\\x}\\x\\end{document}\n", nullptr, 3);
            ADD_FAILURE() << "the TeX loop returned";
        } catch (const eomgen::PdfError& e) {
            EXPECT_NE(std::string(e.what()).find("did not finish within 3 s"), std::string::npos) << e.what();
        }
    });
    if (old) ::setenv("TMPDIR", saved.c_str(), 1); else ::unsetenv("TMPDIR");
    EXPECT_LT(t, 30.0);
    EXPECT_TRUE(fs::is_empty(tmp));
    fs::remove_all(tmp);
}

// TMPDIR was pasted into a shell command between single quotes.
TEST(HostileInputPdf, TmpdirWithAQuoteWorks) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    const std::string quoted = dir + "/it's; touch pwned";
    fs::create_directories(quoted);
    const auto r = eomgen::test::run_command("cd " + dir + " && TMPDIR=\"" + quoted + "\" " + eomgen_cmd() +
                                             " derive -q --pdf out.pdf");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(eomgen::test::read_file(dir + "/out.pdf").rfind("%PDF", 0), 0u);
    EXPECT_FALSE(fs::exists(dir + "/pwned"));
    EXPECT_TRUE(fs::is_empty(quoted));
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// The simulate cache of compiled dynamics.

namespace {

std::string simulate_cmd(const std::string& env, const std::string& cache_option) {
    return env + " " + eomgen_cmd() + " simulate " + eomgen::test::model_path("two_link_general.yaml") +
           " --to 'pi/2, pi/2' --duration 1 -q " + cache_option;
}

unsigned mode_of(const std::string& path) { return static_cast<unsigned>(fs::status(path).permissions()) & 0777u; }

// The .so files in `dir`.
std::vector<std::string> libraries_in(const std::string& dir) {
    std::vector<std::string> found;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".so") found.push_back(e.path().string());
    return found;
}

}  // namespace

// Created 0700; a library with flipped bytes is rebuilt (not loaded), a cache that
// others may write to is refused.
TEST(HostileInputCache, PrivateVerifiedCache) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    const std::string cache = dir + "/xdg/eomgen";
    auto r = eomgen::test::run_command(simulate_cmd("XDG_CACHE_HOME=" + dir + "/xdg", ""));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("compiled the dynamics"), std::string::npos) << r.output;
    EXPECT_EQ(mode_of(cache), 0700u);
    const auto libs = libraries_in(cache);
    ASSERT_EQ(libs.size(), 1u);
    EXPECT_TRUE(fs::exists(libs[0] + ".fnv1a128"));
    // A second run loads it.
    r = eomgen::test::run_command(simulate_cmd("XDG_CACHE_HOME=" + dir + "/xdg", ""));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("compiled the dynamics"), std::string::npos) << r.output;
    // Flipped bytes in the code: rebuilt.
    {
        std::string bytes = eomgen::test::read_file(libs[0]);
        for (size_t i = bytes.size() / 3; i < bytes.size() / 3 + 64; ++i) bytes[i] = static_cast<char>(~bytes[i]);
        write(libs[0], bytes);
    }
    r = eomgen::test::run_command(simulate_cmd("XDG_CACHE_HOME=" + dir + "/xdg", ""));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("compiled the dynamics"), std::string::npos) << r.output;
    // A cache others can write to: refused, with the reason (and the slower tape used).
    fs::permissions(cache, fs::perms::owner_all | fs::perms::group_all | fs::perms::others_all);
    r = eomgen::test::run_command(simulate_cmd("", "--cache-dir " + cache));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(cache + ": the cache directory is not private"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("falling back to the Evaluator tape"), std::string::npos) << r.output;
    fs::remove_all(dir);
}

// Without XDG_CACHE_HOME and HOME: no shared /tmp/eomgen-cache-UID; the library is
// built in a private temporary directory that is removed.
TEST(HostileInputCache, NoHomeMeansNoCache) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    const std::string shared = "/tmp/eomgen-cache-" + std::to_string(::getuid());
    const bool existed = fs::exists(shared);
    const auto r = eomgen::test::run_command(simulate_cmd("env -u HOME -u XDG_CACHE_HOME TMPDIR=" + dir, ""));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("not cached"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(dir));
    if (!existed) {
        EXPECT_FALSE(fs::exists(shared));
    }
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// Errors with a location; names for the generated C++.

// pdflatex typesets Latin text (à, —) but not every character: the title that has
// one is the error's location.
TEST(HostileInputText, TitlePdflatexCannotTypesetIsLocated) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    const std::string body = "links:\n  - name: l1\n    joint: {name: q1}\n    mass: 1\n    com: [1, 0, 0]\n";
    expect_refused(dir, "cjk.yaml", "name: h\ntitle: \"Bras \xe4\xba\x8c\"\n" + body, "--pdf",
                   "2:8: error: the title has the character \xe4\xba\x8c (U+4E8C), which pdflatex cannot typeset");
    write(dir + "/latin.yaml", "name: h\ntitle: \"Bras \xc3\xa0 deux liens \xe2\x80\x94 1\"\n" + body);
    const auto r = eomgen::test::run_command(eomgen_cmd() + " derive -q " + dir + "/latin.yaml --pdf " + dir + "/out.pdf");
    EXPECT_EQ(r.status, 0) << r.output;
    fs::remove_all(dir);
}

// --namespace must be a C++ namespace name.
TEST(HostileInputNames, NamespaceMustBeACppName) {
    for (const std::string& ns : {std::string("a-b"), std::string("eom::int"), std::string("::x"), std::string("x::"),
                                  std::string("std"), std::string("a::EOF")}) {
        const auto r = eomgen::test::run_command(eomgen_cmd() + " derive -q " + model_cmd() + " --cpp - --namespace '" +
                                                 ns + "'");
        EXPECT_EQ(r.status, 2) << ns << ": " << r.output;
        EXPECT_NE(r.output.find("--namespace"), std::string::npos) << r.output;
    }
    const auto ok = eomgen::test::run_command(eomgen_cmd() + " derive -q " + model_cmd() + " --cpp - --namespace eom::my_arm");
    EXPECT_EQ(ok.status, 0) << ok.output;
    EXPECT_NE(ok.output.find("namespace eom::my_arm {"), std::string::npos);
}

// A doc string that ends in a backslash continued the /// comment onto the next
// member, which then did not exist: the header compiles.
TEST(HostileInputNames, DocEndingInABackslashKeepsTheHeaderValid) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    write(dir + "/doc.yaml",
          "name: h\nparameters:\n  m: {value: 1, doc: 'mass \\'}\n  r: {value: 2, doc: \"two\\nlines \\\\ \"}\n"
          "links:\n  - name: l1\n    joint: {name: q1}\n    mass: m\n    com: [r, 0, 0]\n");
    auto r = eomgen::test::run_command(eomgen_cmd() + " derive -q " + dir + "/doc.yaml --cpp " + dir + "/h.hpp");
    ASSERT_EQ(r.status, 0) << r.output;
    write(dir + "/main.cpp", "#include \"h.hpp\"\nint main() { return eom::h::Parameters{}.r == 2 ? 0 : 1; }\n");
    r = eomgen::test::run_command("c++ -std=c++17 -fsyntax-only -I/usr/include/eigen3 " + dir + "/main.cpp");
    EXPECT_EQ(r.status, 0) << r.output << eomgen::test::read_file(dir + "/h.hpp");
    fs::remove_all(dir);
}

// Each power's operands are parsed before GiNaC sees the power: nested powers must
// not be parsed again for every enclosing one (2^depth parses).
TEST(HostileInputExpression, NestedPowersParseQuickly) {
    std::string e = "a";
    for (int i = 0; i < 90; ++i) e = "(" + e + ")^1";
    const double t = seconds([&] {
        const eomgen::Model m = eomgen::parse_model(
            "name: h\nparameters:\n  a: 2\nlinks:\n  - name: l1\n    joint: {name: q1}\n    mass: " + e + "\n",
            "nested.yaml");
        EXPECT_TRUE((m.links[0].mass - m.parameters[0].symbol).is_zero());
    });
    EXPECT_LT(t, 5.0);
}

namespace {

// Two or three links of the same formula in every length (the "nested
// binomials": a short formula that stands for millions of terms once multiplied out).
std::string formula_model(const std::string& formula, int links) {
    std::string s = "name: blow\ngravity: [0, 0, -g]\nparameters:\n  a: 1.01\n  b: 0.2\n  c: 0.3\n  d: 0.1\n"
                    "  e: 0.7\n  g: 9.81\n  m1: 1.5\nlinks:\n";
    for (int i = 1; i <= links; ++i)
        s += "  - name: link" + std::to_string(i) + "\n    joint: {name: q" + std::to_string(i) +
             ", type: revolute, axis: [0, " + (i % 2 ? "1, 0" : "0, 1") + "]}\n    origin: {xyz: [" + formula + ", " +
             formula + ", 0]}\n    mass: m1\n    com: [" + formula + ", 0, " + formula +
             "]\n    inertia: {ixx: m1, iyy: m1, izz: m1}\n";
    return s;
}

}  // namespace

// A formula that multiplies out to two million terms is refused where it is written,
// before any derivation (it ran until memory ended: 6.8 GB in a minute).
TEST(HostileInputExpression, FormulaThatMultipliesOutIsRefusedWhereItIsWritten) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    std::string nested = "a";
    for (const char* b : {"b", "c", "d", "b"}) nested = "((" + nested + ")+" + b + ")^3";
    for (const char* option : {"--cpp", "--latex", "--json"})
        expect_refused(dir, "binomials.yaml", formula_model(nested, 2), option,
                       "14:20: error: a formula that multiplies out to up to 2,024,785 terms (at most 10,000 are "
                       "allowed; a number or a parameter is one)");
    fs::remove_all(dir);
}

// Formulas that are accepted but too large for the lecture's closed form: both
// derivations give up the closed form within its budget and keep the results
// shared (it took 4 minutes, and Newton-Euler's did not end), and they agree.
TEST(HostileInputExpression, SymbolHeavyFormulasKeepTheResultsShared) {
    const eomgen::Model model = eomgen::parse_model(formula_model("(a+b+c+d+e)^5", 3), "symbol_heavy.yaml");
    eomgen::Dynamics lagrange, newton_euler;
    const double t = seconds([&] {
        lagrange = eomgen::derive_lagrange(model);
        newton_euler = eomgen::derive_newton_euler(model);
    });
    EXPECT_LT(t, 60.0);
    EXPECT_FALSE(lagrange.simplified);
    EXPECT_FALSE(newton_euler.simplified);
    std::vector<GiNaC::ex> l, ne;
    for (int i = 0; i < model.dof(); ++i) {
        l.push_back(lagrange.tau[i]);
        ne.push_back(newton_euler.tau[i]);
        for (int j = 0; j < model.dof(); ++j) {
            l.push_back(lagrange.M[i][j]);
            ne.push_back(newton_euler.M[i][j]);
        }
    }
    std::vector<GiNaC::symbol> inputs;
    for (const auto& v : {model.q(), model.qd(), model.qdd()}) inputs.insert(inputs.end(), v.begin(), v.end());
    GiNaC::exmap constants;
    for (const auto& p : model.parameters) constants[p.symbol] = p.exact_value;
    const eomgen::Evaluator el(l, inputs, constants), en(ne, inputs, constants);
    std::vector<double> state;
    for (size_t k = 0; k < inputs.size(); ++k) state.push_back(0.3 + 0.17 * static_cast<double>(k) - 0.05 * static_cast<double>(k * k % 7));
    const std::vector<double> a = el(state), b = en(state);
    double scale = 0;
    for (double x : a) scale = eomgen::test::worst_of(scale, std::fabs(x));
    ASSERT_GT(scale, 1.0);
    for (size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-10 * scale) << k;
}

// ---------------------------------------------------------------------------
// Input files are read with a bound (model/input_file.hpp): a device is
// refused before it is read, a pipe that runs on at its size limit, each at the file
// with exit status 2, quickly.

TEST(HostileInputFiles, DevicesAreRefusedAsEveryInput) {
    const std::string eomgen = eomgen::test::eomgen_binary(), model = eomgen::test::model_path("two_link_planar.yaml");
    const double t = seconds([&] {
        auto r = eomgen::test::run_command(eomgen + " derive /dev/zero --json /dev/null");
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("/dev/zero: error: the model file is a device, not a file"), std::string::npos) << r.output;
        r = eomgen::test::run_command(eomgen + " check " + model + " /dev/zero");
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("/dev/zero: error: the expected-result file is a device"), std::string::npos) << r.output;
        r = eomgen::test::run_command(eomgen + " identify " + model + " /dev/urandom");
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("/dev/urandom: error: the data file is a device"), std::string::npos) << r.output;
    });
    EXPECT_LT(t, 30.0);
}

TEST(HostileInputFiles, PipesAreReadUpToTheirLimit) {
    const std::string eomgen = eomgen::test::eomgen_binary(), model = eomgen::test::model_path("two_link_planar.yaml");
    // bash for the process substitution; `head -c` ends the pipe past the limit.
    auto r = eomgen::test::run_command("bash -c '" + eomgen + " derive <(head -c 70000000 /dev/zero)'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("error: the model file is larger than 64 MiB, its limit"), std::string::npos) << r.output;
    r = eomgen::test::run_command("bash -c '" + eomgen + " check " + model + " <(yes M: | head -c 17000000)'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("error: the expected-result file is larger than 16 MiB, its limit"), std::string::npos)
        << r.output;
    // A model through a pipe is read as a file is.
    r = eomgen::test::run_command("bash -c '" + eomgen + " derive <(cat " + model + ")'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("M22 = m2*L2^2/3"), std::string::npos) << r.output;
}

// ---------------------------------------------------------------------------
// Limits for batch use: --max-seconds and --max-memory stop a derivation
// with a clear error, exit status 2, and nothing written (a random 9-joint CAD chain
// takes about 3.5 s and 200 MB here).

// Whether this test is built with AddressSanitizer (gcc's macro, clang's feature test).
#if defined(__SANITIZE_ADDRESS__)
#define EOMGEN_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EOMGEN_TEST_ASAN 1
#endif
#endif

TEST(HostileInputLimits, MaxSecondsAndMaxMemoryStopCleanly) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen_hostile");
    write(dir + "/chain.yaml", eomgen::test::random_cad_chain_yaml(5, 9));
    const std::string eomgen = eomgen::test::eomgen_binary();
    eomgen::test::CommandResult r;
    double t = seconds([&] {
        r = eomgen::test::run_command(eomgen + " --max-seconds 0.5 derive -q " + dir + "/chain.yaml --json " + dir +
                                      "/out.json --cpp " + dir + "/out.hpp");
    });
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("eomgen: error: stopped after 0.5 s, the limit set by --max-seconds"), std::string::npos)
        << r.output;
    EXPECT_LT(t, 5.0);
    // Given after the command's name as well. (Not where eomgen is built with
    // AddressSanitizer, tests/sanitize/: its shadow memory takes terabytes of address
    // space, so any limit of it stops the sanitizer itself.)
#if !defined(EOMGEN_TEST_ASAN)
    r = eomgen::test::run_command(eomgen + " derive -q " + dir + "/chain.yaml --max-memory 40 --json " + dir +
                                  "/out.json");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("eomgen: error: out of memory (the limit set by --max-memory, 40 MiB)"), std::string::npos)
        << r.output;
#endif
    EXPECT_FALSE(fs::exists(dir + "/out.json"));
    EXPECT_FALSE(fs::exists(dir + "/out.hpp"));
    // Limits that are not reached change nothing.
    r = eomgen::test::run_command(eomgen + " --max-seconds 600 derive -q " +
                                  eomgen::test::model_path("two_link_planar.yaml") + " --json " + dir + "/out.json");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir + "/out.json"));
    fs::remove_all(dir);
}
