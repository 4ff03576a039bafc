#include "load_report.hpp"

#include <algorithm>
#include <cstdio>

namespace texview {
namespace {

constexpr int kSteadyFrames = 9;

double msBetween(std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
}

} // namespace

void LoadReport::step(std::string name) {
    const auto now = Clock::now();
    steps_.emplace_back(name, msBetween(last_, now));
    if (name == "first frame") toFirstImageMs_ = msBetween(start_, now);
    last_ = now;
}

void LoadReport::steadyFrame(const std::function<void()>& renderFrame) {
    std::vector<double> times;
    for (int i = 0; i < kSteadyFrames; ++i) {
        const auto before = Clock::now();
        renderFrame();
        times.push_back(msBetween(before, Clock::now()));
    }
    std::nth_element(times.begin(), times.begin() + kSteadyFrames / 2, times.end());
    steadyFrameMs_ = times[kSteadyFrames / 2];
}

std::string LoadReport::text(const std::string& scene) const {
    std::string out;
    char line[160];
    for (const auto& [name, ms] : steps_) {
        std::snprintf(line, sizeof line, "texgraph-view: %s: %-12s %8.1f ms\n", scene.c_str(), name.c_str(),
                      ms);
        out += line;
    }
    std::snprintf(
        line, sizeof line,
        "texgraph-view: %s: to the first image %.1f ms (from main); steady frame %.2f ms (median of "
        "%d, wall)\n",
        scene.c_str(), toFirstImageMs_, steadyFrameMs_, kSteadyFrames);
    return out + line;
}

} // namespace texview
