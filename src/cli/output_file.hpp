// Writing artefacts all-or-nothing: every output is rendered in memory first and
// each file is replaced atomically (written beside it, then renamed), so bad input
// or a failure never leaves a file half-written or clobbered. "-" is stdout.
#pragma once

#include <string>
#include <vector>

namespace eomgen {

struct PendingOutput {
    std::string path;
    std::string content;
};

/// Writes every output; throws std::runtime_error naming the file on failure
/// (files already renamed into place stay, the failing one is untouched).
void write_outputs(const std::vector<PendingOutput>& outputs);

}  // namespace eomgen
