// eomgen derive [MODEL] [--json FILE] [--stats] ...
#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "dynamics/lagrange.hpp"
#include "emitters/json.hpp"
#include "emitters/summary.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

namespace {

struct DeriveArgs {
    std::string model;
    std::string json;
    std::string method = "lagrange";
    std::string simplify = "auto";
    bool stats = false;
    bool quiet = false;
};

std::string stats_text(const Model& model, const Dynamics& d, double load_seconds) {
    std::ostringstream s;
    s << "stats for " << model.name << " (" << model.dof() << " dof, " << d.method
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

}  // namespace

Command add_derive_command(CLI::App& app) {
    auto args = std::make_shared<DeriveArgs>();
    CLI::App* sub = app.add_subcommand("derive", "Derive the equations of motion tau = M(q) qdd + H(q, qd) + G(q) + D(qd)");
    sub->add_option("MODEL", args->model,
                    "Model file (YAML, contract section 1). Without it: the built-in lecture arm, the planar "
                    "two-link arm with slender uniform links");
    sub->add_option("--json", args->json, "Write the JSON result (contract section 3) to FILE ('-' for stdout)");
    sub->add_option("--method", args->method, "Derivation: lagrange")
        ->check(CLI::IsMember({"lagrange"}));
    sub->add_option("--simplify", args->simplify,
                    "auto: bring small models (up to 4 dof, or planar chains) to the lecture's compact form and keep "
                    "larger ones as shared subexpressions; always; never")
        ->check(CLI::IsMember({"auto", "always", "never"}));
    sub->add_flag("--stats", args->stats, "Print sizes, operation counts and times (on stderr)");
    sub->add_flag("-q,--quiet", args->quiet, "Do not print the summary");
    Command c;
    c.app = sub;
    c.run = [args]() -> int {
        const auto t0 = std::chrono::steady_clock::now();
        const Model model = args->model.empty() ? builtin_model() : load_model(args->model);
        const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        DeriveOptions options;
        options.simplify = args->simplify == "always"  ? SimplifyMode::Always
                           : args->simplify == "never" ? SimplifyMode::Never
                                                       : SimplifyMode::Auto;
        const Dynamics d = derive_lagrange(model, options);
        std::vector<PendingOutput> outputs;
        if (!args->json.empty()) outputs.push_back({args->json, emit_json(model, d)});
        const bool stdout_taken = std::any_of(outputs.begin(), outputs.end(), [](const auto& o) { return o.path == "-"; });
        write_outputs(outputs);
        if (!args->quiet && !stdout_taken) std::cout << emit_summary(model, d);
        if (args->stats) std::cerr << stats_text(model, d, load_seconds);
        return 0;
    };
    return c;
}

}  // namespace eomgen
