// libFuzzer harness: bytes as a URDF file (parse_urdf, src/model/urdf_import.hpp).
// Build and run: tests/fuzz/run_fuzzers.sh.
#include "fuzz_support.hpp"
#include "model/urdf_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return eomgen::fuzz::run_refusing_gracefully(
        data, size, [](const std::string& text) { eomgen::parse_urdf(text, "fuzz.urdf"); });
}
