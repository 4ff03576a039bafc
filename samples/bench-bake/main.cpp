// texgraph-bench-bake: the speed/accuracy trade of baking, measured in one run. The Cornell box (an
// emissive square, coloured walls: most of its light has bounced) is baked at the default setting with the
// bounce count changed, and at 8 bounces with the samples per texel or the texels per unit changed. Each
// bake's light map is read at fixed surface points (bilinear, through uv1) and compared with a path-traced
// reference there (many cosine-sampled paths, emission picked up only where they hit it,
// --reference-bounces bounces: the converged light, not the bake's own truncation), in 1/255 of the
// reference's brightest irradiance. Time is the bake's wall clock on this machine's CPU. --json writes the
// ledger.
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_reference.hpp"

#include <cstdio>
#include <iostream>
#include <random>
#include <thread>

using namespace texgraph;
namespace lm = texgraph::lightmap;
using lm::luminance;

namespace {

struct SurfacePoint {
    int mesh;
    std::uint32_t triangle;
    glm::dvec3 weights; // barycentric
    glm::dvec3 position, normal;
};

// `count` points spread over the scene's surface by area (a fixed seed: every setting reads the same).
std::vector<SurfacePoint> surfacePoints(const lm::Scene& scene, int count) {
    std::vector<std::tuple<int, std::uint32_t, double>> triangles;
    double total = 0.0;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        if (scene.meshes[m].emission != glm::dvec3(0.0)) continue; // the light's own map is not looked at
        const auto& g = scene.meshes[m].geometry;
        for (std::uint32_t t = 0; 3 * t + 2 < g.indices.size(); ++t) {
            const glm::dvec3 a(g.vertices[g.indices[3 * t]].position),
                b(g.vertices[g.indices[3 * t + 1]].position), c(g.vertices[g.indices[3 * t + 2]].position);
            total += 0.5 * glm::length(glm::cross(b - a, c - a));
            triangles.emplace_back(static_cast<int>(m), t, total);
        }
    }
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<SurfacePoint> points;
    for (int i = 0; i < count; ++i) {
        const double pick = uniform(random) * total;
        const auto& [mesh, triangle, _] =
            *std::lower_bound(triangles.begin(), triangles.end(), pick,
                              [](const auto& t, double v) { return std::get<2>(t) < v; });
        // Away from the edges (weights at least 0.05), where bilinear lookups read only the chart's own
        // texels.
        double u = 0.05 + 0.9 * uniform(random), v = 0.05 + 0.9 * uniform(random);
        if (u + v > 0.95) u = 1.0 - u, v = 1.0 - v;
        const glm::dvec3 w(1.0 - u - v, u, v);
        const auto& g = scene.meshes[static_cast<std::size_t>(mesh)].geometry;
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = glm::dvec3(g.vertices[g.indices[3 * triangle + k]].position);
        points.push_back({mesh, triangle, w, w.x * p[0] + w.y * p[1] + w.z * p[2],
                          glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]))});
    }
    return points;
}

// The light map at a point: bilinear at its interpolated uv1, clamped to the atlas.
double lookup(const lm::BakeResult& result, const SurfacePoint& point) {
    const lm::BakedMesh& mesh = result.meshes[static_cast<std::size_t>(point.mesh)];
    const Image& image = result.atlases[static_cast<std::size_t>(mesh.atlas)].irradiance;
    glm::dvec2 uv(0.0);
    for (int k = 0; k < 3; ++k)
        uv += point.weights[k] *
              glm::dvec2(mesh.geometry.vertices[mesh.geometry.indices[3 * point.triangle + k]].uv1);
    const glm::dvec2 at = uv * static_cast<double>(image.width) - 0.5;
    const int x0 = static_cast<int>(std::floor(at.x)), y0 = static_cast<int>(std::floor(at.y));
    const double fx = at.x - x0, fy = at.y - y0;
    auto texel = [&](int x, int y) {
        x = std::clamp(x, 0, image.width - 1);
        y = std::clamp(y, 0, image.height - 1);
        return luminance({image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)});
    };
    return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
           fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("The light-map bake's time and error per setting, against a path-traced reference",
                 "texgraph-bench-bake");
    int points = 48, referenceSamples = 1 << 17, referenceBounces = 12, runs = 1;
    std::vector<int> bounces{0, 1, 2, 4, 8}, samples{16, 64, 256};
    std::vector<double> resolutions{8, 16, 32};
    program::BenchOptions bench;
    app.add_option("--points", points, "Surface points compared")
        ->capture_default_str()
        ->check(CLI::Range(4, 4096));
    app.add_option("--reference-samples", referenceSamples, "Paths per point of the reference")
        ->capture_default_str()
        ->check(CLI::Range(64, 1 << 22));
    app.add_option("--reference-bounces", referenceBounces, "Bounces of the reference")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    app.add_option("--bounces", bounces, "Bounce counts to measure")->delimiter(',')->capture_default_str();
    app.add_option("--samples", samples, "Samples per texel to measure")
        ->delimiter(',')
        ->capture_default_str();
    app.add_option("--resolutions", resolutions, "Texels per unit to measure")
        ->delimiter(',')
        ->capture_default_str();
    app.add_option("--runs", runs, "Bakes timed per setting (the median)")
        ->capture_default_str()
        ->check(CLI::Range(1, 20));
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const lm::Scene scene = lm::builtinScene("cornell-box");
        const std::vector<SurfacePoint> where = surfacePoints(scene, points);
        // The reference, its points shared out over the hardware threads.
        const lm::ReferenceIrradiance reference(scene);
        std::vector<lm::ReferenceEstimate> truth(where.size());
        const auto referenceTimes = program::timeWallClock(1, [&] {
            std::vector<std::thread> workers;
            const unsigned count = std::max(1u, std::thread::hardware_concurrency());
            for (unsigned w = 0; w < count; ++w)
                workers.emplace_back([&, w] {
                    for (std::size_t i = w; i < where.size(); i += count)
                        truth[i] = reference.at(where[i].position, where[i].normal, where[i].normal,
                                                referenceBounces, referenceSamples, 1, i);
                });
            for (auto& worker : workers)
                worker.join();
        });
        double peak = 0.0, referenceNoise = 0.0;
        for (const auto& t : truth) {
            peak = std::max(peak, luminance(t.irradiance));
            referenceNoise += t.standardError * t.standardError;
        }
        referenceNoise = std::sqrt(referenceNoise / static_cast<double>(truth.size())) / peak * 255.0;
        std::printf(
            "texgraph-bench-bake: the Cornell box at %d surface points; reference: %d paths of up to %d "
            "bounces per point in %.1f s, its own noise %.2f/255 (RMS standard error)\n\n",
            points, referenceSamples, referenceBounces, referenceTimes.medianMs / 1000.0, referenceNoise);
        std::printf("%-16s %-18s %10s %9s %9s %9s %9s\n", "measure", "setting", "bake ms", "max", "mean",
                    "rms", "noise %");

        nlohmann::json results = nlohmann::json::array();
        const lm::BakeOptions defaults{
            .packing = {.texelsPerUnit = 16, .atlasSize = 256}, .bounces = 1, .samples = 64};
        auto measure = [&](const std::string& technique, const std::string& knob,
                           const lm::BakeOptions& options) {
            lm::BakeResult result;
            const auto times = program::timeWallClock(runs, [&] { result = lm::bake(scene, options); });
            program::ErrorStats error;
            double sumSquares = 0.0;
            for (std::size_t i = 0; i < where.size(); ++i) {
                const double difference =
                    std::abs(lookup(result, where[i]) - luminance(truth[i].irradiance)) / peak * 255.0;
                error.max255 = std::max(error.max255, difference);
                error.mean255 += difference;
                sumSquares += difference * difference;
            }
            error.mean255 /= static_cast<double>(where.size());
            error.rms255 = std::sqrt(sumSquares / static_cast<double>(where.size()));
            error.compared = where.size();
            char setting[64];
            std::snprintf(setting, sizeof setting, "%d b, %d s, %g t/u", options.bounces, options.samples,
                          options.packing.texelsPerUnit);
            std::printf("%-16s %-18s %10.1f %9.2f %9.3f %9.3f %9.2f\n", technique.c_str(), setting,
                        times.medianMs, error.max255, error.mean255, error.rms255,
                        100.0 * result.stats.noise);
            nlohmann::json entry = program::ledgerEntry(technique, "cpu", std::nullopt, 0, times, error);
            entry["knob"] = knob;
            entry["bounces"] = options.bounces;
            entry["samples"] = options.samples;
            entry["texels_per_unit"] = options.packing.texelsPerUnit;
            entry["noise_standard_error"] = result.stats.noise;
            entry["time_source"] = "wall clock, CPU";
            results.push_back(entry);
        };
        for (const int b : bounces) {
            lm::BakeOptions options = defaults;
            options.bounces = b;
            measure("bake_bounces", "bounces", options);
        }
        // Samples and density at 8 bounces: at the default single bounce the light that is missing (half
        // the box's light has bounced more than once) hides what they change.
        lm::BakeOptions converged = defaults;
        converged.bounces = 8;
        for (const int s : samples) {
            lm::BakeOptions options = converged;
            options.samples = s;
            measure("bake_samples", "samples", options);
        }
        for (const double r : resolutions) {
            lm::BakeOptions options = converged;
            options.packing.texelsPerUnit = r;
            options.packing.atlasSize = std::max(64, static_cast<int>(std::ceil(r * 16.0 / 16.0)) * 16);
            measure("bake_resolution", "texels_per_unit", options);
        }
        if (!bench.json.empty()) {
            program::writeLedger(
                bench.json,
                {{"device",
                  "CPU (Embree), " + std::to_string(std::thread::hardware_concurrency()) + " threads"},
                 {"points", points},
                 {"reference_samples", referenceSamples},
                 {"reference_bounces", referenceBounces},
                 {"reference_noise_255", referenceNoise},
                 {"note",
                  "error of the light map at fixed surface points against a path-traced reference, in "
                  "1/255 of its brightest irradiance; time: the bake's wall clock"},
                 {"results", results}});
            std::cout << "wrote " << bench.json << "\n";
        }
    });
}
