// texgraph-bench-scenes: the speed/accuracy trade on real glTF scenes. Each shared model (or the files
// given) is drawn through the pass graph, as texgraph-view draws it, in every form and intermediate:
// the median GPU and wall time of a frame at --size, and the error of each against the fused form drawn into
// a float target (RMS and max over every pixel, linear values, in 1/255), the reference that matches the
// models' goldens. Exits 77 where there is no scene to measure (../shared absent and none named).
#include "bench_support.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"

#include <algorithm>
#include <cstdio>

using namespace texgraph;

namespace {

struct Setting {
    SceneForm form;
    std::string formName, intermediate;
};

std::size_t passesOf(const std::vector<Plan>& plans) {
    std::size_t passes = 0;
    for (const Plan& plan : plans)
        passes += plan.passes.size();
    return passes;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Time and error of glTF scenes in every form and intermediate", "texgraph-bench-scenes");
    program::RenderSizes sizes{.size = "512x512", .errorSize = "512x512"};
    program::BenchOptions bench;
    std::vector<std::string> scenes;
    std::size_t firstScenes = 0;
    app.add_option("files", scenes, "glTF files (default: every model under ../shared/assets/models)");
    app.add_option("--scenes", firstScenes, "Only the first N of the default models (0: all)")
        ->capture_default_str();
    app.add_option("--size", sizes.size, "Frame size WxH (timed and measured)")
        ->capture_default_str()
        ->check(program::sizeCheck());
    program::addBenchOptions(app, bench);

    bool skipped = false; // texgraph-bench's "skipped", not a failure
    const int status = program::run(app, argc, argv, [&] {
        auto files = scenes.empty() ? program::sharedModels()
                                    : std::vector<std::filesystem::path>(scenes.begin(), scenes.end());
        if (scenes.empty() && firstScenes > 0 && files.size() > firstScenes) files.resize(firstScenes);
        if (files.empty()) {
            std::printf(
                "texgraph-bench-scenes: no scenes: ../shared/assets/models is absent and none were named\n");
            skipped = true;
            return;
        }
        sizes.errorSize = sizes.size;
        const auto [width, height] = program::parseSize(sizes.size);
        auto engine = program::createEngine(bench.engine);
        const Context& context = engine->context();
        const auto environment = prefilterEnvironment(
            makeEnvironment(EnvironmentMapKind::Cube, 128, EnvironmentOrigin::Procedural, {}), 128);
        // What the viewer writes a PNG from, and a float target for the errors.
        const RenderTarget shown(context, {.width = width, .height = height, .depth = true});
        const RenderTarget measured(
            context, {.width = width, .height = height, .format = TargetFormat::Rgba32F, .depth = true});
        const std::vector<Setting> settings{
            {SceneForm{Form::MultiTexture, IntermediatePrecision::Rgba16F}, "multitexture", ""},
            {SceneForm{Form::MultiPass, IntermediatePrecision::Rgba8}, "multipass", "rgba8"},
            {SceneForm{Form::MultiPass, IntermediatePrecision::Rgba16F}, "multipass", "rgba16f"},
            {SceneForm{Form::MultiPass, IntermediatePrecision::Rgba32F}, "multipass", "rgba32f"}};
        nlohmann::json results = nlohmann::json::array();
        std::printf("%-24s %-13s %-8s %6s %9s %9s %9s %9s\n", "scene", "form", "inter.", "passes", "GPU ms",
                    "wall ms", "RMS/255", "max/255");
        for (const auto& file : files) {
            // A model of the folder the viewer refuses (an extension it does not implement) is skipped, with
            // why; a file named on the command line must load.
            ViewScene scene;
            try {
                scene = loadViewScene(file);
            } catch (const Error& error) {
                if (!scenes.empty()) throw;
                std::printf("skipped: %s\n", error.what());
                continue;
            }
            const ViewFrame frame = orbitFrame(scene, static_cast<float>(width) / static_cast<float>(height));
            SceneTechniqueRenderer techniques = engine->sceneTechniqueRenderer(scene, environment);
            const SceneForm fused{};
            techniques.render(measured, frame, {}, fused);
            const Image reference = readback(context, measured);
            for (const Setting& setting : settings) {
                techniques.render(measured, frame, {}, setting.form);
                const std::size_t passes = passesOf(techniques.prepare(shown, setting.form));
                const program::ErrorStats error =
                    program::compareImages(readback(context, measured), reference, 3);
                const auto times = program::timeFrames(context, 512, bench.frames, [&](GpuTimer& timer) {
                    techniques.render(shown, frame, {}, setting.form, &timer);
                });
                std::printf("%-24s %-13s %-8s %6zu %9.2f %9.2f %9.4f %9.3f\n", file.stem().string().c_str(),
                            setting.formName.c_str(), setting.intermediate.c_str(), passes, times.medianMs,
                            times.wallMedianMs, error.rms255, error.max255);
                nlohmann::json entry = program::ledgerEntry(
                    "gltf_" + file.stem().string(), setting.formName,
                    setting.intermediate.empty() ? std::nullopt : std::optional(setting.intermediate), passes,
                    times, error);
                entry["note"] = "error against the fused form drawn into a float target";
                results.push_back(entry);
            }
        }
        program::writeLedger(bench, context, sizes, {{"results", results}});
    });
    return skipped ? 77 : status;
}
