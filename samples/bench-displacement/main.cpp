// texgraph-bench-displacement: displacement mapping's two forms per tessellation level, measured in one run.
// A torus of --segments (closed form: reference_bump.hpp) moved by --scale x SINE_BUMPS, as the tessellation
// shaders do it (the technique's own displacement) and as the CPU does it (displaceMesh, then a plain draw).
// For each: the GPU time of the lit, textured render at --size (median of --frames frames), the CPU time of
// the pre-tessellation, and the distance from the drawn surface (a SURFACE_POSITION render at --error-size)
// to the exact displaced surface: max, mean and RMS in the torus's units. The base mesh's own distance to
// the undisplaced torus is the floor no level removes. --json writes the ledger.
#include "../bump/bump_material.hpp"
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/displacement.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/reference_bump.hpp"

#include <cstdio>

using namespace texgraph;

namespace {

constexpr int kCells = 4;

// The technique `technique` draws, with SURFACE_POSITION as its colour: the drawn surface's positions.
Technique positionsOf(Technique technique) {
    technique = samples::normalsOf(std::move(technique));
    technique.primary = PrimaryColor::SurfacePosition;
    return technique;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Displacement mapping by tessellation shaders and on the CPU: time and geometric error",
                 "texgraph-bench-displacement");
    program::RenderSizes sizes;
    float scale = 0.06f;
    int segments = 24;
    std::uint32_t patchesPerDraw = 0;
    std::vector<int> levels{1, 2, 4, 8, 16, 32};
    program::BenchOptions bench;
    program::addRenderSizeOptions(app, sizes, "Position render compared with the exact surface");
    app.add_option("--scale", scale, "Height in world units (the tube's radius is 0.4)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 0.3f));
    app.add_option("--segments", segments, "The torus's segments around (half as many around the tube)")
        ->capture_default_str()
        ->check(CLI::Range(4, 256));
    app.add_option("--levels", levels, "Tessellation levels")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    app.add_option("--patches-per-draw", patchesPerDraw,
                   "Tessellated patches per draw; 0: the most that stay under lavapipe's 65,536 vertices")
        ->capture_default_str();
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(sizes.size);
        const auto [errorWidth, errorHeight] = program::parseSize(sizes.errorSize, "--error-size");
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        if (!context.capabilities().tessellation)
            throw Error("the device " + context.capabilities().deviceName + " has no tessellation shaders");
        TechniqueRenderer renderer = engine->techniqueRenderer();
        renderer.setTessellatedPatchesPerDraw(patchesPerDraw);
        const RenderTarget timed(context,
                                 {.width = width, .height = height, .format = TargetFormat::Rgba8Srgb});
        const RenderTarget small(
            context, {.width = errorWidth, .height = errorHeight, .format = TargetFormat::Rgba32F});
        const SurfaceShape shape{
            .kind = AnalyticSurface::Torus, .size = 1.0, .minor = 0.4, .segments = segments};
        const Camera camera{.eye = {0.0f, -3.6f, 2.2f}, .target = {0.0f, 0.0f, 0.0f}};
        const MeshView measured =
            unitCubeView({.camera = camera, .width = errorWidth, .height = errorHeight}, 1.6f);
        const MeshData base = surfaceMesh(shape);
        const GpuMesh baseGpu(context, base);
        const HeightFunction sine = [](double u, double v) { return sineBumpsHeight(kCells, u, v); };
        const auto exactHeight = [&](double u, double v) { return scale * sine(u, v); };
        const MeshData proxy = displaceMesh(base, sine, {.level = 8, .scale = scale}); // seeds the search

        auto timeOf = [&](const Technique& technique, const GpuMesh& mesh) {
            const Plan plan = compile(technique, {.form = Form::MultiTexture}, context.capabilities());
            const TechniqueDraw draw{.mesh = &mesh};
            return program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) {
                renderer.render(plan, technique, std::span(&draw, 1), {.camera = camera}, timed, &timer);
            });
        };
        // The positions of the surface `technique` draws on `mesh`, at --error-size inside the unit cube.
        auto drawnPositions = [&](const Technique& technique, const GpuMesh& mesh) {
            const Technique positions = positionsOf(technique);
            const TechniqueDraw placed{.mesh = &mesh, .model = measured.model};
            renderer.render(compile(positions, {.form = Form::MultiTexture}, context.capabilities()),
                            positions, std::span(&placed, 1),
                            {.camera = measured.camera, .clearColor = {0, 0, 0, 0}}, small);
            return readback(context, small);
        };

        const Technique lit = samples::bumpedBricks(BumpVariant::None, BumpStorage::Rg16F, scale, kCells);
        const program::FrameTimes baseTimes = timeOf(lit, baseGpu);
        const Image basePositions = drawnPositions(lit, baseGpu);
        const SurfaceDistance floor =
            renderedSurfaceDistance(basePositions, proxy, measured, shape, exactHeight);
        const SurfaceDistance baseFloor =
            renderedSurfaceDistance(basePositions, base, measured, shape, [](double, double) { return 0.0; });
        std::printf(
            "texgraph-bench-displacement on %s: torus of %zu triangles, height %g x SINE_BUMPS (%d "
            "periods); GPU time at %s (RGBA8 sRGB, lit bricks), median of %d frames; distance of the drawn "
            "surface to the exact one at %s, torus units (major radius 1)\n"
            "undisplaced: %.3f ms; distance to the displaced surface rms %.5f; base mesh to the "
            "undisplaced torus (the floor) max %.5f rms %.5f\n\n",
            context.capabilities().deviceName.c_str(), base.indices.size() / 3, scale, kCells,
            sizes.size.c_str(), bench.frames, sizes.errorSize.c_str(), baseTimes.medianMs, floor.rms,
            baseFloor.max, baseFloor.rms);
        std::printf("%-13s %5s %10s %10s %10s %10s %10s %10s\n", "form", "level", "triangles", "cpu ms",
                    "gpu ms", "max", "mean", "rms");
        nlohmann::json results = nlohmann::json::array();
        for (const int level : levels)
            for (const std::string form : {"tessellation", "cpu"}) {
                Technique technique = lit;
                std::optional<GpuMesh> pretessellated;
                program::FrameTimes tessellation;
                std::size_t triangles = base.indices.size() / 3 * static_cast<std::size_t>(level * level);
                if (form == "tessellation") {
                    technique.displacement = {.tessellationLevel = level,
                                              .height = lit.bump.height,
                                              .sampler = lit.bump.sampler,
                                              .scale = scale};
                } else {
                    MeshData displaced;
                    tessellation = program::timeWallClock(
                        1, [&] { displaced = displaceMesh(base, sine, {.level = level, .scale = scale}); });
                    triangles = displaced.indices.size() / 3;
                    pretessellated.emplace(context, displaced);
                }
                const GpuMesh& drawn = pretessellated ? *pretessellated : baseGpu;
                const program::FrameTimes times = timeOf(technique, drawn);
                const SurfaceDistance distance = renderedSurfaceDistance(drawnPositions(technique, drawn),
                                                                         proxy, measured, shape, exactHeight);
                std::printf("%-13s %5d %10zu %10.2f %10.3f %10.5f %10.5f %10.5f\n", form.c_str(), level,
                            triangles, tessellation.medianMs, times.medianMs, distance.max, distance.mean,
                            distance.rms);
                nlohmann::json entry =
                    program::ledgerEntry("displacement_torus", form, std::nullopt, 1, times, {});
                for (const char* key : {"max_error_255", "mean_error_255", "rms_error_255"})
                    entry.erase(key);
                entry["knob"] = "tessellation_level";
                entry["level"] = level;
                entry["triangles"] = triangles;
                entry["tessellation_ms"] = tessellation.medianMs;
                entry["max_distance"] = distance.max;
                entry["mean_distance"] = distance.mean;
                entry["rms_distance"] = distance.rms;
                entry["pixels_compared"] = distance.compared;
                entry["non_finite_pixels"] = distance.nonFinite;
                results.push_back(entry);
            }
        program::writeLedger(bench, context, sizes,
                             {{"height_scale", scale},
                              {"base_triangles", base.indices.size() / 3},
                              {"floor_rms_distance", baseFloor.rms},
                              {"note", "time: GPU median, lit textured render; distance: drawn "
                                       "surface to the exact displaced torus, torus units"},
                              {"results", results}});
    });
}
