#include "system/cleanup_on_signal.hpp"

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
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

// Kills the helpers and removes the registered paths (async-signal-safe).
void clean_up() {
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
}

void on_signal(int sig) {
    clean_up();
    std::signal(sig, SIG_DFL);
    ::raise(sig);
}

// --max-seconds: the message is formatted before the timer is set.
char time_limit_message[256];
size_t time_limit_length = 0;

void on_time_limit(int) {
    clean_up();
    const ssize_t ignored = ::write(STDERR_FILENO, time_limit_message, time_limit_length);
    (void)ignored;
    ::_exit(2);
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

void clean_up_now() { clean_up(); }

void stop_after_seconds(double seconds) {
    const int n = std::snprintf(time_limit_message, sizeof time_limit_message,
                                "eomgen: error: stopped after %g s, the limit set by --max-seconds (nothing was "
                                "written)\n",
                                seconds);
    time_limit_length = n > 0 ? std::min(static_cast<size_t>(n), sizeof time_limit_message - 1) : 0;
    struct sigaction a;
    std::memset(&a, 0, sizeof a);
    a.sa_handler = on_time_limit;
    sigemptyset(&a.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&a.sa_mask, sig);
    ::sigaction(SIGALRM, &a, nullptr);
    struct itimerval t;
    std::memset(&t, 0, sizeof t);
    t.it_value.tv_sec = static_cast<time_t>(seconds);
    t.it_value.tv_usec = static_cast<suseconds_t>((seconds - static_cast<double>(t.it_value.tv_sec)) * 1e6);
    if (t.it_value.tv_sec == 0 && t.it_value.tv_usec == 0) t.it_value.tv_usec = 1;
    ::setitimer(ITIMER_REAL, &t, nullptr);
}

bool limit_memory(std::size_t bytes) {
    struct rlimit r;
    if (::getrlimit(RLIMIT_AS, &r) != 0) return false;
    r.rlim_cur = static_cast<rlim_t>(bytes);
    if (r.rlim_max != RLIM_INFINITY && r.rlim_cur > r.rlim_max) r.rlim_cur = r.rlim_max;
    return ::setrlimit(RLIMIT_AS, &r) == 0;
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
