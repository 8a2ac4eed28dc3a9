#include "cli/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace eomgen {

void write_outputs(const std::vector<PendingOutput>& outputs) {
    // Stage every file first; rename only when all were written.
    std::vector<std::pair<std::string, std::string>> staged;  // temp, final
    auto cleanup = [&] {
        for (const auto& s : staged) std::remove(s.first.c_str());
    };
    for (const auto& o : outputs) {
        if (o.path == "-") continue;
        const std::string temp = o.path + ".tmp-eomgen-" + std::to_string(::getpid());
        std::ofstream f(temp, std::ios::binary | std::ios::trunc);
        if (!f) {
            cleanup();
            throw std::runtime_error(o.path + ": cannot write: " + std::strerror(errno));
        }
        f << o.content;
        f.close();
        if (!f) {
            std::remove(temp.c_str());
            cleanup();
            throw std::runtime_error(o.path + ": write failed");
        }
        staged.emplace_back(temp, o.path);
    }
    for (const auto& [temp, path] : staged)
        if (std::rename(temp.c_str(), path.c_str()) != 0) {
            const std::string why = std::strerror(errno);
            cleanup();
            throw std::runtime_error(path + ": cannot replace: " + why);
        }
    for (const auto& o : outputs)
        if (o.path == "-") std::cout << o.content << std::flush;
}

}  // namespace eomgen
