#include "simulation/cleanup_on_signal.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

namespace eomgen {

namespace {

constexpr int kSlots = 32;
constexpr size_t kPathMax = 4096;

// A slot is claimed (compare-and-swap 0 -> 1), filled, then published (2); the
// handler reads only published slots. Lock-free atomics of int are async-signal-safe.
struct PathSlot {
    std::atomic<int> state{0};
    char path[kPathMax];
};
PathSlot paths[kSlots];
std::atomic<pid_t> groups[kSlots];

void on_signal(int sig) {
    for (auto& g : groups) {
        const pid_t p = g.load();
        if (p <= 0) continue;
        ::kill(-p, SIGKILL);
        int status = 0;  // reaped, so that no zombie outlives eomgen
        while (::waitpid(p, &status, 0) < 0 && errno == EINTR) {
        }
    }
    for (auto& s : paths) {
        if (s.state.load() != 2) continue;
        const pid_t child = ::fork();
        if (child == 0) {
            ::execl("/bin/rm", "rm", "-rf", "--", s.path, static_cast<char*>(nullptr));
            ::_exit(127);
        }
        if (child > 0) {
            int status = 0;
            while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
            }
        }
    }
    std::signal(sig, SIG_DFL);
    ::raise(sig);
}

}  // namespace

void install_cleanup_on_signal() {
    struct sigaction a;
    std::memset(&a, 0, sizeof a);
    a.sa_handler = on_signal;
    sigemptyset(&a.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&a.sa_mask, sig);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
        struct sigaction old;
        // A signal ignored by the caller (nohup, a shell's background job) stays ignored.
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &a, nullptr);
    }
}

RemoveOnSignal::RemoveOnSignal(const std::string& path) : slot_(-1) {
    if (path.empty() || path.size() >= kPathMax) return;
    for (int i = 0; i < kSlots; ++i) {
        int free = 0;
        if (paths[i].state.compare_exchange_strong(free, 1)) {
            std::memcpy(paths[i].path, path.c_str(), path.size() + 1);
            paths[i].state.store(2);
            slot_ = i;
            return;
        }
    }
}

RemoveOnSignal::~RemoveOnSignal() {
    if (slot_ >= 0) paths[slot_].state.store(0);
}

KillOnSignal::KillOnSignal(pid_t pgid) : slot_(-1) {
    for (int i = 0; i < kSlots && pgid > 0; ++i) {
        pid_t free = 0;
        if (groups[i].compare_exchange_strong(free, pgid)) {
            slot_ = i;
            return;
        }
    }
}

KillOnSignal::~KillOnSignal() {
    if (slot_ >= 0) groups[slot_].store(0);
}

}  // namespace eomgen
