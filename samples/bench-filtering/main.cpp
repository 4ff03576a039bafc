// texgraph-bench-filtering: what texture filtering costs and how far each filter is from the picture the
// texture should make, measured in one run. A textured ground plane seen at a grazing angle to its far edge
// (minified ever more steeply up the image, and a silhouette against the sky) with every filter: nearest and
// bilinear without a mip chain, nearest and bilinear with the nearest level, trilinear, and trilinear with
// anisotropy 2 to 16 where the device has it; trilinear again with 4x MSAA. There is no closed form for the
// integral of a texture over a pixel's footprint, so the reference is the plane rendered with the most
// accurate setting (trilinear, the device's largest anisotropy, RGBA32F) at 4x the width and height and
// averaged over each 4x4 block. Error in 1/255 of linear values (max, RMS; texgraph-bench adds PSNR), time
// the GPU median of --frames frames and the wall clock around them. --json writes the ledger.
#include "bench_support.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <cstdio>

using namespace texgraph;

namespace {

struct Setting {
    const char* filter; // the ledger's name
    SamplerDesc sampler;
    bool mips = true;
    std::uint32_t samples = 1;
};

SamplerDesc sampler(Filter filter, MipMode mips, float anisotropy = 1.0f) {
    return {.magFilter = filter, .minFilter = filter, .mipMode = mips, .maxAnisotropy = anisotropy};
}

// Value noise in colour over bricks would alias in every way there is; bricks alone keep straight mortar
// lines that run into the distance, where aliasing and blur both show.
Technique groundTechnique(const Setting& setting) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Procedural,
                     .procedural = {.kind = ProceduralKind::Bricks,
                                    .size = 512,
                                    .cells = 16,
                                    .colorA = {0.75f, 0.3f, 0.2f, 1.0f},
                                    .colorB = {0.9f, 0.88f, 0.8f, 1.0f}},
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = setting.mips};
    stage.sampler = setting.sampler;
    stage.mode = EnvMode::Replace;
    return {.name = "filtering ground", .stages = {stage}};
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Texture filters, mip chains, anisotropy and MSAA on a plane at a grazing angle: time and "
                 "error against a 4x4-supersampled render",
                 "texgraph-bench-filtering");
    program::RenderSizes sizes{.size = "512x256", .errorSize = "256x128"};
    program::BenchOptions bench;
    program::addRenderSizeOptions(app, sizes, "Render compared with the 4x4-supersampled reference");
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(sizes.size);
        const auto [errorWidth, errorHeight] = program::parseSize(sizes.errorSize);
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        // 40 x 40 units of ground, the texture repeated 20 times across, from 1 unit above its near edge.
        const GpuMesh ground(context, makePlane(20.0f, glm::vec2(0.0f), glm::vec2(20.0f)));
        const TechniqueDraw draw{.mesh = &ground};
        const TechniqueFrame frame{
            .camera = {.eye = {0.0f, -21.0f, 1.0f}, .target = {0.0f, 0.0f, -0.6f}, .fovYDegrees = 40.0f},
            .clearColor = {0.55f, 0.7f, 0.9f, 1.0f}};
        auto render = [&](const Technique& technique, const RenderTarget& target, GpuTimer* timer) {
            const Plan plan = compile(technique, {.form = Form::MultiTexture}, context.capabilities());
            renderer.render(plan, technique, std::span(&draw, 1), frame, target, timer);
            return plan.passes.size();
        };

        const float anisotropy = context.capabilities().maxSamplerAnisotropy;
        std::vector<Setting> settings{{"nearest", sampler(Filter::Nearest, MipMode::None), false},
                                      {"bilinear", sampler(Filter::Linear, MipMode::None), false},
                                      {"nearest", sampler(Filter::Nearest, MipMode::Nearest)},
                                      {"bilinear", sampler(Filter::Linear, MipMode::Nearest)},
                                      {"trilinear", sampler(Filter::Linear, MipMode::Linear)}};
        for (const float a : {2.0f, 4.0f, 8.0f, 16.0f})
            if (a <= anisotropy)
                settings.push_back({"trilinear", sampler(Filter::Linear, MipMode::Linear, a)});
        settings.push_back({"trilinear", sampler(Filter::Linear, MipMode::Linear), true, 4});

        constexpr int kSupersample = 4;
        const Setting best{"trilinear", sampler(Filter::Linear, MipMode::Linear, anisotropy)};
        const RenderTarget large(context, {.width = errorWidth * kSupersample,
                                           .height = errorHeight * kSupersample,
                                           .format = TargetFormat::Rgba32F});
        render(groundTechnique(best), large, nullptr);
        const Image reference = program::boxDownsample(readback(context, large), kSupersample);

        std::printf("texgraph-bench-filtering on %s: GPU time at %s (median of %d frames after five warm-up "
                    "frames), error at %s in 1/255 against the 4x4-supersampled render (trilinear, "
                    "anisotropy %g)\n\n",
                    context.capabilities().deviceName.c_str(), sizes.size.c_str(), bench.frames,
                    sizes.errorSize.c_str(), anisotropy);
        if (anisotropy < 2.0f) std::printf("the device has no anisotropic filtering: not measured\n\n");
        std::printf("%-10s %-8s %-5s %-7s %10s %10s %9s %9s\n", "filter", "mips", "aniso", "samples",
                    "GPU ms", "wall ms", "max", "rms");
        nlohmann::json results = nlohmann::json::array();
        for (const Setting& setting : settings) {
            const Technique technique = groundTechnique(setting);
            const char* mips = !setting.mips                                 ? "off"
                               : setting.sampler.mipMode == MipMode::Nearest ? "nearest"
                                                                             : "linear";
            const RenderTarget timed(context, {.width = width,
                                               .height = height,
                                               .format = TargetFormat::Rgba16F,
                                               .samples = setting.samples});
            std::size_t passes = 0;
            const auto times = program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) {
                passes = render(technique, timed, &timer);
            });
            const RenderTarget compared(context, {.width = errorWidth,
                                                  .height = errorHeight,
                                                  .format = TargetFormat::Rgba32F,
                                                  .samples = setting.samples});
            render(technique, compared, nullptr);
            const auto error = program::compareImages(readback(context, compared), reference, 3);
            std::printf("%-10s %-8s %-5g %-7u %10.3f %10.3f %9.2f %9.3f\n", setting.filter, mips,
                        setting.sampler.maxAnisotropy, setting.samples, times.medianMs, times.wallMedianMs,
                        error.max255, error.rms255);
            nlohmann::json entry =
                program::ledgerEntry("filtering_ground", "multitexture", std::nullopt, passes, times, error);
            entry["knob"] = "filter";
            entry["filter"] = setting.filter;
            entry["mips"] = mips;
            entry["anisotropy"] = setting.sampler.maxAnisotropy;
            entry["msaa_samples"] = setting.samples;
            results.push_back(entry);
        }
        program::writeLedger(bench, context, sizes,
                             {{"max_anisotropy", anisotropy},
                              {"note", "error: /255 of linear values against the 4x4-supersampled render "
                                       "with trilinear filtering and the device's largest anisotropy; "
                                       "time: GPU median and wall clock"},
                              {"results", results}});
    });
}
