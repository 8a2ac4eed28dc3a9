// libFuzzer harness: bytes as `eomgen identify`'s data file (parse_measurements,
// src/dynamics/measurements.hpp) for a two-joint model. A refusal must be located:
// a ModelError at the data file with a line (an unlocated one is a finding).
// Build and run: tests/fuzz/run_fuzzers.sh.
#include <cmath>
#include <cstdlib>

#include "dynamics/measurements.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const eomgen::Measurements m = eomgen::parse_measurements(text, "fuzz.csv", {"theta1", "theta2"});
        // What is accepted is finite, one file line per sample.
        if (!m.q.allFinite() || !m.qd.allFinite() || !m.qdd.allFinite() || !m.tau.allFinite() ||
            static_cast<int>(m.lines.size()) != m.samples())
            std::abort();
    } catch (const eomgen::ModelError& e) {
        if (e.where().file != "fuzz.csv" || e.where().line < 1) std::abort();  // unlocated
    }
    return 0;
}
