// Reading an input file (a model, an expected-result file, measured data) whole,
// with a bound: a device (/dev/zero, /dev/urandom: they never end) is refused before
// it is read, and a file or pipe larger than its limit at the limit, instead of being
// read until memory runs out. Pipes and process substitution
// (`<(xacro robot.urdf.xacro)`) are read as files are.
#pragma once

#include <cstddef>
#include <string>

namespace eomgen {

/// The limits, in bytes (docs/model-format.md, docs/cli.md).
constexpr std::size_t kMaxModelFileBytes = std::size_t(64) << 20;     // YAML and URDF models: 64 MiB
constexpr std::size_t kMaxExpectedFileBytes = std::size_t(16) << 20;  // check's expected results: 16 MiB
constexpr std::size_t kMaxDataFileBytes = std::size_t(1) << 30;       // identify's measurements: 1 GiB

/// The contents of `path` (`what`: "model file", ...). Throws ModelError at the
/// file (line 0) when it cannot be opened or read, is a device, or holds more than
/// `max_bytes`.
std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what);

}  // namespace eomgen
