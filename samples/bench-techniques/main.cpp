// texgraph-bench-techniques: the speed/accuracy trade of the two forms. For five techniques (2-stage
// MODULATE, A*B + C*D with an extra pass, the Quake III-style material, a DOT3 combine, a 4-unit chain) and
// each form x intermediate precision, the GPU frame time (GpuTimer around every pass, summed per frame,
// median of --frames frames after five warm-up frames) at --size on an RGBA32F target, and the error against
// the CPU reference (referenceTechniqueQuad; for MULTIPASS RGBA8 also against the reference quantized to 8
// bits per stage) measured on a smaller --error-size render of the same technique. MULTITEXTURE does not
// depend on the intermediate unless its plan splits, so it is measured once then. Prints a table and the
// multipass / multitexture time ratios; --json writes the same atomically.
#include "../quake3/quake3_material.hpp"
#include "bench_support.hpp"
#include "program.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/reference_quad.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

namespace {

using namespace texgraph;

Stage stage(ProceduralTexture texture, EnvMode mode, BaseFormat format = BaseFormat::Rgb) {
    Stage s;
    s.texture.procedural = texture;
    s.texture.baseFormat = format;
    s.mode = mode;
    return s;
}

std::vector<Technique> techniques() {
    using P = ProceduralKind;
    const ProceduralTexture checker{.kind = P::Checker, .cells = 8, .colorB = {0.2f, 0.3f, 0.6f, 1}};
    const ProceduralTexture noise{.kind = P::Noise, .size = 128, .cells = 3, .seed = 7};
    const ProceduralTexture bricks{.kind = P::Bricks, .cells = 8, .colorA = {0.7f, 0.3f, 0.2f, 1}};
    Technique modulate{.name = "modulate2",
                       .stages = {stage(checker, EnvMode::Modulate),
                                  stage(noise, EnvMode::Modulate, BaseFormat::Luminance)}};
    Technique abcd{
        .name = "ab_plus_cd",
        .stages = {stage(checker, EnvMode::Replace), stage(noise, EnvMode::Modulate, BaseFormat::Luminance),
                   Stage{.texture = {.kind = TextureSource::Kind::Pass, .pass = "cd", .mipmaps = false},
                         .sampler = SamplerDesc::nearest(Wrap::ClampToEdge),
                         .mode = EnvMode::Add}},
        .passes = {{.name = "cd",
                    .stages = {stage({.kind = P::Bricks, .colorA = {0.3f, 0.3f, 0, 1}}, EnvMode::Replace),
                               stage({.kind = P::Noise, .cells = 2, .seed = 8}, EnvMode::Modulate,
                                     BaseFormat::Luminance)}}}};
    abcd.stages[2].sampler.mipMode = MipMode::None;
    Stage dot3 = stage(noise, EnvMode::Combine);
    dot3.texture.colorSpace = ColorSpace::Linear;
    dot3.combine.rgb = {.function = CombineFunction::Dot3Rgb,
                        .sources = {{{SourceKind::Texture}, {SourceKind::Constant}, {SourceKind::Constant}}}};
    dot3.constant = {0.75f, 0.75f, 1.0f, 1.0f};
    Technique dot3Technique{.name = "dot3", .stages = {dot3, stage(bricks, EnvMode::Modulate)}};
    Technique chain{
        .name = "chain4",
        .stages = {stage(bricks, EnvMode::Replace), stage(noise, EnvMode::Modulate, BaseFormat::Luminance),
                   stage({.kind = P::Checker, .cells = 16, .colorA = {0.2f, 0.1f, 0, 1}}, EnvMode::Add),
                   stage({.kind = P::Checker, .cells = 4, .colorB = {0, 0, 0, 0}}, EnvMode::Decal,
                         BaseFormat::Rgba)}};
    return {modulate, abcd, samples::quake3Material(), dot3Technique, chain};
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Frame time and error of sample techniques in both forms and every intermediate",
                 "texgraph-bench-techniques");
    std::string size = "1024x1024";
    std::string errorSizeText = "256x256";
    program::BenchOptions bench;
    app.add_option("--size", size, "Timed render size WxH")
        ->capture_default_str()
        ->check(program::sizeCheck());
    app.add_option("--error-size", errorSizeText, "Square render compared with the CPU reference, WxH, W = H")
        ->capture_default_str()
        ->check(program::sizeCheck());
    program::addBenchOptions(app, bench);

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(size);
        const auto [errorSize, errorHeight] = program::parseSize(errorSizeText, "--error-size");
        if (errorSize != errorHeight || errorSize > 4096)
            throw CLI::ValidationError("--error-size", "must be square with sides at most 4096, got " + errorSizeText);
        auto engine = program::createEngine(bench.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const RenderTarget timed(context,
                                 {.width = width, .height = height, .format = TargetFormat::Rgba32F});
        const RenderTarget small(context,
                                 {.width = errorSize, .height = errorSize, .format = TargetFormat::Rgba32F});
        const GpuMesh quad(context, makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}));
        const TechniqueDraw draw{.mesh = &quad};
        const TechniqueFrame frame{.camera = Camera::orthographicOverSquare(), .clearColor = {0, 0, 0, 1}};
        const QuadView view{.size = errorSize};

        std::cout
            << "texgraph-bench-techniques on " << context.capabilities().deviceName << ": GPU time at "
            << size << " (RGBA32F target), median of " << bench.frames
            << " frames after five warm-up frames; error in "
            << "/255 against the CPU reference, measured on a " << errorSize << "x" << errorSize
            << " render of the same technique (q8: against the reference quantized to RGBA8 per stage)\n\n";
        std::cout << std::left << std::setw(12) << "technique" << std::setw(14) << "form" << std::setw(14)
                  << "intermediate" << std::right << std::setw(7) << "passes" << std::setw(11) << "ms"
                  << std::setw(10) << "max" << std::setw(10) << "mean" << std::setw(10) << "max q8"
                  << std::setw(10) << "mean q8\n";
        nlohmann::json results = nlohmann::json::array(), ratios = nlohmann::json::array();
        std::cout << std::fixed;
        for (const Technique& technique : techniques()) {
            const Image reference = referenceTechniqueQuad(technique, view);
            const Image quantized = referenceTechniqueQuad(technique, view, {.quantizeBits = 8});
            std::map<IntermediatePrecision, double> multiTextureMs;
            for (const Form form : {Form::MultiTexture, Form::MultiPass})
                for (const auto intermediate : {IntermediatePrecision::Rgba8, IntermediatePrecision::Rgba16F,
                                                IntermediatePrecision::Rgba32F}) {
                    const Plan plan = compile(technique, {.form = form, .intermediate = intermediate},
                                              context.capabilities());
                    const bool usesIntermediate =
                        plan.passes.size() > 1 ||
                        std::any_of(plan.passes.begin(), plan.passes.end(), [](const auto& p) {
                            return p.target != kOutputTarget || !p.reads.empty();
                        });
                    if (!usesIntermediate && intermediate != IntermediatePrecision::Rgba8)
                        continue; // measured
                    const auto times = program::timeFrames(
                        context, static_cast<std::uint32_t>(plan.passes.size()), bench.frames,
                        [&](GpuTimer& timer) {
                            renderer.render(plan, technique, std::span(&draw, 1), frame, timed, &timer);
                        });
                    const double ms = times.medianMs;
                    renderer.render(plan, technique, std::span(&draw, 1), frame, small);
                    const Image actual = readback(context, small);
                    const auto error = program::compareImages(actual, reference, 4);
                    const bool q8 = form == Form::MultiPass && intermediate == IntermediatePrecision::Rgba8;
                    const auto errorQ8 =
                        q8 ? program::compareImages(actual, quantized, 4) : program::ErrorStats{};
                    const std::string precision =
                        usesIntermediate ? std::string(intermediateName(intermediate)) : "-";
                    std::cout << std::left << std::setw(12) << technique.name << std::setw(14)
                              << formName(form) << std::setw(14) << precision << std::right << std::setw(7)
                              << plan.passes.size() << std::setprecision(3) << std::setw(11) << ms
                              << std::setprecision(3) << std::setw(10) << error.max255 << std::setw(10)
                              << error.mean255;
                    if (q8) std::cout << std::setw(10) << errorQ8.max255 << std::setw(10) << errorQ8.mean255;
                    std::cout << "\n";
                    nlohmann::json entry =
                        program::ledgerEntry(technique.name, std::string(formName(form)),
                                             usesIntermediate ? std::optional(precision) : std::nullopt,
                                             plan.passes.size(), times, error);
                    if (q8) {
                        entry["max_error_quantized_255"] = errorQ8.max255;
                        entry["mean_error_quantized_255"] = errorQ8.mean255;
                    }
                    results.push_back(entry);
                    if (form == Form::MultiTexture) { // a plan that does not split serves every intermediate
                        if (usesIntermediate)
                            multiTextureMs[intermediate] = ms;
                        else
                            multiTextureMs = {{IntermediatePrecision::Rgba8, ms},
                                              {IntermediatePrecision::Rgba16F, ms},
                                              {IntermediatePrecision::Rgba32F, ms}};
                    } else {
                        ratios.push_back(
                            {{"technique", technique.name},
                             {"intermediate", intermediateName(intermediate)},
                             {"multipass_over_multitexture", ms / multiTextureMs.at(intermediate)}});
                    }
                }
        }
        std::cout << "\nmultipass / multitexture time, same run:\n";
        for (const auto& ratio : ratios)
            std::cout << "  " << std::left << std::setw(12) << ratio["technique"].get<std::string>()
                      << std::setw(9) << ratio["intermediate"].get<std::string>() << std::right
                      << std::setprecision(2) << ratio["multipass_over_multitexture"].get<double>() << "x\n";
        if (!bench.json.empty()) {
            const nlohmann::json document{{"device", context.capabilities().deviceName},
                                          {"size", size},
                                          {"error_size", errorSizeText},
                                          {"frames", bench.frames},
                                          {"note", "time: GPU, RGBA32F target at size; error: /255 against "
                                                   "referenceTechniqueQuad on an error_size render"},
                                          {"results", results},
                                          {"ratios", ratios}};
            program::writeLedger(bench.json, document);
            std::cout << "wrote " << bench.json << "\n";
        }
    });
}
