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

std::string LoadReport::stepsLine() const {
    std::string out = "times:";
    char part[96];
    for (std::size_t s = 0; s < steps_.size(); ++s) {
        std::snprintf(part, sizeof part, "%s %s %.0f ms", s ? "," : "", steps_[s].first.c_str(),
                      steps_[s].second);
        out += part;
    }
    return out + " (wall, from the start of main)\n";
}

std::string deviceMemoryLine(const texgraph::DeviceMemoryTally& tally) {
    using texgraph::DeviceMemoryUse;
    const auto mib = [](std::uint64_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); };
    char line[256];
    std::snprintf(line, sizeof line,
                  "device memory: %.2f MiB: textures %.2f MiB, render targets %.2f MiB, meshes %.2f MiB, "
                  "other %.2f MiB (the allocations alive now)\n",
                  mib(tally.total()), mib(tally.bytes(DeviceMemoryUse::Texture)),
                  mib(tally.bytes(DeviceMemoryUse::Target)), mib(tally.bytes(DeviceMemoryUse::Mesh)),
                  mib(tally.bytes(DeviceMemoryUse::Other)));
    return line;
}

} // namespace texview
