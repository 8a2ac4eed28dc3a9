#include "system/private_directory.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace eomgen {

namespace {

std::string mode_text(mode_t mode) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04o", static_cast<unsigned>(mode & 07777));
    return buf;
}

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw std::runtime_error(path + ": " + why); }

// A directory above the private one: root's or the user's, and writable by no one
// else unless sticky (then only an entry's owner can rename it, and the entry
// below is checked in turn).
void check_ancestor(int fd, const std::string& path) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail(path, std::strerror(errno));
    const uid_t me = ::geteuid();
    if (st.st_uid != 0 && st.st_uid != me)
        fail(path, "a directory above the cache belongs to another user (uid " + std::to_string(st.st_uid) +
                       "), who could swap the cache for a directory of their own; choose a cache directory "
                       "under directories of yours (--cache-dir)");
    if ((st.st_mode & 022) != 0 && (st.st_mode & S_ISVTX) == 0)
        fail(path, "a directory above the cache is writable by others (mode " + mode_text(st.st_mode) +
                       "), who could swap the cache for a directory of their own; choose a cache directory "
                       "under directories only you can write to (--cache-dir)");
}

void check_private(int fd, const std::string& path) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail(path, std::strerror(errno));
    if (!S_ISDIR(st.st_mode)) fail(path, "the cache is not a directory");
    if (st.st_uid != ::geteuid() || (st.st_mode & 077) != 0)
        fail(path, "the cache directory is not private (owner uid " + std::to_string(st.st_uid) + ", mode " +
                       mode_text(st.st_mode) + "; it must be yours with mode 0700: chmod 700 it, or pass --cache-dir)");
}

int open_directory_at(int parent, const std::string& name) {
    return ::openat(parent, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
}

}  // namespace

PrivateDirectory PrivateDirectory::open(const std::string& path, bool create) {
    if (path.empty()) throw std::runtime_error("no cache directory given");
    // Symbolic links in the path as given (a home directory reached through one) are
    // resolved once here; the walk below follows none.
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
    if (ec) fail(path, ec.message());
    std::vector<std::string> parts;
    for (const auto& part : absolute.relative_path())
        if (!part.empty() && part != ".") parts.push_back(part.string());
    int fd = ::open("/", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) fail("/", std::strerror(errno));
    std::string walked;
    for (size_t i = 0; i < parts.size(); ++i) {
        const std::string shown = walked.empty() ? "/" : walked;
        try {
            check_ancestor(fd, shown);
        } catch (...) {
            ::close(fd);
            throw;
        }
        walked += "/" + parts[i];
        int next = open_directory_at(fd, parts[i]);
        if (next < 0 && errno == ENOENT && create) {
            if (::mkdirat(fd, parts[i].c_str(), 0700) != 0 && errno != EEXIST) {
                const std::string why = std::strerror(errno);
                ::close(fd);
                fail(walked, "cannot create directory: " + why);
            }
            next = open_directory_at(fd, parts[i]);
        }
        const int saved = errno;
        ::close(fd);
        if (next < 0)
            fail(walked, saved == ELOOP || saved == ENOTDIR ? "not a directory (a symbolic link or a file)"
                                                            : std::string(std::strerror(saved)));
        fd = next;
    }
    try {
        check_private(fd, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    return PrivateDirectory(fd, path);
}

PrivateDirectory::PrivateDirectory(PrivateDirectory&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)) {
    other.fd_ = -1;
}

PrivateDirectory::~PrivateDirectory() {
    if (fd_ >= 0) ::close(fd_);
}

std::optional<std::string> PrivateDirectory::read(const std::string& name, std::size_t max_bytes) const {
    const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        if (errno == ENOENT || errno == ELOOP) return std::nullopt;
        fail(path_ + "/" + name, std::strerror(errno));
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid()) {
        ::close(fd);
        return std::nullopt;
    }
    std::string bytes;
    char buf[1 << 16];
    for (;;) {
        const ssize_t got = ::read(fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            const std::string why = std::strerror(errno);
            ::close(fd);
            fail(path_ + "/" + name, why);
        }
        if (got == 0) break;
        bytes.append(buf, static_cast<size_t>(got));
        if (bytes.size() > max_bytes) {
            ::close(fd);
            fail(path_ + "/" + name, "larger than " + std::to_string(max_bytes) + " bytes");
        }
    }
    ::close(fd);
    return bytes;
}

void PrivateDirectory::write_new(const std::string& name, const std::string& bytes) const {
    const int fd = ::openat(fd_, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) fail(path_ + "/" + name, std::string("cannot write: ") + std::strerror(errno));
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t put = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (put < 0 && errno == EINTR) continue;
        if (put <= 0) {
            const std::string why = std::strerror(errno);
            ::close(fd);
            fail(path_ + "/" + name, "cannot write: " + why);
        }
        done += static_cast<size_t>(put);
    }
    if (::close(fd) != 0) fail(path_ + "/" + name, std::string("cannot write: ") + std::strerror(errno));
}

bool PrivateDirectory::rename(const std::string& from, const PrivateDirectory& target, const std::string& to) const {
    return ::renameat(fd_, from.c_str(), target.fd_, to.c_str()) == 0;
}

void PrivateDirectory::remove(const std::string& name) const { ::unlinkat(fd_, name.c_str(), 0); }

PrivateDirectory PrivateDirectory::make_subdirectory(const std::string& prefix) const {
    static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    for (int attempt = 0; attempt < 100; ++attempt) {
        unsigned char random[6];
        if (::getentropy(random, sizeof random) != 0) fail(path_, std::string("no randomness: ") + std::strerror(errno));
        std::string name = prefix;
        for (unsigned char r : random) name += letters[r % (sizeof letters - 1)];
        if (::mkdirat(fd_, name.c_str(), 0700) != 0) {
            if (errno == EEXIST) continue;
            fail(path_, std::string("cannot create a directory: ") + std::strerror(errno));
        }
        const int fd = open_directory_at(fd_, name);
        if (fd < 0) fail(path_ + "/" + name, std::strerror(errno));
        try {
            check_private(fd, path_ + "/" + name);
        } catch (...) {
            ::close(fd);
            throw;
        }
        return PrivateDirectory(fd, path_ + "/" + name);
    }
    fail(path_, "cannot create a directory: every name tried is taken");
}

void PrivateDirectory::remove_subdirectory(const std::string& name) const { ::unlinkat(fd_, name.c_str(), AT_REMOVEDIR); }

std::string PrivateDirectory::name() const { return std::filesystem::path(path_).filename().string(); }

}  // namespace eomgen
