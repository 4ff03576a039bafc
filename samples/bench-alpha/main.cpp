// texgraph-bench-alpha: what the ways of using a tree's alpha cost and how close each comes to the tree's
// true silhouette, measured in one run. The forest of texgraph-alphatest, drawn back to front, with the alpha
// test, alpha blending, or alpha-to-coverage; single-sample or 4x MSAA; plain or coverage-preserving mip
// maps. The reference is the alpha test on the full-resolution texture (no mip maps) rendered at 4x the width
// and height into RGBA32F and averaged over each 4x4 block: the share of every pixel that the cut-out tree
// covers. Error in 1/255 of linear values (RGBA16F targets), GPU time the median of --frames frames. Also the
// tree texture's coverage per mip level with both kinds of mip maps. --json writes the ledger.
#include "alpha_forest.hpp"
#include "bench_support.hpp"
#include "texgraph/gpu/draw_order.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/mipmap.hpp"

#include <cstdio>

using namespace texgraph;

namespace {

struct Setting {
    program::AlphaUse use;
    std::uint32_t samples;
    MipAlpha mips;
};

const char* useName(program::AlphaUse use) {
    switch (use) {
    case program::AlphaUse::Test:
        return "test";
    case program::AlphaUse::Blend:
        return "blend";
    case program::AlphaUse::Coverage:
        return "coverage";
    case program::AlphaUse::Sharpened:
        return "sharpened";
    }
    return "?";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app(
        "Alpha test, blending and alpha-to-coverage, with plain or coverage-preserving mip maps: time "
        "and error",
        "texgraph-bench-alpha");
    std::string size = "768x512";
    program::BenchOptions bench;
    app.add_option("--size", size, "Render size WxH")->capture_default_str()->check(program::sizeCheck());
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(size);
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const program::Forest forest = program::makeForest();
        const GpuMesh quad(context, makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f)));
        std::vector<TechniqueDraw> draws;
        for (const auto& model : forest.models)
            draws.push_back({.mesh = &quad, .model = model});
        // Back to front, so that blending is right; the other uses do not depend on the order.
        std::vector<TechniqueDraw> sorted;
        for (const std::size_t index : backToFrontOrder(draws, forest.camera))
            sorted.push_back(draws[index]);
        const TechniqueFrame frame{.camera = forest.camera, .clearColor = {0.62f, 0.75f, 0.88f, 1.0f}};
        auto renderOnce = [&](const Technique& technique, const RenderTarget& target, GpuTimer* timer) {
            const Plan plan = compile(technique, {.form = Form::MultiTexture}, context.capabilities());
            renderer.render(plan, technique, sorted, frame, target, timer);
            return plan.passes.size();
        };

        constexpr int kSupersample = 4;
        Technique truth = program::treeTechnique(program::AlphaUse::Test, MipAlpha::Plain);
        truth.stages[0].texture.mipmaps = false;
        truth.stages[0].sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
        const RenderTarget large(context, {.width = width * kSupersample,
                                           .height = height * kSupersample,
                                           .format = TargetFormat::Rgba32F});
        renderOnce(truth, large, nullptr);
        const Image reference = program::boxDownsample(readback(context, large), kSupersample);

        std::printf("texgraph-bench-alpha on %s at %s: GPU time median of %d frames after five warm-up "
                    "frames; error in "
                    "1/255 against the 4x4-supersampled alpha test on the full-resolution texture\n\n",
                    context.capabilities().deviceName.c_str(), size.c_str(), bench.frames);
        std::printf("%-10s %-8s %-10s %10s %9s %9s %9s\n", "alpha", "samples", "mips", "ms", "max", "mean",
                    "rms");
        nlohmann::json results = nlohmann::json::array();
        const Setting settings[] = {{program::AlphaUse::Test, 1, MipAlpha::Plain},
                                    {program::AlphaUse::Test, 1, MipAlpha::PreserveCoverage},
                                    {program::AlphaUse::Test, 4, MipAlpha::Plain},
                                    {program::AlphaUse::Coverage, 4, MipAlpha::Plain},
                                    {program::AlphaUse::Coverage, 4, MipAlpha::PreserveCoverage},
                                    {program::AlphaUse::Sharpened, 4, MipAlpha::Plain},
                                    {program::AlphaUse::Sharpened, 4, MipAlpha::PreserveCoverage},
                                    {program::AlphaUse::Blend, 1, MipAlpha::Plain},
                                    {program::AlphaUse::Blend, 1, MipAlpha::PreserveCoverage},
                                    {program::AlphaUse::Blend, 4, MipAlpha::Plain}};
        for (const Setting& setting : settings) {
            const Technique technique = program::treeTechnique(setting.use, setting.mips);
            const RenderTarget target(context, {.width = width,
                                                .height = height,
                                                .format = TargetFormat::Rgba16F,
                                                .samples = setting.samples});
            std::size_t passes = 0;
            const auto times = program::timeFrames(context, 1, bench.frames, [&](GpuTimer& timer) {
                passes = renderOnce(technique, target, &timer);
            });
            const auto error = program::compareImages(readback(context, target), reference, 3);
            const char* mips = setting.mips == MipAlpha::Plain ? "plain" : "coverage";
            std::printf("%-10s %-8u %-10s %10.3f %9.2f %9.3f %9.3f\n", useName(setting.use), setting.samples,
                        mips, times.medianMs, error.max255, error.mean255, error.rms255);
            nlohmann::json entry = program::ledgerEntry(std::string("alpha_") + useName(setting.use),
                                                        "multitexture", std::nullopt, passes, times, error);
            entry["knob"] = "msaa_and_mips";
            entry["msaa_samples"] = setting.samples;
            entry["mips"] = mips;
            results.push_back(entry);
        }

        const Image tree = loadTextureSourceImage(program::treeTexture(MipAlpha::Plain), {});
        const auto plain = alphaCoveragePerLevel(generateMipChain(tree), program::kTreeCutoff);
        const auto preserving =
            alphaCoveragePerLevel(generateMipChain(tree, {.alpha = MipAlpha::PreserveCoverage,
                                                          .coverageCutoff = program::kTreeCutoff}),
                                  program::kTreeCutoff);
        std::printf("\ncoverage per mip level (texels with alpha > %.1f), plain | preserving:\n",
                    program::kTreeCutoff);
        for (std::size_t level = 0; level < plain.size(); ++level)
            std::printf("  level %zu: %5.1f%% | %5.1f%%\n", level, 100.0 * plain[level],
                        100.0 * preserving[level]);
        if (!bench.json.empty()) {
            program::writeLedger(
                bench.json, {{"device", context.capabilities().deviceName},
                             {"size", size},
                             {"frames", bench.frames},
                             {"note", "error: /255 of linear RGBA16F values against the 4x4-supersampled "
                                      "RGBA32F alpha test without mip maps; time: GPU median and wall clock"},
                             {"coverage_per_level", {{"plain", plain}, {"preserving", preserving}}},
                             {"results", results}});
            std::printf("wrote %s\n", bench.json.c_str());
        }
    });
}
