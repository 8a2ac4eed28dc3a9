// Cleaning up when eomgen is stopped by a signal (Ctrl-C, `kill`, a closed
// terminal, a CI timeout): destructors do not run then, so the temporary
// directories of pdflatex, the compiler and gnuplot, and half-written output
// temporaries, would stay behind, and a helper program in its own process group
// (run with a timeout) would keep running.
//
// install_cleanup_on_signal() (called by the command line's main) sets handlers for
// SIGINT, SIGTERM, SIGHUP and SIGQUIT that kill every registered helper's process
// group, remove every registered path (`rm -rf`, started with fork and exec: nothing
// in the handler allocates or takes a lock), and then end the process by the same
// signal (so that the caller sees how it ended). Library users who install no
// handler get the ordinary behaviour.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace eomgen {

void install_cleanup_on_signal();

/// --max-seconds: after `seconds` of wall-clock time, the same clean-up, then the
/// message "eomgen: error: stopped after S s, the limit set by --max-seconds" on
/// stderr and exit status 2 (outputs are written to temporaries renamed into place
/// at the end, so nothing half-written is left).
void stop_after_seconds(double seconds);

/// --max-memory: the address space of eomgen (and of the programs it runs) limited
/// to `bytes` (RLIMIT_AS); an allocation beyond it fails with std::bad_alloc. False
/// when the limit cannot be set.
bool limit_memory(std::size_t bytes);

/// The clean-up of a signal (helpers killed, registered paths removed), now: for
/// the end of a process that cannot unwind (std::terminate after an allocation
/// failed where no exception may leave).
void clean_up_now();

/// While it lives, `path` (a file or a directory tree) is removed if a signal stops
/// eomgen. At most 32 paths at once (more are not registered; the ordinary removal
/// on the normal paths out is unchanged).
class RemoveOnSignal {
public:
    explicit RemoveOnSignal(const std::string& path);
    ~RemoveOnSignal();
    RemoveOnSignal(const RemoveOnSignal&) = delete;
    RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;

private:
    int slot_;
};

/// While it lives, the process group `pgid` is killed if a signal stops eomgen.
class KillOnSignal {
public:
    explicit KillOnSignal(pid_t pgid);
    ~KillOnSignal();
    KillOnSignal(const KillOnSignal&) = delete;
    KillOnSignal& operator=(const KillOnSignal&) = delete;

private:
    int slot_;
};

}  // namespace eomgen
