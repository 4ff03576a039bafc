#include "progress_bar.hpp"

#include <algorithm>
#include <cstdio>
#include <unistd.h>
#include <utility>

namespace texgraph::program {

ProgressBar::ProgressBar(std::string program)
    : program_(std::move(program)), terminal_(isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    if (open_) std::fputc('\n', stderr);
}

void ProgressBar::update(std::string_view stage, double fraction) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (stage != stage_) {
        if (open_) std::fputc('\n', stderr);
        open_ = false;
        stage_ = stage;
        lastStep_ = -1;
    }
    if (!terminal_) {
        const int half = static_cast<int>(fraction * 2.0); // 0, 1 or 2: 0 %, 50 %, 100 %
        if (half == lastStep_) return;
        lastStep_ = half;
        std::fprintf(stderr, "%s: %s %3d%%\n", program_.c_str(), stage_.c_str(), half * 50);
        return;
    }
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent == lastStep_) return;
    lastStep_ = percent;
    constexpr int width = 40;
    const int filled = percent * width / 100;
    std::fprintf(stderr, "\r%-9s [%s%s] %3d%%", stage_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), percent);
    open_ = percent < 100;
    if (!open_) std::fputc('\n', stderr);
    std::fflush(stderr);
}

} // namespace texgraph::program
