#include "cli/output_file.hpp"

#include "system/cleanup_on_signal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace eomgen {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
    throw std::runtime_error(path + ": " + what + ": " + std::strerror(error));
}

// Writes all of `content` to `fd`; false (errno set) when it could not.
bool write_all(int fd, const std::string& content) {
    const char* p = content.data();
    size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        left -= static_cast<size_t>(n);
    }
    return true;
}

// The same file: the same device and inode when both exist, else the same absolute,
// normalised path (two spellings of a file yet to be written).
bool same_file(const std::string& a, const std::string& b) {
    struct stat sa{}, sb{};
    if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    std::error_code ea, eb;
    const fs::path pa = fs::weakly_canonical(fs::absolute(a), ea), pb = fs::weakly_canonical(fs::absolute(b), eb);
    return !ea && !eb && pa == pb;
}

// A target that exists and is not a regular file (a device, a FIFO): written directly.
bool written_in_place(const std::string& path) {
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) return false;
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory");
    return !S_ISREG(st.st_mode);
}

// A new file beside `path`, created exclusively (O_EXCL, mode 0600: no planted
// link or file is followed or reused); its name is returned, the file is open on `fd`.
std::string create_temporary(const std::string& path, int& fd) {
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string name = (dir / ("." + target.filename().string() + ".tmp-eomgen-XXXXXX")).string();
    fd = ::mkstemp(name.data());
    if (fd < 0) fail(path, "cannot write", errno);
    return name;
}

}  // namespace

void check_output_targets(const std::vector<std::string>& paths, const std::vector<std::string>& inputs) {
    // Nothing is written when two outputs, or an output and an input, are one file.
    for (size_t i = 0; i < paths.size(); ++i) {
        if (paths[i] == "-" || paths[i].empty()) continue;
        for (size_t j = i + 1; j < paths.size(); ++j)
            if (paths[j] != "-" && !paths[j].empty() && same_file(paths[i], paths[j]))
                throw std::runtime_error(paths[i] + ": given for two outputs" +
                                         (paths[i] == paths[j] ? "" : " (as '" + paths[j] + "')") + "; nothing written");
        for (const auto& in : inputs)
            if (!in.empty() && same_file(paths[i], in))
                throw std::runtime_error(paths[i] + ": is the input model" + (paths[i] == in ? "" : " '" + in + "'") +
                                         "; it is not overwritten (nothing written)");
        struct stat st{};
        if (::stat(paths[i].c_str(), &st) == 0) {
            if (S_ISDIR(st.st_mode)) throw std::runtime_error(paths[i] + ": is a directory; nothing written");
            if (!S_ISREG(st.st_mode)) continue;  // a device or FIFO, written in place
        }
        const fs::path target(paths[i]);
        const std::string dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");
        if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
            throw std::runtime_error(paths[i] + ": no such directory '" + dir + "'; nothing written");
        if (::access(dir.c_str(), W_OK) != 0)
            throw std::runtime_error(paths[i] + ": cannot write in directory '" + dir + "'; nothing written");
    }
}

void write_outputs(const std::vector<PendingOutput>& outputs, const std::vector<std::string>& inputs) {
    std::vector<std::string> paths;
    for (const auto& o : outputs) paths.push_back(o.path);
    check_output_targets(paths, inputs);
    // Stage every regular file first; rename only when all were written.
    std::vector<std::pair<std::string, std::string>> staged;  // temp, final
    std::vector<std::unique_ptr<RemoveOnSignal>> remove_on_signal;  // the temporaries, if stopped by a signal
    std::vector<const PendingOutput*> in_place;
    auto cleanup = [&] {
        for (const auto& s : staged) std::remove(s.first.c_str());
    };
    for (const auto& o : outputs) {
        if (o.path == "-") continue;
        try {
            if (written_in_place(o.path)) {
                in_place.push_back(&o);
                continue;
            }
        } catch (...) {
            cleanup();
            throw;
        }
        int fd = -1;
        std::string temp;
        try {
            temp = create_temporary(o.path, fd);
        } catch (...) {
            cleanup();
            throw;
        }
        staged.emplace_back(temp, o.path);
        remove_on_signal.push_back(std::make_unique<RemoveOnSignal>(temp));
        const mode_t mask = ::umask(0);
        ::umask(mask);
        const bool ok = write_all(fd, o.content) && ::fchmod(fd, 0666 & ~mask) == 0;
        const int error = errno;
        if (::close(fd) != 0 || !ok) {
            cleanup();
            fail(o.path, "write failed", ok ? errno : error);
        }
    }
    for (const auto& [temp, path] : staged)
        if (std::rename(temp.c_str(), path.c_str()) != 0) {
            const int error = errno;
            cleanup();
            fail(path, "cannot replace", error);
        }
    for (const PendingOutput* o : in_place) {
        const int fd = ::open(o->path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0) fail(o->path, "cannot write", errno);
        const bool ok = write_all(fd, o->content);
        const int error = errno;
        if (::close(fd) != 0 || !ok) fail(o->path, "write failed", ok ? errno : error);
    }
    for (const auto& o : outputs)
        if (o.path == "-") std::cout << o.content;
    check_stdout();
}

void check_stdout() {
    errno = 0;
    std::cout.flush();
    if (!std::cout) {
        const int error = errno;
        throw std::runtime_error(std::string("stdout: write failed") +
                                 (error ? std::string(": ") + std::strerror(error) : std::string()));
    }
}

}  // namespace eomgen
