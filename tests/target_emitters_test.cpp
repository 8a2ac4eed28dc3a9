// The C, Python and MATLAB/Octave outputs (eomgen derive --c, --python, --matlab),
// each executed: for shipped models and seeded random CAD-precision chains, at
// random states and with default and changed parameter values, every function
// against the generated C++ header (itself checked against KDL and a numeric
// Newton-Euler in cpp_emitter_check). The C header is compiled with gcc -std=c99
// -Wall -Wextra -Wpedantic -Werror, the module run by Debian's python3 with NumPy,
// the function file by GNU Octave (all states of a model in one run of each).
// Also: the same bytes on every run and whatever other outputs are asked for, and
// nothing written on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "model/model_loader.hpp"
#include "support/random_chain.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"
#include "support/compare.hpp"

namespace {

using eomgen::test::make_temp_dir;
using eomgen::test::model_path;
using eomgen::test::read_file;
using eomgen::test::run_command;

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string derive(const std::string& args) {
    return std::string(eomgen::test::eomgen_binary()) + " derive " + args;
}

// Each driver prints, per state, 8 lines: M (by rows), H, G, C (by rows), tau,
// qdd, T, V; every number with 17 significant digits.
const char* const kFunctions[] = {"mass_matrix", "bias", "gravity", "coriolis", "inverse_dynamics",
                                  "forward_dynamics", "kinetic_energy", "potential_energy"};

std::vector<std::vector<double>> parse_lines(const std::string& text) {
    std::vector<std::vector<double>> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::istringstream ls(line);
        std::string word;
        while (ls >> word) v.push_back(std::strtod(word.c_str(), nullptr));
        lines.push_back(v);
    }
    return lines;
}

// The struct members of parameters named like keywords of C or MATLAB (but not of
// C++): the name with '_' appended (docs/generated-c.md, docs/generated-matlab.md).
std::string c_field(const std::string& name) { return name == "restrict" ? name + "_" : name; }
std::string matlab_field(const std::string& name) {
    for (const char* keyword : {"end", "function", "if", "for", "while", "switch", "global"})
        if (name == keyword) return name + "_";
    // (at most 63 characters: the first 48, numbered; one such name in the tests)
    return name.size() > 63 ? name.substr(0, 48) + "_1" : name;
}

// The drivers of the four targets for `model`; the states file has one state a
// line: a flag (1: the parameters that follow, 0: the defaults), the parameter
// values in model order, q, qd, qdd, tau.
struct Drivers {
    std::string cpp, c, python, octave;
};

Drivers drivers(const eomgen::Model& m, int states) {
    const int n = m.dof();
    const size_t np = m.parameters.size();
    const std::string N = std::to_string(n), P = std::to_string(np), K = std::to_string(states);
    Drivers d;
    // C and C++ share the reading and printing.
    auto c_like = [&](bool cpp) {
        std::string s = cpp ? "#include \"model.hpp\"\n#include <cstdio>\nnamespace m = eom::" + m.name + ";\n"
                            : "#include \"model.h\"\n#include <stdio.h>\n";
        s += "static void put(const double* v, int k) { for (int i = 0; i < k; ++i) printf(\"%.17g \", v[i]); "
             "printf(\"\\n\"); }\n";
        s += "int main(int argc, char** argv) {\n  (void)argc;\n  FILE* f = fopen(argv[1], \"r\");\n";
        s += "  for (int k = 0; k < " + K + "; ++k) {\n    int flag = 0;\n    if (fscanf(f, \"%d\", &flag) != 1) return 1;\n";
        s += "    double pv[" + std::to_string(np + 1) + "], x[" + std::to_string(4 * n + 1) + "];\n";
        s += "    for (int i = 0; i < " + P + "; ++i) if (fscanf(f, \"%lf\", &pv[i]) != 1) return 1;\n";
        s += "    for (int i = 0; i < " + std::to_string(4 * n) + "; ++i) if (fscanf(f, \"%lf\", &x[i]) != 1) return 1;\n";
        s += cpp ? "    m::Parameters p;\n" : "    " + m.name + "_parameters p = " + m.name + "_default_parameters();\n";
        s += "    if (flag) {\n";
        for (size_t i = 0; i < np; ++i)
            s += "      p." + (cpp ? m.parameters[i].name : c_field(m.parameters[i].name)) + " = pv[" + std::to_string(i) +
                 "];\n";
        s += "    }\n    (void)pv;\n";
        s += "    double M[" + std::to_string(n * n + 1) + "], C[" + std::to_string(n * n + 1) + "], v[" +
             std::to_string(n + 1) + "];\n";
        if (cpp) {
            s += "    m::Vector q, qd, qdd, tau;\n";
            s += "    for (int i = 0; i < " + N + "; ++i) { q[i] = x[i]; qd[i] = x[" + N + " + i]; qdd[i] = x[2*" + N +
                 " + i]; tau[i] = x[3*" + N + " + i]; }\n";
            s += "    const m::Matrix MM = m::mass_matrix(q, p), CC = m::coriolis(q, qd, p);\n";
            s += "    for (int i = 0; i < " + N + "; ++i) for (int j = 0; j < " + N + "; ++j) { M[i*" + N +
                 " + j] = MM(i, j); C[i*" + N + " + j] = CC(i, j); }\n";
            s += "    put(M, " + N + "*" + N + ");\n";
            for (const char* fn : {"bias(q, qd, p)", "gravity(q, p)"})
                s += "    { const m::Vector r = m::" + std::string(fn) + "; put(r.data(), " + N + "); }\n";
            s += "    put(C, " + N + "*" + N + ");\n";
            for (const char* fn : {"inverse_dynamics(q, qd, qdd, p)", "forward_dynamics(q, qd, tau, p)"})
                s += "    { const m::Vector r = m::" + std::string(fn) + "; put(r.data(), " + N + "); }\n";
            s += "    v[0] = m::kinetic_energy(q, qd, p); put(v, 1);\n";
            s += "    v[0] = m::potential_energy(q, p); put(v, 1);\n";
        } else {
            const std::string pre = m.name + "_";
            s += "    const double* q = x; const double* qd = x + " + N + "; const double* qdd = x + 2*" + N +
                 "; const double* tau = x + 3*" + N + ";\n";
            s += "    (void)qdd; (void)tau;\n";
            s += "    " + pre + "mass_matrix(q, &p, M); put(M, " + N + "*" + N + ");\n";
            s += "    " + pre + "bias(q, qd, &p, v); put(v, " + N + ");\n";
            s += "    " + pre + "gravity(q, &p, v); put(v, " + N + ");\n";
            s += "    " + pre + "coriolis(q, qd, &p, C); put(C, " + N + "*" + N + ");\n";
            s += "    " + pre + "inverse_dynamics(q, qd, qdd, &p, v); put(v, " + N + ");\n";
            s += "    if (" + pre + "forward_dynamics(q, qd, tau, &p, v) != 0) return 3;\n    put(v, " + N + ");\n";
            s += "    v[0] = " + pre + "kinetic_energy(q, qd, &p); put(v, 1);\n";
            s += "    v[0] = " + pre + "potential_energy(q, &p); put(v, 1);\n";
        }
        s += "  }\n  fclose(f);\n  return 0;\n}\n";
        return s;
    };
    d.cpp = c_like(true);
    d.c = c_like(false);

    std::string names;
    for (const auto& par : m.parameters) names += "\"" + par.name + "\", ";
    d.python = "import importlib.util\nimport sys\n\nimport numpy as np\n\n"
               "spec = importlib.util.spec_from_file_location('generated', sys.argv[1])\n"
               "m = importlib.util.module_from_spec(spec)\nspec.loader.exec_module(m)\n"
               "names = [" + names + "]\nn = " + N + "\n"
               "def put(v):\n    print(' '.join('%.17g' % x for x in np.ravel(v)))\n"
               "for line in open(sys.argv[2]):\n"
               "    w = [float(x) for x in line.split()]\n"
               "    if not w:\n        continue\n"
               "    p = dict(zip(names, w[1:1 + len(names)])) if w[0] else None\n"
               "    x = np.array(w[1 + len(names):])\n"
               "    q, qd, qdd, tau = x[:n], x[n:2 * n], x[2 * n:3 * n], x[3 * n:]\n"
               "    put(m.mass_matrix(q, p))\n    put(m.bias(q, qd, p))\n    put(m.gravity(q, p))\n"
               "    put(m.coriolis(q, qd, p))\n    put(m.inverse_dynamics(q, qd, qdd, p))\n"
               "    put(m.forward_dynamics(q, qd, tau, p))\n"
               "    T = m.kinetic_energy(q, qd, p)\n    V = m.potential_energy(q, p)\n"
               "    assert type(T) is float and type(V) is float\n    put([T])\n    put([V])\n";

    std::string fields;
    for (size_t i = 0; i < np; ++i)
        fields += "    p." + matlab_field(m.parameters[i].name) + " = w(" + std::to_string(i + 2) + ");\n";
    d.octave = "eom = targets();\nS = load('-ascii', 'states.txt');\nn = " + N + "; np = " + P + ";\n"
               "put = @(v) fprintf('%s\\n', sprintf('%.17g ', v));\n"
               "for k = 1:rows(S)\n  w = S(k, :);\n  x = w(2 + np:end);\n"
               "  q = x(1:n)'; qd = x(n + 1:2*n)'; qdd = x(2*n + 1:3*n)'; tau = x(3*n + 1:4*n)';\n"
               "  if w(1)\n    p = struct();\n" + fields +
               "    a = {p};\n  else\n    a = {};\n  end\n"
               "  M = eom.mass_matrix(q, a{:}); put(M.');\n"
               "  put(eom.bias(q, qd, a{:}));\n  put(eom.gravity(q, a{:}));\n"
               "  C = eom.coriolis(q, qd, a{:}); put(C.');\n"
               "  put(eom.inverse_dynamics(q, qd, qdd, a{:}));\n  put(eom.forward_dynamics(q, qd, tau, a{:}));\n"
               "  put(eom.kinetic_energy(q, qd, a{:}));\n  put(eom.potential_energy(q, a{:}));\n"
               "end\n";
    return d;
}

void expect_close(const std::vector<std::vector<double>>& reference, const std::vector<std::vector<double>>& got,
                  const std::string& target) {
    ASSERT_EQ(got.size(), reference.size()) << target << ": lines of output";
    for (size_t l = 0; l < reference.size(); ++l) {
        const std::string where = target + " " + kFunctions[l % 8] + " at state " + std::to_string(l / 8);
        ASSERT_EQ(got[l].size(), reference[l].size()) << where;
        double scale = 0;
        for (double x : reference[l]) scale = eomgen::test::worst_of(scale, std::fabs(x));
        for (size_t i = 0; i < reference[l].size(); ++i)
            EXPECT_LE(std::fabs(got[l][i] - reference[l][i]), scale > 0 ? 1e-9 * scale : 1e-12)
                << where << " entry " << i << ": " << got[l][i] << " vs C++ " << reference[l][i];
    }
}

std::string run_ok(const std::string& command) {
    const auto r = run_command(command, false);
    EXPECT_EQ(r.status, 0) << command << "\n" << r.output;
    return r.output;
}

// Every target against the C++ header for the model file `path`.
void check_targets(const std::string& path, const std::string& options = "") {
    const eomgen::Model m = eomgen::load_any_model(path);
    const int n = m.dof(), states = 6;
    ASSERT_GT(n, 0);
    const std::string dir = make_temp_dir("eomgen_targets");
    const auto derived = run_command(derive("'" + path + "' -q " + options + " --cpp " + dir + "/model.hpp --c " + dir +
                                            "/model.h --python " + dir + "/model_module.py --matlab " + dir +
                                            "/targets.m"));
    ASSERT_EQ(derived.status, 0) << derived.output;

    std::mt19937 rng(20261215u + static_cast<unsigned>(n));
    std::ostringstream st;
    st.precision(17);
    for (int k = 0; k < states; ++k) {
        st << (k % 2);
        for (const auto& par : m.parameters) {
            const double v = par.value ? *par.value : 1.0;
            // Changed by up to 1 %: well inside the physically consistent range.
            st << " " << (k % 2 ? v * (1 + 0.01 * eomgen::test::uniform(rng, -1, 1)) : v);
        }
        for (double range : {3.0, 2.0, 4.0, 5.0})
            for (int i = 0; i < n; ++i) st << " " << eomgen::test::uniform(rng, -range, range);
        st << "\n";
    }
    write(dir + "/states.txt", st.str());
    const Drivers d = drivers(m, states);
    write(dir + "/cpp_driver.cpp", d.cpp);
    write(dir + "/c_driver.c", d.c);
    write(dir + "/driver.py", d.python);
    write(dir + "/driver.m", d.octave);

    run_ok(std::string(EOMGEN_TEST_CXX) + " -std=c++17 -O0 -I" + EOMGEN_TEST_EIGEN + " -o " + dir + "/cpp_driver " +
           dir + "/cpp_driver.cpp 2>&1");
    const auto reference = parse_lines(run_ok(dir + "/cpp_driver " + dir + "/states.txt"));
    ASSERT_EQ(reference.size(), static_cast<size_t>(8 * states));

    run_ok(std::string(EOMGEN_TEST_CC) + " -std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -o " + dir + "/c_driver " + dir +
           "/c_driver.c -lm 2>&1");
    expect_close(reference, parse_lines(run_ok(dir + "/c_driver " + dir + "/states.txt")), "C");

    expect_close(reference,
                 parse_lines(run_ok(std::string(EOMGEN_TEST_PYTHON) + " -B " + dir + "/driver.py " + dir +
                                    "/model_module.py " + dir + "/states.txt")),
                 "Python");

    expect_close(reference,
                 parse_lines(run_ok("cd " + dir + " && " + EOMGEN_TEST_OCTAVE + " --no-gui -q --norc --no-history driver.m")),
                 "Octave");
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);  // kept for a look when it failed
}

TEST(TargetEmitters, TwoLinkPlanar) { check_targets(model_path("two_link_planar.yaml")); }
TEST(TargetEmitters, CartSpringPendulum) { check_targets(model_path("cart_spring_pendulum.yaml")); }
TEST(TargetEmitters, Puma560) { check_targets(model_path("puma560.yaml")); }
TEST(TargetEmitters, KukaIiwa7) { check_targets(model_path("kuka_iiwa7.yaml")); }
TEST(TargetEmitters, TorsoTwoArmsTree) { check_targets(model_path("torso_two_arms.yaml")); }
TEST(TargetEmitters, GripperFriction) { check_targets(model_path("gripper.yaml")); }

// A model written by the test into a directory of its own, removed after.
void check_written_model(const std::string& yaml, const std::string& options = "") {
    const std::string dir = make_temp_dir("eomgen_model");
    write(dir + "/model.yaml", yaml);
    check_targets(dir + "/model.yaml", options);
    std::filesystem::remove_all(dir);
}

// Random chains as CAD exports write them: numeric inertias (7 joints) and symbolic
// inertial parameters (6 joints).
TEST(TargetEmitters, CadChainNumeric7Joints) {
    check_written_model(eomgen::test::random_cad_chain_yaml(2, 7));
}
TEST(TargetEmitters, CadChainSymbolic6Joints) {
    check_written_model(eomgen::test::random_cad_chain_yaml(3, 6, eomgen::test::CadInertia::Symbolic));
}

// A seeded random chain (oblique axes, prismatic joints, springs, dampers) without
// the lecture-form simplification.
TEST(TargetEmitters, RandomChain5Joints) {
    check_written_model(eomgen::test::random_chain_yaml(4, 5), "--simplify never");
}

// Names as long as CAD exports write them: two 55-character coordinates (their
// _ddot names are longer than MATLAB's 63 characters) and a 64-character parameter.
// The MATLAB emitter once appended '_' to such names forever.
TEST(TargetEmitters, NamesLongerThanMatlabAllows) {
    const std::string a(55, 'a'), b = std::string(54, 'b') + "2", length = "link_length_" + std::string(52, 'x');
    ASSERT_EQ(length.size(), 64u);
    check_written_model("name: long_names\ngravity: [0, -g, 0]\nparameters:\n  " + length +
                        ": 0.8123456789\n  m: 1.2345678\n  g: 9.81\nlinks:\n"
                        "  - name: link1\n    joint: {name: " + a + ", type: revolute, axis: [0, 0, 1]}\n"
                        "    mass: m\n    com: [" + length + "/2, 0, 0]\n    inertia: {izz: m*" + length + "^2/12}\n"
                        "  - name: link2\n    origin: {xyz: [" + length + ", 0, 0]}\n"
                        "    joint: {name: " + b + ", type: revolute, axis: [0, 0, 1]}\n"
                        "    mass: m\n    com: [0.3, 0, 0]\n    inertia: {izz: 0.02}\n");
}

// Coordinates and parameters named like keywords and builtins of the targets
// (lambda, sin, end, restrict, i, np, function, h) and like temporaries (x0).
TEST(TargetEmitters, NamesThatAreKeywordsOfTheTargets) {
    check_written_model(R"(name: clash
gravity: [0, -g, 0]
parameters:
  restrict: {value: 1.3, doc: 'a C99 keyword'}
  end: {value: 0.7, doc: 'a MATLAB keyword'}
  i: {value: 0.9}
  np: {value: 1.1}
  h: {value: 0.4}
  function: {value: 0.5}
  g: {value: 9.81}
links:
  - name: link1
    joint: {name: lambda, type: revolute, axis: [0, 0, 1]}
    mass: restrict
    com: [i/2, 0, 0]
    inertia: {ixx: 0.01, iyy: restrict*i^2/12, izz: restrict*i^2/12}
  - name: link2
    joint: {name: sin, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [i, 0, 0]}
    mass: end
    com: [np/2, 0, 0]
    inertia: {ixx: 0.01, iyy: end*np^2/12, izz: end*np^2/12}
  - name: link3
    joint: {name: x0, type: prismatic, axis: [1, 0, 0]}
    origin: {xyz: [np, 0, 0]}
    mass: function
    com: [h/2, 0, 0]
    inertia: {ixx: 0.01, iyy: 0.02, izz: 0.02}
)");
}

// Same bytes on every run, and whatever other outputs are asked for.
TEST(TargetEmitters, DeterministicAndIndependentOfOtherOutputs) {
    for (const std::string model : {"two_link_planar.yaml", "torso_two_arms.yaml"}) {
        const std::string path = model_path(model);
        const std::string a = make_temp_dir("eomgen_det"), b = make_temp_dir("eomgen_det");
        ASSERT_EQ(run_command(derive(path + " -q --json " + a + "/m.json --cpp " + a + "/m.hpp --c " + a + "/m.h --python " +
                                     a + "/m.py --matlab " + a + "/arm.m --latex " + a + "/m.tex"))
                      .status,
                  0);
        for (const std::string& file : {std::string("m.h"), std::string("m.py"), std::string("arm.m")}) {
            const std::string option = file == "m.h" ? "--c" : file == "m.py" ? "--python" : "--matlab";
            ASSERT_EQ(run_command(derive(path + " -q " + option + " " + b + "/" + file)).status, 0);
            const std::string alone = read_file(b + "/" + file);
            EXPECT_FALSE(alone.empty());
            EXPECT_EQ(alone, read_file(a + "/" + file)) << model << " " << option;
            ASSERT_EQ(run_command(derive(path + " -q " + option + " " + b + "/" + file + " --stats")).status, 0);
            EXPECT_EQ(read_file(b + "/" + file), alone) << model << " " << option << " with --stats";
            if (option != "--matlab") {  // stdout: the same bytes (--matlab -: named after the model)
                const auto out = run_command(derive(path + " " + option + " -"), false);
                EXPECT_EQ(out.output, alone) << model << " " << option << " -";
            }
        }
        for (const char* file : {"m.h", "m.py", "arm.m"})
            EXPECT_NE(read_file(a + "/" + file).find("— do not edit"), std::string::npos) << file;
    }
}

// Bad input (a malformed model, a file name MATLAB cannot call): status 2, nothing written.
TEST(TargetEmitters, NothingWrittenOnBadInput) {
    const std::string dir = make_temp_dir("eomgen_bad");
    const std::string outputs = " --c " + dir + "/m.h --python " + dir + "/m.py --matlab " + dir + "/arm.m";
    auto r = run_command(derive(eomgen::test::source_dir() + "/tests/malformed/bad_identifier.yaml" + outputs));
    EXPECT_EQ(r.status, 2) << r.output;
    r = run_command(derive(model_path("two_link_planar.yaml") + " --c " + dir + "/m.h --matlab " + dir + "/two-link.m"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("MATLAB"), std::string::npos) << r.output;
    r = run_command(derive(model_path("two_link_planar.yaml") + " --matlab " + dir + "/end.m"));
    EXPECT_EQ(r.status, 2) << r.output;
    for (const char* file : {"/m.h", "/m.py", "/arm.m", "/two-link.m", "/end.m"})
        EXPECT_TRUE(read_file(dir + file).empty() && !std::ifstream(dir + file).good()) << file;
}

}  // namespace
