// The bake as a whole: charts, packing, texel samples, lighting on worker threads, dilation.
#include "bake/dilation.hpp"
#include "bake/embree_scene.hpp"
#include "bake/sampling.hpp"
#include "bake/texel_lighting.hpp"
#include "bake/texel_raster.hpp"
#include "texgraph/error.hpp"
#include "texgraph/lightmap_bake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace texgraph::lightmap {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void report(const BakeOptions& options, std::string_view stage, double fraction) {
    if (options.progress) options.progress(stage, fraction);
}

std::vector<Atlas> emptyAtlases(int count, int size) {
    std::vector<Atlas> atlases(static_cast<std::size_t>(count));
    const std::size_t texels = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
    for (Atlas& atlas : atlases) {
        atlas.irradiance = Image(size, size, 3, ColorSpace::Linear, Precision::F32);
        atlas.owner.assign(texels, -1);
        atlas.kind.assign(texels, TexelKind::Empty);
        atlas.dilationRing.assign(texels, -1);
    }
    return atlases;
}

// Lights every sample on `threads` workers that take chunks of samples in turn; the calling thread reports
// progress. Each texel's value depends on the texel alone, so the result is the same for any thread count.
std::vector<TexelEstimate> lightSamples(const std::vector<TexelSample>& samples,
                                        const TexelLighting& lighting, const BakeOptions& options,
                                        BakeStats& stats) {
    std::vector<TexelEstimate> values(samples.size());
    constexpr std::size_t chunk = 256;
    std::atomic<std::size_t> nextChunk{0}, done{0};
    std::mutex failureMutex;
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    std::atomic<std::uint64_t> shadowRays{0}, occlusionRays{0}, pathRays{0};
    auto work = [&] {
        RayCounts counts;
        try {
            for (std::size_t begin; (begin = nextChunk.fetch_add(chunk)) < samples.size();) {
                const std::size_t end = std::min(begin + chunk, samples.size());
                for (std::size_t i = begin; i < end; ++i)
                    values[i] = lighting.irradiance(samples[i], counts);
                done += end - begin;
            }
        } catch (...) {
            const std::lock_guard lock(failureMutex);
            if (!failure) failure = std::current_exception();
            failed = true;
            nextChunk = samples.size(); // the others stop at their next chunk
        }
        shadowRays += counts.shadow;
        occlusionRays += counts.occlusion;
        pathRays += counts.path;
    };
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const unsigned count = options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware;
    std::vector<std::thread> workers;
    for (unsigned i = 0; i < count; ++i)
        workers.emplace_back(work);
    auto joinAll = [&] {
        for (auto& worker : workers)
            worker.join();
    };
    try {
        auto lastReport = Clock::now() - std::chrono::seconds(1);
        while (done.load() < samples.size() && !failed) {
            if (Clock::now() - lastReport >= std::chrono::milliseconds(100)) {
                report(options, "baking",
                       static_cast<double>(done.load()) / static_cast<double>(samples.size()));
                lastReport = Clock::now();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    } catch (...) { // a progress callback that throws stops the workers before the exception leaves
        nextChunk = samples.size();
        joinAll();
        throw;
    }
    joinAll();
    if (failure) std::rethrow_exception(failure);
    report(options, "baking", 1.0);
    stats.shadowRays = shadowRays;
    stats.occlusionRays = occlusionRays;
    stats.pathRays = pathRays;
    return values;
}

// The root mean square of the texels' standard errors over their mean luminance.
double relativeNoise(const std::vector<TexelEstimate>& values) {
    double variance = 0.0, luminanceSum = 0.0;
    for (const TexelEstimate& value : values) {
        variance += value.variance;
        luminanceSum += luminance(value.irradiance);
    }
    if (values.empty() || !(luminanceSum > 0.0)) return 0.0;
    const double n = static_cast<double>(values.size());
    return std::sqrt(variance / n) / (luminanceSum / n);
}

void checkIndirectOptions(const BakeOptions& options) {
    if (options.bounces < 0 || options.bounces > 16)
        throw Error("bounces must be in [0, 16], got " + std::to_string(options.bounces));
    if (options.samples < 1 || options.samples > 65536)
        throw Error("indirect samples must be in [1, 65536], got " + std::to_string(options.samples));
}

} // namespace

ChartingOptions bakeChartingOptions(const BakeOptions& options) {
    ChartingOptions charting = options.charting;
    if (charting.smallChartSide == 0.0 && options.packing.texelsPerUnit > 0.0 &&
        std::isfinite(options.packing.texelsPerUnit))
        charting.smallChartSide = 4.0 / options.packing.texelsPerUnit;
    return charting;
}

BakeResult bake(const Scene& scene, const BakeOptions& options) {
    if (options.threads < 0) throw Error("thread count must not be negative");
    checkIndirectOptions(options);
    BakeResult result;
    const auto chartingStart = Clock::now();
    const ChartingOptions charting = bakeChartingOptions(options);
    std::vector<MeshCharts> charts;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        charts.push_back(buildCharts(scene.meshes[m].geometry, static_cast<int>(m), charting));
        result.stats.skippedTriangles += charts.back().skippedTriangles.size();
        report(options, "charting", static_cast<double>(m + 1) / static_cast<double>(scene.meshes.size()));
    }
    result.packed = packCharts(scene.meshes, std::move(charts), options.packing);
    const int atlasSize = options.packing.atlasSize;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        result.meshes.push_back(
            assignLightmapUvs(scene.meshes[m].geometry, static_cast<int>(m), result.packed, atlasSize));
    result.atlases = emptyAtlases(result.packed.atlasCount, atlasSize);
    const std::vector<TexelSample> samples =
        rasterizeCharts(scene, result.packed, result.atlases, result.stats.fallbackTexels);
    result.stats.coveredTexels = samples.size();
    result.stats.chartingSeconds = secondsSince(chartingStart);

    const auto bakingStart = Clock::now();
    AmbientOcclusion ambient = scene.lights.ambientOcclusion;
    if (options.aoSamples) ambient.samples = *options.aoSamples;
    if (ambient.samples < 0) throw Error("ambient occlusion samples must not be negative");
    const EmbreeDevice device;
    const EmbreeScene rayScene(device, scene);
    const TexelLighting lighting(
        rayScene, scene, scene.lights, ambient,
        {.bounces = options.bounces, .samples = options.samples, .seed = options.seed});
    result.stats.emissiveTriangles = lighting.emissiveTriangles();
    const std::vector<TexelEstimate> values = lightSamples(samples, lighting, options, result.stats);
    result.stats.noise = relativeNoise(values);
    device.check("while tracing");
    for (std::size_t i = 0; i < samples.size(); ++i) {
        Image& image = result.atlases[static_cast<std::size_t>(samples[i].atlas)].irradiance;
        for (int c = 0; c < 3; ++c)
            image.at(samples[i].x, samples[i].y, c) = static_cast<float>(values[i].irradiance[c]);
    }
    result.stats.bakingSeconds = secondsSince(bakingStart);

    const auto dilationStart = Clock::now();
    result.stats.dilatedTexels = dilateCharts(result.packed, result.atlases);
    result.stats.dilationSeconds = secondsSince(dilationStart);
    report(options, "dilating", 1.0);
    return result;
}

} // namespace texgraph::lightmap
