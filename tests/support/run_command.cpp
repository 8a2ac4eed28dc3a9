#include "support/run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace eomgen::test {

CommandResult run_command(const std::string& command, bool merge_stderr) {
    CommandResult r;
    FILE* pipe = ::popen((command + (merge_stderr ? " 2>&1" : "")).c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run: " + command);
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = ::pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

namespace {

// The directories make_temp_dir made, removed when the test process exits
// normally (unless EOMGEN_KEEP_TEST_DIRS is set, to look at a failure's files).
class TempDirs {
public:
    ~TempDirs() {
        if (std::getenv("EOMGEN_KEEP_TEST_DIRS")) return;
        std::error_code ignored;
        for (const std::string& d : dirs_) std::filesystem::remove_all(d, ignored);
    }
    void add(const std::string& d) {
        const std::lock_guard<std::mutex> lock(mutex_);
        dirs_.push_back(d);
    }

private:
    std::mutex mutex_;
    std::vector<std::string> dirs_;
};

TempDirs& temp_dirs() {
    static TempDirs dirs;
    return dirs;
}

}  // namespace

std::string make_temp_dir(const std::string& prefix) {
    TempDirs& dirs = temp_dirs();  // constructed first, so destroyed after any static user of the directory
    std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
    dirs.add(tmpl);
    return tmpl;
}

}  // namespace eomgen::test
