// Shared by the libFuzzer harnesses (tests/fuzz/*_fuzz.cpp): runs a parser on the
// fuzzer's bytes and lets through only what the CLI turns into exit status 2
// (src/cli/main.cpp): a ModelError, or another std::exception. Anything else (a
// crash, a sanitizer report, an exception of another type, a hang) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "model/model.hpp"

namespace eomgen::fuzz {

template <class F>
int run_refusing_gracefully(const uint8_t* data, size_t size, F&& parse) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        parse(text);
    } catch (const ModelError&) {
        // the documented refusal: FILE:LINE:COL: error: ...
    } catch (const std::exception&) {
        // still exit 2 from the CLI ("eomgen: error: ...")
    }
    return 0;
}

}  // namespace eomgen::fuzz
