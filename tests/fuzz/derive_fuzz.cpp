// libFuzzer harness: bytes as a small YAML model (at most 3 moving joints), derived by
// both methods and written by every emitter (C++, C, Python, MATLAB, LaTeX, HTML,
// JSON, the summary): past the parser, into the derivation and the emitters. A
// refusal must be a ModelError at the file with a line, or another std::exception;
// anything else (a crash, a sanitizer report, a hang, memory beyond the limit) is a
// finding. Build and run: tests/fuzz/run_fuzzers.sh.
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "emitters/c_emitter.hpp"
#include "emitters/cpp_emitter.hpp"
#include "emitters/html.hpp"
#include "emitters/json.hpp"
#include "emitters/latex.hpp"
#include "emitters/matlab_emitter.hpp"
#include "emitters/python_emitter.hpp"
#include "emitters/summary.hpp"
#include "fuzz_support.hpp"
#include "planning/code_plan.hpp"
#include "planning/document_plan.hpp"
#include "simplification/inexact_numbers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 2048) return 0;
    GiNaC::Digits = eomgen::working_digits;
    return eomgen::fuzz::run_refusing_gracefully(data, size, [](const std::string& text) {
        const eomgen::Model m = eomgen::parse_model(text, "fuzz.yaml");
        if (m.dof() > 3 || m.links.size() > 4) return;
        const eomgen::Dynamics lagrange = eomgen::derive_lagrange(m);
        (void)eomgen::derive_newton_euler(m);
        const eomgen::CodePlan plan = eomgen::plan_code(m, lagrange, {});
        (void)eomgen::emit_cpp(plan);
        (void)eomgen::emit_c(plan);
        (void)eomgen::emit_python(plan);
        (void)eomgen::emit_matlab(plan, "fuzzed");
        const eomgen::DocumentPlan doc = eomgen::plan_document(m, lagrange);
        (void)eomgen::emit_latex(m, lagrange, doc);
        (void)eomgen::emit_html(m, lagrange, doc);
        (void)eomgen::emit_json(m, lagrange);
        (void)eomgen::emit_summary(m, lagrange);
    });
}
