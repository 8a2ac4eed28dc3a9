// Writing artefacts all-or-nothing: every output is rendered in memory first and
// each file is replaced atomically (written to a fresh private temporary beside it,
// created exclusively, then renamed), so bad input or a failure never leaves a file
// half-written or clobbered. "-" is stdout. A target that exists and is not a
// regular file (/dev/null, a FIFO) is written directly: renaming over it would
// replace the device node.
#pragma once

#include <string>
#include <vector>

namespace eomgen {

struct PendingOutput {
    std::string path;
    std::string content;
};

/// Writes every output; throws std::runtime_error naming the file on failure
/// (files already renamed into place stay, the failing one is untouched). Before
/// anything is written, refuses a file given for two outputs and an output that is
/// one of `inputs` (the model: the same file by device and inode, or by path).
void write_outputs(const std::vector<PendingOutput>& outputs, const std::vector<std::string>& inputs = {});

/// What write_outputs refuses, checked before the work that makes the outputs (a
/// derivation can take seconds): a file given for two outputs, an output that is one
/// of `inputs`, a directory, and a file whose directory does not exist or cannot be
/// written. Throws std::runtime_error naming the file; "-" and empty paths are skipped.
void check_output_targets(const std::vector<std::string>& paths, const std::vector<std::string>& inputs = {});

/// Flushes stdout; throws std::runtime_error when what was written to it was lost
/// (a full device, a closed stdout), so that the command does not exit with 0.
void check_stdout();

}  // namespace eomgen
