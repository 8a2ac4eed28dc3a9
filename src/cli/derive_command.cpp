// eomgen derive [MODEL] [--json FILE] [--stats] ...
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "cli/output_file.hpp"
#include "emitters/matlab_emitter.hpp"
#include "eomgen/eomgen.hpp"
#include "model/cpp_names.hpp"
#include "model/model_loader.hpp"

namespace eomgen {

namespace {

struct DeriveArgs {
    std::string model;
    std::string json;
    std::string method = "lagrange";
    std::string simplify = "auto";
    bool stats = false;
    std::string cpp;            // --cpp FILE
    std::string c;              // --c FILE
    std::string python;         // --python FILE
    std::string matlab;         // --matlab FILE
    std::string bake;           // --bake NAMES
    std::string cpp_namespace;  // --namespace NS
    bool quiet = false;
    std::string latex;       // --latex FILE
    std::string pdf;         // --pdf FILE
    std::string html;        // --html FILE
    bool linearize = false;  // --linearize
    bool regressor = false;  // --regressor
    bool adaptive = false;   // --adaptive
    std::string at;          // --at NAME=VALUE,...
    UrdfOptions urdf;        // --root LINK, --tip LINK (URDF models)
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

// The name of the MATLAB file's main function: the file's name without its directory
// and .m ("" for stdout).
std::string matlab_stem(const std::string& path) {
    if (path == "-") return "";
    std::string stem = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
    if (stem.size() > 2 && stem.compare(stem.size() - 2, 2, ".m") == 0) stem.resize(stem.size() - 2);
    return stem;
}

std::vector<std::string> split_names(const std::string& list) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(list);
    while (std::getline(in, item, ',')) {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

// The library's options for what `args` asks.
api::Options api_options(const DeriveArgs& args) {
    api::Options o = api_model_options(args.model_options);
    o.method = args.method == "newton-euler" ? api::Method::NewtonEuler
               : args.method == "both"       ? api::Method::Both
                                             : api::Method::Lagrange;
    o.simplify = args.simplify == "always"  ? api::Simplify::Always
                 : args.simplify == "never" ? api::Simplify::Never
                                            : api::Simplify::Auto;
    o.urdf_root = args.urdf.root;
    o.urdf_tip = args.urdf.tip;
    o.regressor = args.regressor;
    o.adaptive = args.adaptive;
    o.linearize = args.linearize;
    o.linearize_at = args.at;
    return o;
}

// Loads, derives and writes what `args` asks, through the library's API; the exit status.
int run_derive(const DeriveArgs& args) {
    const api::Options options = api_options(args);
    const api::LoadedModel model = api::load(args.model, options);
    for (const std::string& w : model.warnings()) std::cerr << w << "\n";
    check_output_targets({args.json, args.cpp, args.c, args.python, args.matlab, args.latex, args.pdf, args.html},
                         {args.model});
    const api::Result r = api::derive(model, options);
    api::CppOptions code;
    code.bake = split_names(args.bake);
    code.namespace_name = args.cpp_namespace;
    std::vector<PendingOutput> outputs;
    if (!args.json.empty()) outputs.push_back({args.json, api::json(r)});
    if (!args.html.empty()) outputs.push_back({args.html, api::html(r)});
    if (!args.latex.empty()) outputs.push_back({args.latex, api::latex(r)});
    if (!args.pdf.empty()) outputs.push_back({args.pdf, api::pdf(r)});
    if (!args.cpp.empty()) outputs.push_back({args.cpp, api::cpp_header(r, code)});
    if (!args.c.empty()) outputs.push_back({args.c, api::c_header(r, code)});
    if (!args.python.empty()) outputs.push_back({args.python, api::python_module(r, code)});
    if (!args.matlab.empty()) outputs.push_back({args.matlab, api::matlab_file(r, matlab_stem(args.matlab), code)});
    const std::string stats = args.stats ? api::stats(r, code) : "";  // before anything is written: it can fail
    const bool stdout_taken = std::any_of(outputs.begin(), outputs.end(), [](const auto& o) { return o.path == "-"; });
    write_outputs(outputs, {args.model});
    if (!args.quiet && !stdout_taken) std::cout << api::summary(r);
    std::cerr << stats;
    if (args.method == "both") (stdout_taken ? std::cerr : std::cout) << api::agreement(r);
    check_stdout();
    return r.methods_agree() ? 0 : 1;
}

}  // namespace

Command add_derive_command(CLI::App& app) {
    auto args = std::make_shared<DeriveArgs>();
    CLI::App* sub = app.add_subcommand("derive", "Derive the equations of motion tau = M(q) qdd + H(q, qd) + G(q) + D(qd)");
    sub->add_option("MODEL", args->model,
                    "Model file (YAML, docs/model-file.md, or URDF by its .urdf extension). Without it: the built-in lecture arm, the planar "
                    "two-link arm with slender uniform links");
    sub->add_option("--json", args->json, "Write the JSON result (docs/json-format.md) to FILE ('-' for stdout)");
    sub->add_option("--method", args->method,
                    "Derivation: lagrange (Lagrange-Euler), newton-euler (recursive Newton-Euler; the JSON also gets "
                    "the joint reactions), or both: derive both ways, write the Lagrange results and report whether "
                    "M, H, G and tau agree, symbolically for models up to 3 dof (or small enough to simplify) and "
                    "numerically at 100 random states for every model; exit status 1 if they do not")
        ->check(CLI::IsMember({"lagrange", "newton-euler", "both"}));
    sub->add_option("--simplify", args->simplify,
                    "auto: bring small models (up to 4 dof, or planar chains of up to 7 links) to the lecture's compact form and keep "
                    "larger ones as shared subexpressions; always; never")
        ->check(CLI::IsMember({"auto", "always", "never"}));
    sub->add_option("--cpp", args->cpp,
                    "Write the optimized C++ header (docs/generated-api.md) to FILE ('-' for stdout)");
    sub->add_option("--c", args->c,
                    "Write a C99 header (no Eigen, no heap: for microcontrollers; docs/generated-c.md) with the "
                    "same functions, NAME_mass_matrix(q, p, M) ..., to FILE ('-' for stdout)");
    sub->add_option("--python", args->python,
                    "Write a Python module (NumPy; docs/generated-python.md) with the same functions to FILE "
                    "('-' for stdout)");
    sub->add_option("--matlab", args->matlab,
                    "Write a MATLAB / GNU Octave function file (docs/generated-matlab.md) to FILE, named NAME.m: "
                    "NAME() returns a struct of the same functions ('-' for stdout: NAME is the model's name)")
        ->check(CLI::Validator(
            [](std::string& path) {
                const std::string stem = matlab_stem(path);
                return stem.empty() ? std::string() : matlab_function_name_problem(stem);
            },
            "NAME.m"));
    sub->add_option("--bake", args->bake,
                    "Comma-separated parameters whose default values are folded into the generated code as "
                    "constants (dropped from its Parameters); 'all' for every parameter, 'non-inertial' for every "
                    "parameter not in a link's mass, centre of mass or inertia");
    sub->add_option("--namespace", args->cpp_namespace, "Namespace of the generated C++ (default eom::NAME)")
        ->check(CLI::Validator(namespace_problem, "NAMESPACE"));
    sub->add_flag("--stats", args->stats, "Print sizes, operation counts and times (on stderr)");
    sub->add_flag("-q,--quiet", args->quiet, "Do not print the summary");
    sub->add_option("--latex", args->latex,
                    "Write the step-by-step derivation as a LaTeX document to FILE ('-' for stdout)");
    sub->add_option("--pdf", args->pdf, "Write the derivation document as PDF (compiled with pdflatex) to FILE");
    sub->add_option("--html", args->html,
                    "Write the derivation document as one self-contained HTML page with MathML (no scripts or "
                    "downloads; readable on a phone) to FILE ('-' for stdout)");
    CLI::Option* regressor_flag =
        sub->add_flag("--regressor", args->regressor,
                      "Derive the inertial-parameter regressor Y (tau = Y pi) and the base parameters "
                      "(docs/identification.md): in the summary, the JSON, the LaTeX document and, with --cpp, "
                      "the header's standard_parameters, regressor, base_parameters and base_regressor");
    sub->add_flag("--adaptive", args->adaptive,
                  "With --regressor: also its adaptive-control (Slotine-Li) form Y_r(q, qd, qd_r, qdd_r) pi = "
                  "M qdd_r + C(q, qd) qd_r + G + D(qd), C of Christoffel symbols, and Y_r,base pi_base, with the "
                  "reference velocities and accelerations NAME_dot_r, NAME_ddot_r (the JSON's \"Y_adaptive\" and "
                  "\"Y_base_adaptive\")")
        ->needs(regressor_flag);
    CLI::Option* linearize_flag =
        sub->add_flag("--linearize", args->linearize,
                      "Small oscillations about an equilibrium: M0 dq'' + D0 dq' + K dq = 0, the natural "
                      "frequencies, mode shapes and damping ratios, and the state-space A, B (in the summary, "
                      "the LaTeX and HTML documents and, with --json, the JSON's \"linearization\")");
    sub->add_option("--at", args->at,
                    "The equilibrium for --linearize as NAME=VALUE,... (values may use the parameters and pi); "
                    "coordinates not named are 0")
        ->needs(linearize_flag);
    sub->add_option("--root", args->urdf.root,
                    "URDF models: the link taken as the fixed base (default: the URDF's root link)");
    sub->add_option("--tip", args->urdf.tip,
                    "URDF models: keep only the chain from the root link down to this link");
    add_model_options(sub, args->model_options);
    Command c;
    c.app = sub;
    c.run = [args]() -> int { return run_located(args->model, [&] { return run_derive(*args); }); };
    return c;
}

}  // namespace eomgen
