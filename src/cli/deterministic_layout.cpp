#include "cli/deterministic_layout.hpp"

#include <sys/personality.h>
#include <unistd.h>

#include <cstdlib>

namespace eomgen {

void ensure_deterministic_layout(char** argv) {
    const int persona = personality(0xffffffff);
    if (persona == -1 || (persona & ADDR_NO_RANDOMIZE)) return;
    if (std::getenv("EOMGEN_LAYOUT_FIXED")) return;  // tried once already
    if (personality(static_cast<unsigned long>(persona) | ADDR_NO_RANDOMIZE) == -1) return;
    setenv("EOMGEN_LAYOUT_FIXED", "1", 1);
    execv("/proc/self/exe", argv);
    // execv failed: carry on with the layout we have.
}

}  // namespace eomgen
