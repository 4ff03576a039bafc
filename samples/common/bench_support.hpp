// What the benchmark programs share, so that their ledgers have one shape: a frame's GPU time as the median
// of timed frames after a warm-up (the first frame compiles shaders and uploads textures), error statistics
// against a reference image, one ledger entry per setting, and the atomic write of the document.
#pragma once

#include "program.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/image.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace texgraph {
class Context;
}

namespace texgraph::program {

// What every benchmark program takes besides its own knobs: --frames, --json and the engine options.
struct BenchOptions {
    int frames = 20;
    std::string json; // empty: no ledger file
    EngineFlags engine;
};
void addBenchOptions(CLI::App& app, BenchOptions& options);

// The timed render's size and the (smaller) render measured for error: --size and --error-size, WxH.
struct RenderSizes {
    std::string size = "512x512";
    std::string errorSize = "256x256";
};
// `errorRender` says what the error render is compared with, for --help.
void addRenderSizeOptions(CLI::App& app, RenderSizes& sizes, const std::string& errorRender);

struct FrameTimes {
    double medianMs = 0.0;
    std::vector<double> frameMs; // every timed frame, in order
    // The same frames on the host's clock, from submission to the results read back: what a program waits
    // for, the GPU time plus recording, submission and synchronization.
    double wallMedianMs = 0.0;
    std::vector<double> wallMs;
};

// Calls `render` kWarmupFrames + frames times with a timer of `maxScopes` scopes; a frame's time is the sum
// of its scopes. The warm-up frames are not counted: the first compiles and uploads, and on lavapipe the
// next few after a large render are still slower (its worker threads ramp up again).
inline constexpr int kWarmupFrames = 5;
FrameTimes timeFrames(const Context& context, std::uint32_t maxScopes, int frames,
                      const std::function<void(GpuTimer&)>& render);

// The same for work timed on the host (wall clock around `run`; both clocks are the host's).
FrameTimes timeWallClock(int runs, const std::function<void()>& run);

struct ErrorStats {
    double max255 = 0.0, mean255 = 0.0, rms255 = 0.0; // in 1/255 of the value range
    std::size_t compared = 0;                         // pixels compared
};

// Compares the first `channels` channels of equally sized images, pixel by pixel, where `mask` (one byte
// per pixel, row-major) is non-zero, or everywhere without one. Values are multiplied by `scale` first (an
// exposure, for values that are not in [0, 1]).
ErrorStats compareImages(const Image& actual, const Image& expected, int channels,
                         std::span<const std::uint8_t> mask = {}, double scale = 1.0);

// Every model of ../shared/assets/models (the glTF sample models, relative to the repository's folder, where
// benchmarks run from) as <name>/glTF/<name>.gltf, sorted; none where the folder is absent.
std::vector<std::filesystem::path> sharedModels();

// The mean of each factor x factor block: a render at `factor` times the size, averaged down, is the
// supersampled reference of settings that have no closed-form one.
Image boxDownsample(const Image& image, int factor);

// One ledger entry: what was measured and its time and error. `intermediate` is null where the plan has
// none; callers add the knob's own keys.
nlohmann::json ledgerEntry(const std::string& technique, const std::string& form,
                           const std::optional<std::string>& intermediate, std::size_t passes,
                           const FrameTimes& times, const ErrorStats& error);

// Writes `document` (indented JSON) to `path` atomically.
void writeLedger(const std::string& path, const nlohmann::json& document);
// With --json: the ledger of a benchmark that renders at `sizes`, the device, sizes and frame count first,
// then `document`'s keys; says where it wrote.
void writeLedger(const BenchOptions& bench, const Context& context, const RenderSizes& sizes,
                 nlohmann::json document);

} // namespace texgraph::program
