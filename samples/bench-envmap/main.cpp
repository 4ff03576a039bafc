// texgraph-bench-envmap: the four environment-map representations measured in one run. A mirror sphere
// reflects the closed-form environment (proceduralEnvironment; texels enter the stages clamped to [0, 1])
// through each map at each --sizes, per pixel and per vertex. For each: the GPU time of the render at --size
// (median of --frames frames), the time to make the map on the CPU and to convert it on the device from a
// cube map of the same size, the mirror's error against the exact reflection at --error-size (RMS and max
// in 1/255), and the representation's sampling uniformity (largest over smallest texel solid angle, and
// the worst texel's anisotropy). Then the time to capture a scene into a cube map of each size. --json
// writes the ledger.
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/environment_technique.hpp"
#include "texgraph/gpu/environment_capture.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/reference_environment.hpp"
#include "texgraph/technique_names.hpp"

#include <cstdio>

using namespace texgraph;

namespace {

glm::dvec3 clampedEnvironment(const glm::dvec3& direction) {
    return glm::clamp(proceduralEnvironment(direction), 0.0, 1.0);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Environment maps: time, error and sampling uniformity per representation and size",
                 "texgraph-bench-envmap");
    program::RenderSizes sizes;
    std::vector<int> mapSizes{32, 64, 128, 256};
    program::BenchOptions bench;
    program::addRenderSizeOptions(app, sizes, "Render compared with the exact reflection");
    app.add_option("--sizes", mapSizes, "Map sizes (texels per side; lat/long is twice as wide)")
        ->capture_default_str()
        ->check(CLI::Range(4, 2048));
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(sizes.size);
        const auto [errorWidth, errorHeight] = program::parseSize(sizes.errorSize, "--error-size");
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        SamplerCache& samplers = engine->samplers();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        EnvironmentConverter converter(context, engine->shaders(), samplers);
        const RenderTarget timed(context,
                                 {.width = width, .height = height, .format = TargetFormat::Rgba8Srgb});
        const RenderTarget measured(
            context, {.width = errorWidth, .height = errorHeight, .format = TargetFormat::Rgba32F});
        const MeshData sphere = makeUvSphere(1.0f, 96, 48);
        const GpuMesh sphereGpu(context, sphere);
        const Camera camera{.eye = {0.4f, -3.4f, 1.2f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 40.0f};
        const MeshView view{.camera = camera, .width = errorWidth, .height = errorHeight};
        const TechniqueDraw draw{.mesh = &sphereGpu};

        std::printf("texgraph-bench-envmap on %s: a mirror sphere (%zu triangles) reflecting the closed-form "
                    "environment; GPU time at %s (RGBA8 sRGB), median of %d frames; error against the exact "
                    "reflection at %s, in 1/255\n\n",
                    context.capabilities().deviceName.c_str(), sphere.indices.size() / 3, sizes.size.c_str(),
                    bench.frames, sizes.errorSize.c_str());
        std::printf("%-16s %5s %-10s %9s %9s %10s %10s %9s %9s %10s\n", "map", "size", "eval", "gpu ms",
                    "rms", "max", "cpu make", "convert", "uniform", "anisotropy");
        nlohmann::json results = nlohmann::json::array();
        for (const EnvironmentMapKind kind : kEnvironmentMapKinds)
            for (const int mapSize : mapSizes) {
                const SamplingUniformity uniformity = samplingUniformity(kind, mapSize);
                const program::FrameTimes making = program::timeWallClock(
                    1, [&] { (void)makeEnvironmentImages(kind, mapSize, clampedEnvironment); });
                const EnvironmentTextures cube(
                    context, makeEnvironmentImages(EnvironmentMapKind::Cube, mapSize, clampedEnvironment));
                const GpuEnvironment converted(context, kind, mapSize);
                const program::FrameTimes conversion =
                    program::timeWallClock(5, [&] { converter.convert(cube.view(), converted); });
                for (const Evaluation evaluation : {Evaluation::PerPixel, Evaluation::PerVertex}) {
                    const Technique technique = reflectiveTechnique(
                        "mirror", {.map = kind, .size = mapSize, .evaluation = evaluation});
                    const Plan plan =
                        compile(technique, {.form = Form::MultiTexture}, context.capabilities());
                    const program::FrameTimes times =
                        program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) {
                            renderer.render(plan, technique, std::span(&draw, 1), {.camera = camera}, timed,
                                            &timer);
                        });
                    renderer.render(plan, technique, std::span(&draw, 1), {.camera = camera}, measured);
                    const MirrorError error =
                        compareMirrorWithExact(readback(context, measured), sphere, view, clampedEnvironment);
                    const std::string eval(evaluationName(evaluation));
                    std::printf("%-16s %5d %-10s %9.3f %9.2f %10.1f %9.1fms %7.2fms %9.2f %10.1f\n",
                                std::string(environmentMapKindName(kind)).c_str(), mapSize, eval.c_str(),
                                times.medianMs, error.rms, error.max, making.medianMs, conversion.medianMs,
                                uniformity.largestOverSmallest, uniformity.worstAnisotropy);
                    nlohmann::json entry = program::ledgerEntry("environment_mirror", "multitexture",
                                                                std::nullopt, plan.passes.size(), times,
                                                                {.max255 = error.max,
                                                                 .mean255 = 0.0,
                                                                 .rms255 = error.rms,
                                                                 .compared = error.compared});
                    entry.erase("mean_error_255");
                    entry["knob"] = "environment_map";
                    entry["map"] = environmentMapKindName(kind);
                    entry["map_size"] = mapSize;
                    entry["evaluation"] = eval;
                    entry["cpu_make_ms"] = making.medianMs;
                    entry["gpu_convert_from_cube_ms"] = conversion.medianMs;
                    entry["solid_angle_largest_over_smallest"] = uniformity.largestOverSmallest;
                    entry["worst_anisotropy"] = uniformity.worstAnisotropy;
                    results.push_back(entry);
                }
            }

        // A scene captured into a cube map: six faces of a textured room.
        Stage wall;
        wall.texture = {.kind = TextureSource::Kind::Procedural, .procedural = {.size = 256, .cells = 8}};
        wall.sampler = SamplerDesc::trilinear(Wrap::Repeat);
        wall.mode = EnvMode::Modulate;
        const Technique roomTechnique{
            .name = "room", .stages = {wall}, .primary = PrimaryColor::LightingPerPixel};
        const Plan roomPlan = compile(roomTechnique, {}, context.capabilities());
        const GpuMesh room(context, makeCubeCaptureBox());
        const SceneObject roomObject{.name = "room",
                                     .technique = &roomTechnique,
                                     .plan = &roomPlan,
                                     .draws = {{.mesh = &room, .model = glm::mat4(4.0f)}},
                                     .baseDir = {}};
        std::printf("\n%-16s %5s %12s\n", "scene capture", "size", "wall ms");
        nlohmann::json captures = nlohmann::json::array();
        for (const int mapSize : mapSizes) {
            const GpuEnvironment cube(context, EnvironmentMapKind::Cube, mapSize);
            const program::FrameTimes capture = program::timeWallClock(5, [&] {
                captureEnvironment(renderer, std::span(&roomObject, 1), nullptr, {}, glm::vec3(0.0f), cube);
            });
            std::printf("%-16s %5d %12.2f\n", "CUBE", mapSize, capture.medianMs);
            captures.push_back({{"map_size", mapSize}, {"capture_ms", capture.medianMs}});
        }
        program::writeLedger(bench, context, sizes,
                             {{"note", "time: GPU median of the mirror render; error: against the exact "
                                       "reflection of the clamped closed-form environment, 1/255"},
                              {"results", results},
                              {"scene_captures", captures}});
    });
}
