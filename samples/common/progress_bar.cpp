#include "progress_bar.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <unistd.h>
#include <utility>

namespace texgraph::program {
namespace {

std::string seconds(double value) {
    char text[32];
    if (value < 10.0)
        std::snprintf(text, sizeof text, "%.1f s", value);
    else if (value < 120.0)
        std::snprintf(text, sizeof text, "%.0f s", value);
    else
        std::snprintf(text, sizeof text, "%.0f min", value / 60.0);
    return text;
}

// ", about 12 s left" while a stage runs, from the time so far at the rate so far (once half a second has
// passed, so that the first moments' guess is not shown); " in 3.4 s" when it is done.
std::string timing(double elapsed, double fraction) {
    if (fraction >= 1.0) return " in " + seconds(elapsed);
    if (fraction <= 0.0 || elapsed < 0.5) return "";
    return ", about " + seconds(elapsed * (1.0 - fraction) / fraction) + " left";
}

} // namespace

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
        stageStart_ = std::chrono::steady_clock::now();
        lastStep_ = -1;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - stageStart_).count();
    if (!terminal_) {
        const int half = static_cast<int>(fraction * 2.0); // 0, 1 or 2: 0 %, 50 %, 100 %
        if (half == lastStep_) return;
        lastStep_ = half;
        std::fprintf(stderr, "%s: %s %3d%%%s\n", program_.c_str(), stage_.c_str(), half * 50,
                     timing(elapsed, half == 2 ? 1.0 : fraction).c_str());
        return;
    }
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent == lastStep_) return;
    lastStep_ = percent;
    constexpr int width = 40;
    const int filled = percent * width / 100;
    // The line is padded so that a shorter estimate overwrites a longer one.
    std::fprintf(stderr, "\r%-9s [%s%s] %3d%%%-24s", stage_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), percent,
                 timing(elapsed, fraction).c_str());
    open_ = percent < 100;
    if (!open_) std::fputc('\n', stderr);
    std::fflush(stderr);
}

} // namespace texgraph::program
