// Running the eomgen program (or any shell command) from a test: exit status and
// the captured standard output (and standard error, merged, when asked).
#pragma once

#include <string>

namespace eomgen::test {

struct CommandResult {
    int status = -1;  // the exit status, -1 when the command did not exit normally
    std::string output;
};

/// Runs `command` with /bin/sh; `merge_stderr` appends 2>&1.
CommandResult run_command(const std::string& command, bool merge_stderr = true);

/// A fresh empty directory under the system's temporary directory, removed with its
/// contents when the test process exits (kept when EOMGEN_KEEP_TEST_DIRS is set).
std::string make_temp_dir(const std::string& prefix);

}  // namespace eomgen::test
