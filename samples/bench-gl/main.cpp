// texgraph-bench-gl: texgraph against OpenGL 1.x fixed function (OSMesa) on the same Mesa llvmpipe
// rasterizer. Three scenes on a quad at --size: two units (trilinear RGB x bilinear LUMINANCE, MODULATE), A*B
// + C*D (C*D a FRAMEBUFFER pass added with ONE, ONE: GL's multi-pass form, which the fused form folds into
// one shader) and a four-stage chain. In --rounds rounds, interleaved, each scene is timed --frames frames
// (after five warm-up frames) as texgraph MULTITEXTURE and MULTIPASS (RGBA8 intermediate), GPU and wall time,
// and as GL (wall time to glFinish; GL has no GPU clock here). Prints the medians over the rounds, the ratios
// texgraph / GL, and each texgraph form's error against GL's image (both RGBA8 UNORM); --json writes the
// same.
#include "bench_support.hpp"
#include "gl_oracle.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace {

using namespace texgraph;

Stage stage(ProceduralTexture texture, EnvMode mode, BaseFormat format, SamplerDesc sampler) {
    Stage s{.sampler = sampler, .mode = mode};
    s.texture.procedural = texture;
    s.texture.baseFormat = format;
    s.texture.mipmaps = sampler.mipMode != MipMode::None;
    return s;
}

std::vector<Technique> scenes() {
    using P = ProceduralKind;
    const SamplerDesc trilinear = SamplerDesc::trilinear(), bilinear = SamplerDesc::bilinear();
    const Stage bricks = stage({.kind = P::Bricks, .cells = 8, .colorA = {0.7f, 0.3f, 0.2f, 1}},
                               EnvMode::Replace, BaseFormat::Rgb, trilinear);
    const Stage noise = stage({.kind = P::Noise, .size = 128, .cells = 3, .seed = 7}, EnvMode::Modulate,
                              BaseFormat::Luminance, bilinear);
    Technique modulate{.name = "modulate2", .stages = {bricks, noise}};
    Technique abcd{.name = "ab_plus_cd", .stages = {bricks, noise}};
    abcd.passes = {
        {.name = "cd",
         .stages = {stage({.kind = P::Checker, .cells = 4, .colorA = {0.3f, 0.3f, 0, 1}}, EnvMode::Replace,
                          BaseFormat::Rgb, trilinear),
                    stage({.kind = P::Noise, .cells = 2, .seed = 8}, EnvMode::Modulate, BaseFormat::Luminance,
                          bilinear)},
         .target = PassTarget::Framebuffer,
         .blending = {.enable = true, .source = BlendFactor::One, .destination = BlendFactor::One}}};
    Technique chain{.name = "chain4",
                    .stages = {bricks, noise,
                               stage({.kind = P::Checker, .cells = 16, .colorA = {0.2f, 0.1f, 0, 1}},
                                     EnvMode::Add, BaseFormat::Rgb, trilinear),
                               stage({.kind = P::Checker, .cells = 4, .colorB = {0, 0, 0, 0}}, EnvMode::Decal,
                                     BaseFormat::Rgba, trilinear)}};
    return {modulate, abcd, chain};
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("texgraph against OpenGL fixed function (OSMesa) on the same rasterizer",
                 "texgraph-bench-gl");
    program::BenchOptions bench;
    std::string size = "512x512";
    int rounds = 3;
    app.add_option("--size", size, "Render size WxH")->capture_default_str()->check(program::sizeCheck());
    app.add_option("--rounds", rounds, "Interleaved rounds")->capture_default_str()->check(CLI::Range(1, 50));
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        if (!testing::glOracleAvailable()) throw Error(testing::kGlOracleMissing);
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
        const std::vector<Technique> techniques = scenes();
        struct Setting {
            std::vector<double> gpu, wall;
            program::ErrorStats error;
            std::size_t passes = 0;
        };
        // [scene][0: MULTITEXTURE, 1: MULTIPASS, 2: GL]
        std::vector<std::array<Setting, 3>> settings(techniques.size());
        for (int round = 0; round < rounds; ++round)
            for (std::size_t s = 0; s < techniques.size(); ++s) {
                const Technique& technique = techniques[s];
                const auto gl = testing::timeWithGl(technique, glScene, program::kWarmupFrames, bench.frames);
                settings[s][2].wall.push_back(median(gl.frameMs));
                for (int f = 0; f < 2; ++f) {
                    const Plan plan = compile(technique,
                                              {.form = f == 0 ? Form::MultiTexture : Form::MultiPass,
                                               .intermediate = IntermediatePrecision::Rgba8},
                                              context.capabilities());
                    const auto times = program::timeFrames(
                        context, static_cast<std::uint32_t>(plan.passes.size()), bench.frames,
                        [&](GpuTimer& timer) {
                            renderer.render(plan, technique, std::span(&draw, 1), frame, target, &timer);
                        });
                    Setting& setting = settings[s][static_cast<std::size_t>(f)];
                    setting.gpu.push_back(times.medianMs);
                    setting.wall.push_back(times.wallMedianMs);
                    setting.passes = plan.passes.size();
                    setting.error = program::compareImages(readback(context, target), gl.image, 4);
                }
            }
        std::cout << "texgraph-bench-gl on " << context.capabilities().deviceName << " and OSMesa, " << size
                  << ", medians of " << rounds << " interleaved rounds of " << bench.frames
                  << " frames; error /255 against GL's image\n\n"
                  << std::left << std::setw(12) << "scene" << std::setw(14) << "form" << std::right
                  << std::setw(7) << "passes" << std::setw(10) << "GPU ms" << std::setw(10) << "wall ms"
                  << std::setw(12) << "wall / GL" << std::setw(9) << "max" << std::setw(9) << "mean\n"
                  << std::fixed << std::setprecision(2);
        const char* forms[] = {"multitexture", "multipass", "gl"};
        nlohmann::json results = nlohmann::json::array();
        for (std::size_t s = 0; s < techniques.size(); ++s) {
            const double glMs = median(settings[s][2].wall);
            for (std::size_t f = 0; f < 3; ++f) {
                const Setting& setting = settings[s][f];
                const double wall = median(setting.wall);
                std::cout << std::left << std::setw(12) << techniques[s].name << std::setw(14) << forms[f]
                          << std::right;
                if (f == 2) // GL: wall time only
                    std::cout << std::setw(7) << "-" << std::setw(10) << "-";
                else
                    std::cout << std::setw(7) << setting.passes << std::setw(10) << median(setting.gpu);
                std::cout << std::setw(10) << wall << std::setw(11) << wall / glMs << "x";
                if (f < 2)
                    std::cout << std::setw(9) << setting.error.max255 << std::setw(9)
                              << setting.error.mean255;
                std::cout << "\n";
                results.push_back({{"technique", techniques[s].name},
                                   {"form", forms[f]},
                                   {"passes", setting.passes},
                                   {"gpu_median_ms", f == 2 ? 0.0 : median(setting.gpu)},
                                   {"wall_median_ms", wall},
                                   {"wall_over_gl", wall / glMs},
                                   {"max_error_vs_gl_255", setting.error.max255},
                                   {"mean_error_vs_gl_255", setting.error.mean255}});
            }
        }
        if (!bench.json.empty()) {
            program::writeLedger(bench.json, {{"device", context.capabilities().deviceName},
                                              {"size", size},
                                              {"rounds", rounds},
                                              {"frames", bench.frames},
                                              {"note", "wall / GL: medians of interleaved rounds; GL has "
                                                       "wall time only"},
                                              {"results", results}});
            std::cout << "wrote " << bench.json << "\n";
        }
    });
}
