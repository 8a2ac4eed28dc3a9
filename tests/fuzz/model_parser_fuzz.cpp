// libFuzzer harness: bytes as a YAML model file (parse_model, src/model/model.hpp).
// Build and run: tests/fuzz/run_fuzzers.sh.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return eomgen::fuzz::run_refusing_gracefully(
        data, size, [](const std::string& text) { eomgen::parse_model(text, "fuzz.yaml"); });
}
