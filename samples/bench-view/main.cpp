// texgraph-bench-view: what viewing a glTF scene costs, per scene, in one run: loading (parse, checks and
// decoding the used images), upload (meshes, textures with their mip chains), compiling the scene's
// techniques' variants (the multi-texture form, as texgraph-view draws by default) cold (empty shader and
// pipeline caches) and warm (both caches from the cold run, as a second run of texgraph-view finds them), the
// first frame, the steady frame's GPU and wall time at --size (1024x1024), and texgraph-view's whole process
// to its first image written (cold and warm caches), timed from outside. Scenes: the files given, or every
// model under ../shared/assets/models. --json writes the ledger.
#include "bench_support.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"
#include "view_process.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <unistd.h>

using namespace texgraph;

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// A compiler and pipeline cache in `folder`: empty the first time, filled by it for the second.
struct Caches {
    ShaderCompiler shaders;
    PipelineCache pipelines;
    Caches(const Context& context, const std::filesystem::path& folder)
        : shaders({.cacheDir = folder}), pipelines(context, folder / "pipelines.bin") {}
};

} // namespace

int main(int argc, char** argv) {
    CLI::App app(
        "Load, upload, cold and warm compile, and frame time of glTF scenes in texgraph-view's renderer",
        "texgraph-bench-view");
    program::RenderSizes sizes{.size = "1024x1024", .errorSize = "1024x1024"};
    program::BenchOptions bench;
    std::vector<std::string> scenes;
    app.add_option("scenes", scenes, "glTF files (default: every model under ../shared/assets/models)");
    app.add_option("--size", sizes.size, "Frame size WxH")
        ->capture_default_str()
        ->check(program::sizeCheck());
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(sizes.size);
        if (scenes.empty() && program::sharedModels().empty())
            throw Error("../shared/assets/models: no models here; name scene files instead");
        const auto files = scenes.empty() ? program::sharedModels()
                                          : std::vector<std::filesystem::path>(scenes.begin(), scenes.end());
        auto engine = program::createEngine(bench.engine);
        const Context& context = engine->context();
        auto start = std::chrono::steady_clock::now();
        const auto environment = prefilterEnvironment(
            makeEnvironment(EnvironmentMapKind::Cube, 128, EnvironmentOrigin::Procedural, {}), 128);
        const double prefilterMs = msSince(start);
        const RenderTarget target(context, {.width = width, .height = height});
        const SceneForm form; // texgraph-view's default: the multi-texture form
        SamplerCache& samplers = engine->samplers();
        const auto cacheRoot =
            std::filesystem::temp_directory_path() / ("texgraph-bench-view-" + std::to_string(getpid()));
        // glslang's process-wide set-up happens on the first compile; it is no scene's cost.
        (void)ShaderCompiler({.useCache = false})
            .compile({.file = "mesh.vert", .stage = ShaderStage::Vertex});
        nlohmann::json entries = nlohmann::json::array();
        std::printf("%-24s %8s %8s %8s %8s %8s %8s %8s %9s %9s %3s\n", "scene", "load ms", "upload", "cold",
                    "warm", "1st frame", "GPU ms", "wall ms", "process", "proc warm", "var");
        for (const auto& file : files) {
            start = std::chrono::steady_clock::now();
            const ViewScene scene = loadViewScene(file);
            const double loadMs = msSince(start);
            const auto folder = cacheRoot / file.stem();
            std::filesystem::remove_all(folder);
            double coldMs = 0, warmMs = 0, uploadMs = 0;
            {
                Caches cold(context, folder);
                start = std::chrono::steady_clock::now();
                SceneTechniqueRenderer renderer(context, cold.shaders, samplers, scene, environment,
                                                &cold.pipelines);
                uploadMs = msSince(start);
                start = std::chrono::steady_clock::now();
                renderer.prepare(target, form);
                coldMs = msSince(start);
                cold.pipelines.save();
            }
            Caches warm(context, folder);
            SceneTechniqueRenderer renderer(context, warm.shaders, samplers, scene, environment,
                                            &warm.pipelines);
            start = std::chrono::steady_clock::now();
            renderer.prepare(target, form);
            warmMs = msSince(start);
            const auto frame = orbitFrame(scene, static_cast<float>(width) / static_cast<float>(height));
            start = std::chrono::steady_clock::now();
            renderer.render(target, frame, {}, form);
            const double firstFrameMs = msSince(start);
            const auto processFolder = folder / "process";
            const double processColdMs = timeViewProcess(file, sizes.size, processFolder);
            const double processWarmMs = timeViewProcess(file, sizes.size, processFolder);
            const auto times = program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) {
                renderer.render(target, frame, {}, form, &timer);
            });
            const auto variants = static_cast<std::size_t>(renderer.stats().renderer.variants);
            std::printf("%-24s %8.1f %8.1f %8.1f %8.1f %9.1f %8.2f %8.2f %9.0f %9.0f %3zu\n",
                        file.stem().string().c_str(), loadMs, uploadMs, coldMs, warmMs, firstFrameMs,
                        times.medianMs, times.wallMedianMs, processColdMs, processWarmMs, variants);
            entries.push_back({{"scene", file.stem().string()},
                               {"load_ms", loadMs},
                               {"upload_ms", uploadMs},
                               {"cold_compile_ms", coldMs},
                               {"warm_compile_ms", warmMs},
                               {"first_frame_ms", firstFrameMs},
                               {"process_to_first_image_cold_ms", processColdMs},
                               {"process_to_first_image_warm_ms", processWarmMs},
                               {"gpu_median_ms", times.medianMs},
                               {"wall_median_ms", times.wallMedianMs},
                               {"variants", variants},
                               {"images_decoded", scene.decodedImages},
                               {"images", scene.images.size()}});
        }
        std::filesystem::remove_all(cacheRoot);
        std::printf("environment prefiltered in %.0f ms (128^2 cube, once)\n", prefilterMs);
        program::writeLedger(bench, context, sizes, {{"prefilter_ms", prefilterMs}, {"scenes", entries}});
    });
}
