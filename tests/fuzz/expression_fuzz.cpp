// libFuzzer harness: bytes as one model expression (parse_expression,
// src/model/expression.hpp) over a few parameter and coordinate names, then its
// value where it is closed (numeric_value) and at the parameters' values, as the
// model parser evaluates defaults. Build and run: tests/fuzz/run_fuzzers.sh.
#include <ginac/ginac.h>

#include "fuzz_support.hpp"
#include "model/expression.hpp"

namespace {

struct Names {
    GiNaC::symbol m{"m"}, l{"l"}, g{"g"}, q1{"q1"}, q1_dot{"q1_dot"}, Catalan{"Catalan"};
    GiNaC::symtab table{{"m", m}, {"l", l}, {"g", g}, {"q1", q1}, {"q1_dot", q1_dot}, {"Catalan", Catalan}};
    GiNaC::exmap defaults{{m, GiNaC::numeric(3, 2)}, {l, GiNaC::numeric(1, 2)}, {g, GiNaC::numeric(981, 100)},
                          {q1, GiNaC::numeric(1, 3)}, {q1_dot, GiNaC::numeric(-2)}, {Catalan, GiNaC::numeric(7)}};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const Names names;
    return eomgen::fuzz::run_refusing_gracefully(data, size, [](const std::string& text) {
        const eomgen::SourceLocation where{"fuzz.yaml", 1, 1};
        const GiNaC::ex e = eomgen::parse_expression(text, names.table, where);
        eomgen::check_powers_at(e, names.defaults, where, text);  // as the model parser does
        eomgen::numeric_value(e.subs(names.defaults), where, "the fuzzed expression");
    });
}
