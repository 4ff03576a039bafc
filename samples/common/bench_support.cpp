#include "bench_support.hpp"

#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texgraph::program {
namespace {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

} // namespace

void addBenchOptions(CLI::App& app, BenchOptions& options) {
    app.add_option("--frames", options.frames, "Timed frames per measurement (after five warm-up frames)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    app.add_option("--json", options.json, "Also write the ledger as JSON to this file");
    addEngineFlags(app, options.engine);
}

void addRenderSizeOptions(CLI::App& app, RenderSizes& sizes, const std::string& errorRender) {
    app.add_option("--size", sizes.size, "Timed render size WxH")->capture_default_str()->check(sizeCheck());
    app.add_option("--error-size", sizes.errorSize, errorRender + ", WxH")
        ->capture_default_str()
        ->check(sizeCheck());
}

FrameTimes timeFrames(const Context& context, std::uint32_t maxScopes, int frames,
                      const std::function<void(GpuTimer&)>& render) {
    if (frames < 1) throw Error("timeFrames: at least one timed frame is needed");
    GpuTimer timer(context, maxScopes);
    FrameTimes times;
    for (int i = 0; i < kWarmupFrames + frames; ++i) {
        const WallClock clock;
        render(timer);
        double total = 0.0;
        for (const auto& scope : timer.results())
            total += scope.milliseconds;
        const double wall = clock.elapsedMs();
        if (i >= kWarmupFrames) {
            times.frameMs.push_back(total);
            times.wallMs.push_back(wall);
        }
    }
    times.medianMs = median(times.frameMs);
    times.wallMedianMs = median(times.wallMs);
    return times;
}

FrameTimes timeWallClock(int runs, const std::function<void()>& run) {
    if (runs < 1) throw Error("timeWallClock: at least one timed run is needed");
    FrameTimes times;
    for (int i = 0; i <= runs; ++i) {
        const WallClock clock;
        run();
        if (i > 0) times.frameMs.push_back(clock.elapsedMs());
    }
    times.medianMs = median(times.frameMs);
    times.wallMs = times.frameMs;
    times.wallMedianMs = times.medianMs;
    return times;
}

ErrorStats compareImages(const Image& actual, const Image& expected, int channels,
                         std::span<const std::uint8_t> mask, double scale) {
    if (actual.width != expected.width || actual.height != expected.height)
        throw Error("compareImages: the images differ in size");
    if (channels < 1 || channels > actual.channels || channels > expected.channels)
        throw Error("compareImages: the images have fewer than " + std::to_string(channels) + " channels");
    const std::size_t pixels =
        static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
    if (!mask.empty() && mask.size() != pixels)
        throw Error("compareImages: the mask is not one byte per pixel");
    ErrorStats stats;
    double sum = 0.0, sumSquares = 0.0;
    for (std::size_t p = 0; p < pixels; ++p) {
        if (!mask.empty() && mask[p] == 0) continue;
        ++stats.compared;
        for (int c = 0; c < channels; ++c) {
            const double a =
                actual.pixels[p * static_cast<std::size_t>(actual.channels) + static_cast<std::size_t>(c)];
            const double e =
                expected
                    .pixels[p * static_cast<std::size_t>(expected.channels) + static_cast<std::size_t>(c)];
            const double d = std::abs(a - e) * scale * 255.0;
            stats.max255 = std::max(stats.max255, std::isfinite(d) ? d : HUGE_VAL);
            sum += d;
            sumSquares += d * d;
        }
    }
    const double count = static_cast<double>(stats.compared) * channels;
    if (count > 0) {
        stats.mean255 = sum / count;
        stats.rms255 = std::sqrt(sumSquares / count);
    }
    return stats;
}

std::vector<std::filesystem::path> sharedModels() {
    std::vector<std::filesystem::path> files;
    const std::filesystem::path root = "../shared/assets/models";
    if (!std::filesystem::exists(root)) return files;
    for (const auto& entry : std::filesystem::directory_iterator(root)) {
        const auto file = entry.path() / "glTF" / (entry.path().filename().string() + ".gltf");
        if (std::filesystem::exists(file)) files.push_back(file);
    }
    std::sort(files.begin(), files.end());
    return files;
}

Image boxDownsample(const Image& image, int factor) {
    Image small(image.width / factor, image.height / factor, image.channels, image.colorSpace,
                Precision::F32);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x)
            for (int c = 0; c < image.channels; ++c) {
                double sum = 0.0;
                for (int j = 0; j < factor; ++j)
                    for (int i = 0; i < factor; ++i)
                        sum += image.at(x * factor + i, y * factor + j, c);
                small.at(x, y, c) = static_cast<float>(sum / (factor * factor));
            }
    return small;
}

nlohmann::json ledgerEntry(const std::string& technique, const std::string& form,
                           const std::optional<std::string>& intermediate, std::size_t passes,
                           const FrameTimes& times, const ErrorStats& error) {
    return {{"technique", technique},
            {"form", form},
            {"intermediate", intermediate ? nlohmann::json(*intermediate) : nlohmann::json(nullptr)},
            {"passes", passes},
            {"median_ms", times.medianMs},
            {"frame_ms", times.frameMs},
            {"wall_median_ms", times.wallMedianMs},
            {"wall_ms", times.wallMs},
            {"max_error_255", error.max255},
            {"mean_error_255", error.mean255},
            {"rms_error_255", error.rms255}};
}

void writeLedger(const std::string& path, const nlohmann::json& document) {
    const std::string text = document.dump(2) + "\n";
    writeFileAtomically(path, std::as_bytes(std::span(text)));
}

void writeLedger(const BenchOptions& bench, const Context& context, const RenderSizes& sizes,
                 nlohmann::json document) {
    if (bench.json.empty()) return;
    document["device"] = context.capabilities().deviceName;
    document["size"] = sizes.size;
    document["error_size"] = sizes.errorSize;
    document["frames"] = bench.frames;
    writeLedger(bench.json, document);
    std::printf("wrote %s\n", bench.json.c_str());
}

} // namespace texgraph::program
