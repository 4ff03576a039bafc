// texgraph-texenv: the glTexEnv table made visible. Every TEXTURE_ENV_MODE (rows: REPLACE, MODULATE, DECAL,
// BLEND, ADD) meets every base format (columns: ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA).
// Stage 0 REPLACEs with a colourful checker whose blue squares are translucent (alpha 0.3); stage 1 applies
// the mode under test with a coarser, rotated checker of that base format whose purple squares have alpha
// 0.25, and a green constant colour for BLEND. DECAL is defined in GL for RGB and RGBA only: the other four
// cells are striped and listed, not drawn. The image is shown over a grey backdrop checker so that alpha is
// visible in any viewer (the pixels are composited, "over", and written opaque).
#include "technique_sample.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_names.hpp"

#include <iostream>

using namespace texgraph;

namespace {

Technique envTechnique(EnvMode mode, BaseFormat format) {
    const Stage base{.texture = {.procedural = {.kind = ProceduralKind::Checker,
                                                .cells = 8,
                                                .colorA = {0.95f, 0.45f, 0.1f, 1.0f},
                                                .colorB = {0.1f, 0.35f, 0.95f, 0.3f}},
                                 .baseFormat = BaseFormat::Rgba},
                     .mode = EnvMode::Replace};
    const Stage tested{.texture = {.procedural = {.kind = ProceduralKind::Checker,
                                                  .cells = 3,
                                                  .colorA = {1.0f, 0.9f, 0.3f, 1.0f},
                                                  .colorB = {0.45f, 0.1f, 0.6f, 0.25f}},
                                   .baseFormat = format},
                       .textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {1.0f, 1.0f}, 30.0f),
                       .mode = mode,
                       .constant = {0.1f, 0.85f, 0.35f, 0.7f}};
    return Technique{.name =
                         std::string(envModeName(mode)) + " x " + std::string(baseFormatInfo(format).name),
                     .stages = {base, tested}};
}

// Composites the sheet over a 4-pixel grey checker and makes it opaque, so translucent results show.
void showAlpha(const std::string& path) {
    Image image = readImage(path, ColorSpace::Srgb);
    if (image.channels != 4) return;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float backdrop = ((x / 4 + y / 4) % 2 == 0) ? 0.65f : 0.45f; // encoded grey
            const float a = image.at(x, y, 3);
            for (int c = 0; c < 3; ++c) // "over" in linear light, re-encoded
                image.at(x, y, c) =
                    linearToSrgb(srgbToLinear(image.at(x, y, c)) * a + srgbToLinear(backdrop) * (1.0f - a));
            image.at(x, y, 3) = 1.0f;
        }
    writeImage(path, image);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Every TEXTURE_ENV_MODE on every base format, as a 5x6 contact sheet", "texgraph-texenv");
    texgraph::program::TechniqueSampleOptions options;
    options.size = "768x640";
    texgraph::program::addTechniqueSampleOptions(app, options, "out/texenv.png");

    return texgraph::program::run(app, argc, argv, [&] {
        const EnvMode modes[] = {EnvMode::Replace, EnvMode::Modulate, EnvMode::Decal, EnvMode::Blend,
                                 EnvMode::Add};
        const BaseFormat formats[] = {
            BaseFormat::Alpha,     BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
            BaseFormat::Intensity, BaseFormat::Rgb,       BaseFormat::Rgba};
        std::vector<texgraph::program::Tile> tiles;
        for (const auto mode : modes)
            for (const auto format : formats) {
                auto technique = envTechnique(mode, format);
                tiles.push_back({.label = technique.name, .technique = std::move(technique)});
            }

        std::cout << "texgraph-texenv: rows (stage 1 TEXTURE_ENV_MODE):";
        for (const auto mode : modes)
            std::cout << " " << envModeName(mode);
        std::cout << "\nsample_texenv: columns (stage 1 base format):";
        for (const auto format : formats)
            std::cout << " " << baseFormatInfo(format).name;
        std::cout << "\n";

        const auto result = texgraph::program::renderSheet(options, tiles, 6);
        showAlpha(options.out);
        std::cout << "texgraph-texenv: wrote " << options.out << " (" << options.size << ", "
                  << result.plans.size() << " cells drawn, " << result.marked.size()
                  << " undefined), shown over a grey checker where alpha < 1\n";
    });
}
