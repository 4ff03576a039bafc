// --report: how long each step of getting the first image took, measured from the start of main, and the
// steady frame after it (the median of several, each waited for).
#pragma once

#include "texgraph/gpu/gpu_memory.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace texview {

class LoadReport {
public:
    // Ends the step running now, naming it.
    void step(std::string name);
    // Times `renderFrame` (which waits for its frame) a few times, after the steps.
    void steadyFrame(const std::function<void()>& renderFrame);
    // One line per step, the time to the first image (every step up to and including "first frame"), and
    // the steady frame.
    std::string text(const std::string& scene) const;
    // The steps so far on one line, for --explain: "times: load 812 ms, environment 3 ms, ...".
    std::string stepsLine() const;

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_ = Clock::now(), last_ = start_;
    std::vector<std::pair<std::string, double>> steps_; // name, milliseconds
    double toFirstImageMs_ = 0, steadyFrameMs_ = 0;
};

// The device memory the engine's resources hold now, by use, on one line, for --explain: "device memory:
// 12.3 MiB: textures 8.0 MiB, render targets 4.1 MiB, meshes 0.2 MiB, other 0.0 MiB".
std::string deviceMemoryLine(const texgraph::DeviceMemoryTally& tally);

} // namespace texview
