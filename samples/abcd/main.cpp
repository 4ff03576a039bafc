// texgraph-abcd: the lecture's question "can multi-pass rendering implement A*B + C*D using the framebuffer
// as intermediate storage?" answered by rendering it. The framebuffer alone cannot hold both products
// (blending combines one incoming term with one stored value), so the technique names an extra pass "cd" (C
// MODULATE D) whose result goes to an intermediate target, and the main chain is A (REPLACE), MODULATE B, ADD
// {pass: cd} - the structure of samples/techniques/extra_pass_ab_plus_cd.json, built here in C++.
// Three tiles side by side: the MULTIPASS render (always, whatever --form says, accumulating at the
// --intermediate precision), the MULTITEXTURE render (one fused pass), and |multipass - multitexture| x 16,
// so quantization is visible. Prints the largest difference (in 1/255 of the 8-bit sRGB output) and both
// plans, which name the intermediate targets and why each pass exists.
#include "caption.hpp"
#include "technique_sample.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace texgraph;

namespace {

Stage procedural(ProceduralKind kind, int cells, glm::vec4 a, glm::vec4 b, std::uint32_t seed,
                 BaseFormat format, EnvMode mode) {
    return Stage{
        .texture = {.procedural = {.kind = kind, .cells = cells, .colorA = a, .colorB = b, .seed = seed},
                    .baseFormat = format},
        .mode = mode};
}

Technique abPlusCd() {
    Stage cd{.texture = {.kind = TextureSource::Kind::Pass, .pass = "cd", .mipmaps = false},
             .sampler = SamplerDesc::nearest(Wrap::ClampToEdge),
             .mode = EnvMode::Add};
    cd.sampler.mipMode = MipMode::None;
    const glm::vec4 unused{1.0f};
    return Technique{
        .name = "extra_pass_ab_plus_cd",
        .stages = {procedural(ProceduralKind::Checker, 4, {0.8f, 0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, 0.8f, 1.0f},
                              1, BaseFormat::Rgba, EnvMode::Replace), // A
                   procedural(ProceduralKind::Noise, 4, unused, unused, 1, BaseFormat::Luminance,
                              EnvMode::Modulate), // B
                   cd},
        .passes = {ExtraPass{
            .name = "cd",
            .stages = {procedural(ProceduralKind::Bricks, 8, {0.3f, 0.3f, 0.0f, 1.0f},
                                  {0.0f, 0.0f, 0.0f, 1.0f}, 1, BaseFormat::Rgba, EnvMode::Replace), // C
                       procedural(ProceduralKind::Noise, 2, unused, unused, 8, BaseFormat::Luminance,
                                  EnvMode::Modulate)}}}}; // D
}

void paste(Image& sheet, const Image& tile, int x0) {
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x)
            for (int c = 0; c < 4; ++c)
                sheet.at(x0 + x, y, c) = tile.at(x, y, c);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("A*B + C*D by multi-pass (with an extra pass) and by multi-texture, and their difference",
                 "texgraph-abcd");
    program::TechniqueSampleOptions options;
    options.size = "768x256";
    program::addTechniqueSampleOptions(app, options, "out/abcd.png");

    return program::run(app, argc, argv, [&] {
        const auto x = options.size.find('x');
        const auto width = static_cast<std::uint32_t>(std::stoul(options.size.substr(0, x)));
        const auto height = static_cast<std::uint32_t>(std::stoul(options.size.substr(x + 1)));
        if (width < 3) throw Error("--size: the width must hold three tiles, got " + options.size);
        if (options.form != "multitexture")
            std::cout << "texgraph-abcd: --form " << options.form << " ignored: both forms are rendered\n";
        const auto intermediate = *intermediateFromName(options.intermediate);
        const Technique technique = abPlusCd();

        auto engine = program::createEngine(options.engine);
        const auto& context = engine->context();
        TechniqueRenderer renderer = engine->techniqueRenderer();
        const std::uint32_t tileWidth = width / 3;
        const RenderTarget target(context,
                                  {.width = tileWidth, .height = height, .format = TargetFormat::Rgba8Srgb});
        const GpuMesh quad(context, makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f)));
        const TechniqueDraw draw{.mesh = &quad};
        const TechniqueFrame frame{.camera = Camera::orthographicOverSquare(),
                                   .clearColor = {0.12f, 0.12f, 0.14f, 1.0f}};
        std::vector<Image> renders;
        for (const Form form : {Form::MultiPass, Form::MultiTexture}) {
            const Plan plan =
                compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
            renderer.render(plan, technique, std::span(&draw, 1), frame, target);
            renders.push_back(readback(context, target));
            std::cout << "---- plan, " << formName(form) << " (intermediate " << options.intermediate << ")\n"
                      << plan.text();
        }

        Image difference(static_cast<int>(tileWidth), static_cast<int>(height), 4, ColorSpace::Srgb,
                         Precision::U8);
        float largest = 0.0f;
        int atX = 0, atY = 0;
        for (int y = 0; y < difference.height; ++y)
            for (int x = 0; x < difference.width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const float d = std::abs(renders[0].at(x, y, c) - renders[1].at(x, y, c));
                    difference.at(x, y, c) = std::min(1.0f, 16.0f * d);
                    if (d > largest) largest = d, atX = x, atY = y;
                }
                difference.at(x, y, 3) = 1.0f;
            }
        Image sheet(static_cast<int>(width), static_cast<int>(height), 4, ColorSpace::Srgb, Precision::U8);
        for (std::size_t i = 3; i < sheet.pixels.size(); i += 4)
            sheet.pixels[i] = 1.0f; // columns past the three tiles (a width not divisible by 3) stay black
        for (int i = 0; i < 3; ++i)
            paste(sheet, i < 2 ? renders[static_cast<std::size_t>(i)] : difference,
                  i * static_cast<int>(tileWidth));
        const int w = static_cast<int>(tileWidth), h = static_cast<int>(height);
        program::drawCaption(sheet, 0, 0, w, h, "A*B + C*D: multi-pass, " + options.intermediate);
        program::drawCaption(sheet, w, 0, w, h, "A*B + C*D: multi-texture");
        program::drawCaption(sheet, 2 * w, 0, w, h,
                             "|difference| x16 (black: equal): max " +
                                 std::to_string(std::lround(largest * 255.0f)) + "/255");
        writeImage(options.out, sheet);
        std::cout << "texgraph-abcd: max difference multipass vs multitexture: "
                  << std::lround(largest * 255.0f) << "/255 (at pixel " << atX << ", " << atY
                  << "; intermediate " << options.intermediate << ")\n"
                  << "texgraph-abcd: wrote " << options.out << " (" << options.size
                  << "): MULTIPASS | MULTITEXTURE | difference x16\n";
    });
}
