// Where the tests find the sources and the built program.
#pragma once

#include <string>

namespace eomgen::test {
inline std::string source_dir() { return EOMGEN_SOURCE_DIR; }
inline std::string model_path(const std::string& file) { return source_dir() + "/models/" + file; }
inline std::string eomgen_binary() { return EOMGEN_BINARY; }
}  // namespace eomgen::test
