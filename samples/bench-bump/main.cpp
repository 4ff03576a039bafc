// texgraph-bench-bump: what each bump-mapping variant costs and how far its normals are from the bumped
// surface's, measured in one run. On a plane, a sphere and a torus (closed-form surfaces, reference_bump.hpp)
// with the height scale x SINE_BUMPS: for no bump and each variant x storage, the GPU time of the lit,
// textured render at --size (median of --frames frames) and the angle between the SURFACE_NORMAL render at
// --error-size and the exact normal of the displaced surface O + B n (max, mean, RMS in degrees). The error
// includes what bump mapping itself leaves out (B times the normal's own change, zero on the plane).
// Displacement has its own benchmark (texgraph-bench-displacement). --json writes the ledger.
#include "../bump/bump_material.hpp"
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/reference_bump.hpp"
#include "texgraph/technique_names.hpp"

#include <cstdio>

using namespace texgraph;

namespace {

constexpr int kCells = 8;

struct Surface {
    SurfaceShape shape;
    Camera camera;
    float uvLength; // what its normal map is made for: the surface's length per unit of v
};

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Bump-mapping variants and height precisions: time and angular error",
                 "texgraph-bench-bump");
    program::RenderSizes sizes;
    float scale = 0.03f;
    program::BenchOptions bench;
    program::addRenderSizeOptions(app, sizes, "Normal render compared with the displaced surface");
    app.add_option("--scale", scale, "Height in world units (the sphere's radius is 1)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 10.0f));
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(sizes.size);
        const auto [errorWidth, errorHeight] = program::parseSize(sizes.errorSize, "--error-size");
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const RenderTarget timed(context,
                                 {.width = width, .height = height, .format = TargetFormat::Rgba8Srgb});
        const RenderTarget small(
            context, {.width = errorWidth, .height = errorHeight, .format = TargetFormat::Rgba32F});
        const Camera perspective{.eye = {0.0f, -4.2f, 2.2f}, .target = {0.0f, 0.0f, 0.0f}};
        const Surface surfaces[] = {
            {{.kind = AnalyticSurface::Plane, .size = 1.0}, Camera::orthographicOverSquare(), 2.0f},
            {{.kind = AnalyticSurface::Sphere, .size = 1.0, .segments = 96}, perspective, 3.14159f},
            {{.kind = AnalyticSurface::Torus, .size = 1.0, .minor = 0.4, .segments = 96},
             perspective,
             2.51327f}};
        std::printf(
            "texgraph-bench-bump on %s: GPU time at %s (RGBA8 sRGB target, lit bricks), median of %d frames; "
            "angle to the displaced surface's normal at %s, degrees; height %g x SINE_BUMPS (%d periods)\n\n",
            context.capabilities().deviceName.c_str(), sizes.size.c_str(), bench.frames,
            sizes.errorSize.c_str(), scale, kCells);
        std::printf("%-8s %-20s %-7s %9s %9s %9s %9s\n", "surface", "variant", "storage", "ms", "max", "mean",
                    "rms");
        nlohmann::json results = nlohmann::json::array();
        for (const Surface& surface : surfaces) {
            const MeshData mesh = surfaceMesh(surface.shape);
            const GpuMesh gpuMesh(context, mesh);
            const TechniqueDraw draw{.mesh = &gpuMesh};
            const TechniqueFrame frame{.camera = surface.camera};
            const MeshView view{.camera = surface.camera, .width = errorWidth, .height = errorHeight};
            const std::string surfaceName(analyticSurfaceName(surface.shape.kind));
            auto run = [&](BumpVariant variant, BumpStorage storage) {
                const Technique lit =
                    samples::bumpedBricks(variant, storage, scale, kCells, surface.uvLength);
                const Plan plan = compile(lit, {.form = Form::MultiTexture}, context.capabilities());
                const auto times = program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) {
                    renderer.render(plan, lit, std::span(&draw, 1), frame, timed, &timer);
                });
                const Technique normals = samples::normalsOf(lit);
                renderer.render(compile(normals, {.form = Form::MultiTexture}, context.capabilities()),
                                normals, std::span(&draw, 1), frame, small);
                const NormalError error =
                    compareNormals(readback(context, small), mesh, view, [&](double u, double v) {
                        return displacedNormal(
                            surface.shape,
                            [&](double s, double t) { return scale * sineBumpsHeight(kCells, s, t); }, u, v);
                    });
                const bool bumped = variant != BumpVariant::None;
                const std::string storageText = bumped ? std::string(bumpStorageName(storage)) : "-";
                std::printf("%-8s %-20s %-7s %9.3f %9.3f %9.4f %9.4f\n", surfaceName.c_str(),
                            std::string(bumpVariantName(variant)).c_str(), storageText.c_str(),
                            times.medianMs, error.maxDegrees, error.meanDegrees, error.rmsDegrees);
                nlohmann::json entry = program::ledgerEntry("bump_" + surfaceName, "multitexture",
                                                            std::nullopt, plan.passes.size(), times, {});
                entry.erase("max_error_255");
                entry.erase("mean_error_255");
                entry.erase("rms_error_255");
                entry["knob"] = "bump_variant_and_storage";
                entry["variant"] = bumpVariantName(variant);
                entry["storage"] = bumped ? nlohmann::json(storageText) : nlohmann::json(nullptr);
                entry["max_error_degrees"] = error.maxDegrees;
                entry["mean_error_degrees"] = error.meanDegrees;
                entry["rms_error_degrees"] = error.rmsDegrees;
                entry["pixels_compared"] = error.compared;
                entry["non_finite_pixels"] = error.nonFinite;
                results.push_back(entry);
            };
            run(BumpVariant::None, BumpStorage::Rg16F);
            for (const BumpVariant variant : {BumpVariant::Precomputed, BumpVariant::ForwardDifference,
                                              BumpVariant::CentralDifference, BumpVariant::NormalMap})
                for (const BumpStorage storage : {BumpStorage::Rg8, BumpStorage::Rg16F, BumpStorage::Rg32F})
                    run(variant, storage);
        }

        program::writeLedger(bench, context, sizes,
                             {{"height_scale", scale},
                              {"note", "time: GPU median, lit textured render; error: degrees between the "
                                       "SURFACE_NORMAL render and the displaced surface's exact normal"},
                              {"results", results}});
    });
}
