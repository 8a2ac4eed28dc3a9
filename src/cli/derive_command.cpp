// eomgen derive [MODEL] [--json FILE] [--stats] ...
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "cli/output_file.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/method_agreement.hpp"
#include "dynamics/newton_euler.hpp"
#include "emitters/c_emitter.hpp"
#include "emitters/cpp_emitter.hpp"
#include "emitters/json.hpp"
#include "emitters/html.hpp"
#include "emitters/latex.hpp"
#include "emitters/linearize_summary.hpp"
#include "emitters/matlab_emitter.hpp"
#include "emitters/pdf.hpp"
#include "emitters/python_emitter.hpp"
#include "dynamics/link_energy.hpp"
#include "dynamics/linearize.hpp"
#include "dynamics/adaptive_regressor.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/regressor.hpp"
#include "emitters/regressor_summary.hpp"
#include "emitters/summary.hpp"
#include "model/bake.hpp"
#include "model/cpp_names.hpp"
#include "model/expression.hpp"
#include "model/model_loader.hpp"
#include "simplification/cse.hpp"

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

// Operation counts of the generated C++ functions (--stats with or without --cpp).
std::string cpp_stats_text(const CppCode& code) {
    std::ostringstream s;
    s << "  generated C++ (per function):\n";
    for (const auto& f : code.functions)
        s << "    " << f.function << ": " << f.operations.multiplications << " mul, " << f.operations.additions
          << " add, " << f.operations.divisions << " div, " << f.operations.calls << " calls, " << f.temporaries
          << " temporaries (" << f.formulation << ")\n";
    return s.str();
}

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

std::string stats_text(const Model& model, const Dynamics& d, double load_seconds) {
    std::ostringstream s;
    s << "stats for " << model.name << " (" << model.dof() << " dof, " << method_name(d.method)
      << (d.simplified ? ", simplified" : ", shared subexpressions") << ")\n";
    s << "  time: model " << load_seconds * 1e3 << " ms";
    for (const auto& [phase, t] : d.timings) s << "; " << phase << " " << t * 1e3 << " ms";
    s << "\n";
    const int n = model.dof();
    auto report = [&](const std::string& name, const std::vector<GiNaC::ex>& es) {
        const Program p = eliminate_common_subexpressions(es);
        const OperationCount c = count_operations(p);
        s << "  " << name << ": " << c.multiplications << " mul, " << c.additions << " add, " << c.divisions
          << " div, " << c.calls << " calls (" << p.temps.size() << " shared subexpressions)\n";
    };
    std::vector<GiNaC::ex> M, H(d.H), G(d.G), tau(d.tau);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) M.push_back(d.M[i][j]);
    report("M (lower triangle)", M);
    report("H", H);
    report("G", G);
    report("tau", tau);
    report("T", {d.T});
    report("V", {d.V});
    return s.str();
}

// The PDF of `tex`. pdflatex typesets Latin text but not every Unicode character: a
// title or doc string with one it cannot typeset is an error at that text.
std::string pdf_of(const Model& model, const std::string& tex) {
    try {
        return render_pdf(tex);
    } catch (const PdfError& e) {
        const std::string what = e.what(), key = "Unicode character ";
        const size_t at = what.find(key), end = what.find(" (U+", at);
        if (at == std::string::npos || end == std::string::npos) throw;
        const std::string character = what.substr(at + key.size(), end - at - key.size());
        const std::string code = what.substr(end + 2, what.find(')', end) - end - 2);
        const std::string why = " has the character " + character + " (" + code +
                                "), which pdflatex cannot typeset (--pdf); --latex writes the document for "
                                "another TeX engine";
        if (model.title.find(character) != std::string::npos) throw ModelError(model.title_where, "the title" + why);
        for (const auto& p : model.parameters)
            if (p.doc.find(character) != std::string::npos)
                throw ModelError(p.doc_where, "the doc of parameter '" + p.name + "'" + why);
        throw;
    }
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
    c.run = [args]() -> int {
        return run_located(args->model, [&]() -> int {
            const auto t0 = std::chrono::steady_clock::now();
            const Model model = args->model.empty() ? builtin_model() : load_any_model(args->model, args->urdf, args->model_options);
            print_warnings(model, std::cerr);
            check_output_targets({args->json, args->cpp, args->c, args->python, args->matlab, args->latex, args->pdf, args->html},
                                 {args->model});
            const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            DeriveOptions options;
            options.simplify = args->simplify == "always"  ? SimplifyMode::Always
                               : args->simplify == "never" ? SimplifyMode::Never
                                                           : SimplifyMode::Auto;
            const Dynamics d = args->method == "newton-euler" ? derive_newton_euler(model, options)
                                                              : derive_lagrange(model, options);
            std::optional<Agreement> agreement;
            std::string agreement_text;
            if (args->method == "both") {
                const Dynamics ne = derive_newton_euler(model, options);
                AgreementOptions ao;
                ao.symbolic = model.dof() <= 3 || small_enough_to_simplify(model);
                agreement = compare_methods(model, d, ne, ao);
                agreement_text = describe(*agreement, d, ne);
            }
            std::optional<RegressorResult> derived_regressor;
            const Regressor* regressor = nullptr;
            const BaseParameters* base = nullptr;
            const AdaptiveRegressor* adaptive = nullptr;
            double regressor_seconds = 0, adaptive_seconds = 0;
            if (args->regressor) {
                const auto tr = std::chrono::steady_clock::now();
                Regressor r = standard_regressor(model);
                BaseParameters b = base_parameters(model, r);
                derived_regressor = RegressorResult{std::move(r), std::move(b), std::nullopt};
                regressor = &derived_regressor->regressor;
                base = &derived_regressor->base;
                const auto ta = std::chrono::steady_clock::now();
                regressor_seconds = std::chrono::duration<double>(ta - tr).count();
                if (args->adaptive) {
                    derived_regressor->adaptive = adaptive_regressor(model, *regressor);
                    adaptive = &*derived_regressor->adaptive;
                    adaptive_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - ta).count();
                }
            }
            std::vector<PendingOutput> outputs;
            std::optional<Linearization> lin;
            if (args->linearize) lin = linearize(model, d, parse_operating_point(model, args->at));
            if (!args->json.empty()) {
                JsonOptions json_options;
                json_options.linearization = lin ? &*lin : nullptr;
                json_options.regressor = regressor;
                json_options.base = base;
                json_options.adaptive = adaptive;
                outputs.push_back({args->json, emit_json(model, d, json_options)});
            }
            std::optional<DocumentPlan> plan;
            if (!args->latex.empty() || !args->pdf.empty() || !args->html.empty()) plan = plan_document(model, d);
            if (!args->html.empty()) outputs.push_back({args->html, emit_html(model, d, *plan, lin ? &*lin : nullptr)});
            if (!args->latex.empty() || !args->pdf.empty()) {
                const std::string tex = emit_latex(model, d, *plan, lin ? &*lin : nullptr, regressor, base,
                                                   adaptive);
                if (!args->latex.empty()) outputs.push_back({args->latex, tex});
                if (!args->pdf.empty()) outputs.push_back({args->pdf, pdf_of(model, tex)});
            }
            std::optional<CppCode> cpp;
            if (!args->cpp.empty() || !args->c.empty() || !args->python.empty() || !args->matlab.empty() || args->stats) {
                const auto bake = resolve_bake_names(model, split_names(args->bake));
                CodeOptions code;
                code.bake = bake;
                code.namespace_name = args->cpp_namespace;
                code.regressor = args->regressor;
                code.regressor_derived = derived_regressor ? &*derived_regressor : nullptr;
                code.adaptive = args->adaptive;
                const CodePlan plan = plan_code(model, d, code);
                cpp = emit_cpp(plan);
                if (!args->cpp.empty()) outputs.push_back({args->cpp, cpp->text});
                if (!args->c.empty()) outputs.push_back({args->c, emit_c(plan)});
                if (!args->python.empty()) outputs.push_back({args->python, emit_python(plan)});
                if (!args->matlab.empty()) {
                    std::string name = matlab_stem(args->matlab);
                    if (name.empty()) name = matlab_function_name_problem(model.name).empty() ? model.name : "eom_" + model.name;
                    outputs.push_back({args->matlab, emit_matlab(plan, name)});
                }
            }
            const bool stdout_taken = std::any_of(outputs.begin(), outputs.end(), [](const auto& o) { return o.path == "-"; });
            write_outputs(outputs, {args->model});
            if (!args->quiet && !stdout_taken)
                std::cout << emit_summary(model, d) << (lin ? emit_linearize_summary(model, *lin) : "")
                          << (regressor ? regressor_summary(model, *regressor, *base, adaptive) : "");
            if (args->stats) std::cerr << stats_text(model, d, load_seconds);
            if (args->stats && cpp) std::cerr << cpp_stats_text(*cpp);
            if (args->stats && regressor) std::cerr << regressor_stats_text(model, *regressor, *base, regressor_seconds,
                                                                      adaptive, adaptive_seconds);
            if (agreement) (stdout_taken ? std::cerr : std::cout) << agreement_text;
            check_stdout();
            return agreement && !agreement->ok() ? 1 : 0;
        });
    };
    return c;
}

}  // namespace eomgen
