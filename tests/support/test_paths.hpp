// Where the tests find the sources and the built program.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace eomgen::test {
inline std::string source_dir() { return EOMGEN_SOURCE_DIR; }
inline std::string model_path(const std::string& file) { return source_dir() + "/models/" + file; }
inline std::string eomgen_binary() { return EOMGEN_BINARY; }
/// The whole content of a file ("" when it cannot be read).
inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace eomgen::test
