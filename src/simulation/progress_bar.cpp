#include "simulation/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace eomgen {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 1.0) return;
    if (drawn_ && std::chrono::duration<double>(now - last_draw_).count() < 0.1 && fraction < 1) return;
    fraction = std::clamp(fraction, 0.0, 1.0);
    constexpr int width = 40;
    const int filled = static_cast<int>(fraction * width);
    const double remaining = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%s%s] %3d%%  %.0f s left ", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), static_cast<int>(fraction * 100), remaining);
    std::fflush(stderr);
    drawn_ = true;
    last_draw_ = now;
}

void ProgressBar::finish() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size()) + 70, "");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace eomgen
