// A progress bar on stderr for long simulations: drawn only when stderr is a
// terminal (isatty) and only once the run has taken more than a second, redrawn
// at most ten times a second, erased when done.
#pragma once

#include <chrono>
#include <string>

namespace eomgen {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    ~ProgressBar();
    /// `fraction` of the work done, in [0, 1].
    void update(double fraction);
    void finish();

private:
    std::string label_;
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace eomgen
