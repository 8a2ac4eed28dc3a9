// A directory of code that eomgen loads and runs (the cache of compiled dynamics,
// a build directory), opened once and then used through its descriptor only.
//
// Checking a directory by its path and then using the path again leaves a gap in
// which anyone who can rename an entry of a directory above it can swap in a
// directory of their own (time of check to time of use, CWE-367). Here the path is
// walked from / one component at a time with openat(O_DIRECTORY | O_NOFOLLOW), each
// descriptor checked with fstat as it is opened: every directory above must belong
// to root or the user and be writable by no one else (or be sticky, as /tmp is,
// where only an entry's owner may rename it), and the directory itself must belong to
// the user with no permission for anyone else (0700). Files are then reached with
// openat from the checked descriptor, whatever happens to the path afterwards.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace eomgen {

class PrivateDirectory {
public:
    /// Opens `path` as above, creating what is missing with mode 0700 when `create`.
    /// Throws std::runtime_error naming the directory and the reason.
    static PrivateDirectory open(const std::string& path, bool create);

    PrivateDirectory(PrivateDirectory&& other) noexcept;
    PrivateDirectory& operator=(PrivateDirectory&&) = delete;
    PrivateDirectory(const PrivateDirectory&) = delete;
    PrivateDirectory& operator=(const PrivateDirectory&) = delete;
    ~PrivateDirectory();

    /// The path it was opened by (for messages and for programs given paths).
    const std::string& path() const { return path_; }
    int descriptor() const { return fd_; }

    /// The contents of the regular file `name` (not a symbolic link) owned by the
    /// user, or none where there is no such file. Throws std::runtime_error when it
    /// is larger than `max_bytes` or cannot be read.
    std::optional<std::string> read(const std::string& name, std::size_t max_bytes) const;
    /// Writes `bytes` to a new file `name` (mode 0600; an existing one is an error).
    void write_new(const std::string& name, const std::string& bytes) const;
    /// Renames the entry `from` of this directory to `to` in `target`; false with errno set on failure.
    bool rename(const std::string& from, const PrivateDirectory& target, const std::string& to) const;
    /// Removes the file `name` (nothing when it is not there).
    void remove(const std::string& name) const;

    /// A new directory in this one, named `prefix` and six random characters, 0700.
    PrivateDirectory make_subdirectory(const std::string& prefix) const;
    /// Removes the empty subdirectory `name`.
    void remove_subdirectory(const std::string& name) const;
    /// The name of this directory in its parent (the last component of path()).
    std::string name() const;

private:
    PrivateDirectory(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
    int fd_ = -1;
    std::string path_;
};

}  // namespace eomgen
