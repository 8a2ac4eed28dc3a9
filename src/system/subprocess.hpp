// Running a helper program (the C++ compiler, gnuplot) without a shell: no quoting
// pitfalls with paths, and the program's output captured in a log file.
#pragma once

#include <string>
#include <vector>

namespace eomgen {

struct RunOptions {
    std::string working_dir;  ///< "" = the current directory
    int timeout_seconds = 0;  ///< 0 = none; else the program (its process group) is killed then
    /// "NAME=VALUE" entries set (or replaced) in the program's environment, which is
    /// otherwise eomgen's own.
    std::vector<std::string> environment;
};

/// run_program's result when the program was killed at RunOptions::timeout_seconds.
constexpr int kTimedOut = -2;

/// Runs argv[0] (looked up in PATH) in a process group of its own (killed if a
/// signal stops eomgen, cleanup_on_signal.hpp) with stdin from /dev/null and stdout
/// and stderr sent to `log`; returns its exit status, -1 when it could not be started or did
/// not exit normally, kTimedOut when it ran out of time.
int run_program(const std::vector<std::string>& argv, const std::string& log, const RunOptions& options = {});

/// The first `max_bytes` of a file's contents ("" when unreadable).
std::string read_file_text(const std::string& path, size_t max_bytes = static_cast<size_t>(-1));

/// A fresh private directory under $TMPDIR (or /tmp); throws std::runtime_error.
std::string make_private_temp_dir(const std::string& prefix);

/// Removes `dir` and the files named in it (not recursive).
void remove_dir_files(const std::string& dir, const std::vector<std::string>& files);

}  // namespace eomgen
