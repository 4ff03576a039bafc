// texgraph-bench-gl: texgraph against OpenGL 1.x fixed function (OSMesa) on the same Mesa llvmpipe
// rasterizer, at --size. The scenes (scenes.hpp) are drawn in every form each renderer has: texgraph
// MULTITEXTURE (one fused pass), MULTIPASS into an RGBA8 accumulation with a present pass, and MULTIPASS
// combining in the RGBA8 output itself; GL multi-texture (every stage on a unit) and GL multi-pass (a pass
// per stage, blended). In --rounds rounds, interleaved, each is timed --frames frames after warm-up
// (texgraph: GPU and wall time; GL: wall time to glFinish, it has no GPU clock). Prints the medians, each
// form's error against GL's multi-texture image, and the ratios docs/techniques.md quotes; --json writes the
// ledger entries.
#include "bench_support.hpp"
#include "gl_oracle.hpp"
#include "scenes.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace {

using namespace texgraph;

struct BenchForm {
    const char* name;
    bool gl;
    texgraph::Form form = texgraph::Form::MultiTexture;
    bool inOutput = false; // MULTIPASS: combine in the output (CompileOptions::outputStorage)
};
constexpr BenchForm kForms[] = {{"multitexture", false},
                                {"multipass", false, texgraph::Form::MultiPass},
                                {"multipass_in_output", false, texgraph::Form::MultiPass, true},
                                {"gl_multitexture", true},
                                {"gl_multipass", true, texgraph::Form::MultiPass}};
constexpr std::size_t kGlOnePass = 3, kGlMultiPass = 4;

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

struct Setting {
    std::vector<double> gpu, wall;
    program::ErrorStats error;
    Image last; // the last frame: its error is measured after the rounds
    std::size_t passes = 0;
    double wallMs() const { return median(wall); }
};

} // namespace

int main(int argc, char** argv) {
    CLI::App app("texgraph against OpenGL fixed function (OSMesa) on the same rasterizer",
                 "texgraph-bench-gl");
    program::BenchOptions bench;
    std::string size = "1024x1024";
    int rounds = 5;
    app.add_option("--size", size, "Render size WxH")->capture_default_str()->check(program::sizeCheck());
    app.add_option("--rounds", rounds, "Interleaved rounds")->capture_default_str()->check(CLI::Range(1, 50));
    program::addBenchOptions(app, bench);

    if (!testing::glOracleAvailable()) { // texgraph-bench's "skipped", not a failure
        std::cerr << "texgraph-bench-gl: " << testing::kGlOracleMissing << "\n";
        return 77;
    }
    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(size);
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const RenderTarget target(context,
                                  {.width = width, .height = height, .format = TargetFormat::Rgba8Unorm});
        const MeshData plane = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
        const GpuMesh quad(context, plane);
        const TechniqueDraw draw{.mesh = &quad};
        const TechniqueFrame frame{.camera = Camera::orthographicOverSquare(), .clearColor = {0, 0, 0, 1}};
        const testing::GlScene glScene{
            .mesh = &plane, .camera = Camera::orthographicOverSquare(), .width = width, .height = height};
        const std::vector<Technique> scenes = texbench::glComparisonScenes();
        std::vector<std::vector<PreparedTechnique>> prepared(scenes.size());
        for (std::size_t s = 0; s < scenes.size(); ++s)
            for (const BenchForm& form : kForms)
                if (!form.gl) {
                    CompileOptions options{.form = form.form, .intermediate = IntermediatePrecision::Rgba8};
                    if (form.inOutput) options.outputStorage = IntermediatePrecision::Rgba8;
                    prepared[s].push_back(renderer.prepare(
                        compile(scenes[s], options, context.capabilities()), scenes[s], target.desc()));
                }
        std::vector<std::array<Setting, std::size(kForms)>> settings(scenes.size());
        for (int round = 0; round < rounds; ++round)
            for (std::size_t s = 0; s < scenes.size(); ++s)
                for (std::size_t f = 0; f < std::size(kForms); ++f) {
                    Setting& setting = settings[s][f];
                    if (kForms[f].gl) {
                        const auto gl = testing::timeWithGl(
                            scenes[s], glScene, program::kWarmupFrames, bench.frames,
                            f == kGlOnePass ? testing::GlForm::MultiTexture : testing::GlForm::MultiPass);
                        setting.wall.push_back(median(gl.frameMs));
                        setting.gpu.push_back(median(gl.frameMs));
                        setting.passes = gl.passes;
                        setting.last = gl.image;
                        continue;
                    }
                    PreparedTechnique& p = prepared[s][f];
                    const auto times = program::timeFrames(
                        context, static_cast<std::uint32_t>(p.plan().passes.size()), bench.frames,
                        [&](GpuTimer& timer) {
                            renderer.render(p, scenes[s], std::span(&draw, 1), frame, target, &timer);
                        });
                    setting.gpu.push_back(times.medianMs);
                    setting.wall.push_back(times.wallMedianMs);
                    setting.passes = p.plan().passes.size();
                    setting.last = readback(context, target);
                }
        for (auto& scene : settings)
            for (Setting& setting : scene)
                setting.error = program::compareImages(setting.last, scene[kGlOnePass].last, 4);
        std::cout << "texgraph-bench-gl on " << context.capabilities().deviceName << " and OSMesa, " << size
                  << ", medians of " << rounds << " interleaved rounds of " << bench.frames
                  << " frames; error /255 against GL's multi-texture image\n\n"
                  << std::left << std::setw(12) << "scene" << std::setw(21) << "form" << std::right
                  << std::setw(7) << "passes" << std::setw(10) << "GPU ms" << std::setw(10) << "wall ms"
                  << std::setw(9) << "max" << std::setw(9) << "rms\n"
                  << std::fixed << std::setprecision(2);
        nlohmann::json results = nlohmann::json::array();
        for (std::size_t s = 0; s < scenes.size(); ++s)
            for (std::size_t f = 0; f < std::size(kForms); ++f) {
                const Setting& setting = settings[s][f];
                std::cout << std::left << std::setw(12) << scenes[s].name << std::setw(21) << kForms[f].name
                          << std::right << std::setw(7) << setting.passes << std::setw(10);
                if (kForms[f].gl)
                    std::cout << "-";
                else
                    std::cout << median(setting.gpu);
                std::cout << std::setw(10) << setting.wallMs() << std::setw(9) << setting.error.max255
                          << std::setw(9) << setting.error.rms255 << "\n";
                results.push_back({{"technique", "vs_gl_" + scenes[s].name},
                                   {"renderer", kForms[f].gl ? "opengl" : "texgraph"},
                                   {"form", kForms[f].name},
                                   {"passes", setting.passes},
                                   {"median_ms", median(setting.gpu)},
                                   {"wall_median_ms", setting.wallMs()},
                                   {"wall_ms", setting.wall},
                                   {"max_error_255", setting.error.max255},
                                   {"rms_error_255", setting.error.rms255}});
            }
        // The ratios of wall times: texgraph's best form to GL's best, each fused form to GL's one pass,
        // each multi-pass form to GL's multi-pass; per stage: (four stages - one stage) / 3.
        std::cout << "\nwall-time ratios texgraph / GL\n"
                  << std::left << std::setw(12) << "scene" << std::right << std::setw(12) << "best/best"
                  << std::setw(14) << "fused/GL 1" << std::setw(16) << "multipass/GL" << std::setw(16)
                  << "in output/GL\n";
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            const auto& r = settings[s];
            const double best = std::min({r[0].wallMs(), r[1].wallMs(), r[2].wallMs()});
            const double glBest = std::min(r[kGlOnePass].wallMs(), r[kGlMultiPass].wallMs());
            std::cout << std::left << std::setw(12) << scenes[s].name << std::right << std::setw(11)
                      << best / glBest << "x" << std::setw(13) << r[0].wallMs() / r[kGlOnePass].wallMs()
                      << "x" << std::setw(15) << r[1].wallMs() / r[kGlMultiPass].wallMs() << "x"
                      << std::setw(15) << r[2].wallMs() / r[kGlMultiPass].wallMs() << "x\n";
        }
        const auto perStage = [&](std::size_t f) {
            return (settings[2][f].wallMs() - settings[0][f].wallMs()) /
                   3.0; // scenes: stage1, modulate2, chain4
        };
        std::cout << "per texture stage (fused, wall): texgraph " << perStage(0) << " ms, GL "
                  << perStage(kGlOnePass) << " ms, ratio " << perStage(0) / perStage(kGlOnePass) << "x\n";
        if (!bench.json.empty())
            program::writeLedger(bench.json, {{"device", context.capabilities().deviceName},
                                              {"size", size},
                                              {"rounds", rounds},
                                              {"frames", bench.frames},
                                              {"note", "GL has no GPU clock: its median_ms is its wall time"},
                                              {"results", results}});
    });
}
