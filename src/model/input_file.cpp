#include "model/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "model/model.hpp"

namespace eomgen {

namespace {

std::string size_text(std::size_t bytes) {
    return bytes % (std::size_t(1) << 30) == 0 ? std::to_string(bytes >> 30) + " GiB"
                                               : std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw ModelError(SourceLocation{path, 0, 0}, "cannot open the " + what + ": " + std::strerror(errno));
    // A device (/dev/zero, /dev/urandom, a terminal) is no file to read whole.
    struct stat st {};
    if (::fstat(::fileno(f.get()), &st) == 0 && (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)))
        throw ModelError(SourceLocation{path, 0, 0}, "the " + what + " is a device, not a file");
    std::string text;
    char buf[1 << 16];
    for (;;) {
        const std::size_t got = std::fread(buf, 1, sizeof buf, f.get());
        text.append(buf, got);
        if (text.size() > max_bytes)
            throw ModelError(SourceLocation{path, 0, 0}, "the " + what + " is larger than " + size_text(max_bytes) + ", its limit");
        if (got < sizeof buf) break;
    }
    if (std::ferror(f.get())) throw ModelError(SourceLocation{path, 0, 0}, "cannot read the " + what + ": " + std::strerror(errno));
    return text;
}

}  // namespace eomgen
