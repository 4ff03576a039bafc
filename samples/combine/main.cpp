// texgraph-combine: GL_COMBINE (ARB_texture_env_combine / dot3) made visible, one tile per setting, 8
// columns. Row 1, the functions: stage 0 REPLACEs with a checker; stage 1 combines with Arg0 = TEXTURE
// (bricks), Arg1 = PREVIOUS, Arg2 = CONSTANT (alpha 0.5, INTERPOLATE's weight): REPLACE, MODULATE, ADD,
// ADD_SIGNED, INTERPOLATE, SUBTRACT, then DOT3_RGB / DOT3_RGBA of a normal map with the light vector in
// CONSTANT, modulated by TEXTURE0 in a third stage (bump lighting). The normal map is procedural: bricks
// whose faces face out and whose mortar is tilted (a stand-in for a real one; grey noise would be no normal
// at all). Row 2, MODULATE with Arg0's operand SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA
// (the bricks' mortar has alpha 0.2), then RGB_SCALE 1, 2, 4, and ADD_SIGNED with scale 2. Row 3, the
// sources: a three-stage chain (checker, MODULATE bricks, then noise) whose stage 2 REPLACEs with Arg0 =
// TEXTURE, TEXTURE0, TEXTURE1 (the crossbar), CONSTANT, PRIMARY_COLOR (the material) or PREVIOUS; then
// INTERPOLATE(TEXTURE0, TEXTURE1, TEXTURE) and MODULATE(PREVIOUS, CONSTANT). Alpha is kept at 1
// (COMBINE_ALPHA REPLACE of PREVIOUS) except in DOT3_RGBA, whose alpha is the dot product: the image is shown
// over a grey backdrop checker there.
#include "technique_sample.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_names.hpp"

#include <iostream>

using namespace texgraph;

namespace {

using S = SourceKind;
using O = Operand;
using F = CombineFunction;

Stage textured(ProceduralKind kind, int cells, glm::vec4 a, glm::vec4 b,
               ColorSpace space = ColorSpace::Srgb) {
    return Stage{
        .texture = {.procedural = {.kind = kind, .cells = cells, .colorA = a, .colorB = b, .seed = 9},
                    .colorSpace = space},
        .mode = EnvMode::Replace};
}
const Stage kChecker =
    textured(ProceduralKind::Checker, 4, {0.95f, 0.55f, 0.15f, 1}, {0.15f, 0.35f, 0.85f, 1});
const Stage kBricks = textured(ProceduralKind::Bricks, 6, {0.7f, 0.2f, 0.15f, 1}, {0.9f, 0.9f, 0.8f, 0.2f});
const Stage kNoise = textured(ProceduralKind::Noise, 3, {}, {}, ColorSpace::Linear);
// A normal map, read linearly: brick faces point straight out, (0, 0, 1); the mortar is tilted, (0, 0.7,
// 0.7).
const Stage kNormals =
    textured(ProceduralKind::Bricks, 6, {0.5f, 0.5f, 1, 1}, {0.5f, 0.85f, 0.85f, 1}, ColorSpace::Linear);

// `stage` in COMBINE mode with this RGB function and arguments; alpha passes PREVIOUS through.
Stage combined(Stage stage, F function, std::array<CombineSource, 3> sources, O operand0 = O::SrcColor,
               int scale = 1, glm::vec4 constant = {0.3f, 0.8f, 0.5f, 0.5f}) {
    stage.mode = EnvMode::Combine;
    stage.combine.rgb = {.function = function,
                         .sources = sources,
                         .operands = {operand0, O::SrcColor, O::SrcAlpha},
                         .scale = scale};
    stage.combine.alpha.function = F::Replace;
    stage.combine.alpha.sources[0] = {S::Previous};
    stage.constant = constant;
    return stage;
}

program::Tile tile(std::string label, std::vector<Stage> stages) {
    return {.label = label, .technique = {.name = label, .stages = std::move(stages)}};
}

// Composites the sheet over a 4-pixel grey checker and makes it opaque, so translucent results show.
void showAlpha(const std::string& path) {
    Image image = readImage(path, ColorSpace::Srgb);
    for (int y = 0; y < image.height && image.channels == 4; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float backdrop = srgbToLinear(((x / 4 + y / 4) % 2 == 0) ? 0.65f : 0.45f),
                        a = image.at(x, y, 3);
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = linearToSrgb(srgbToLinear(image.at(x, y, c)) * a + backdrop * (1.0f - a));
            image.at(x, y, 3) = 1.0f;
        }
    writeImage(path, image);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("COMBINE functions, operands, scales and sources, one tile each", "texgraph-combine");
    program::TechniqueSampleOptions options;
    options.size = "1024x384";
    program::addTechniqueSampleOptions(app, options, "out/combine.png");

    return program::run(app, argc, argv, [&] {
        const std::array<CombineSource, 3> standard{{{S::Texture}, {S::Previous}, {S::Constant}}};
        std::vector<program::Tile> tiles;
        for (const auto function : allCombineFunctions()) {
            if (combineFunctionInfo(function).readsImageLighting) continue; // glTF lighting: texgraph-view
            const std::string name = "function " + std::string(combineFunctionName(function));
            if (function == F::Dot3Rgb || function == F::Dot3Rgba) {
                // The light vector normalize(0.5, -0.3, 0.8), encoded as 0.5 + 0.5 * L.
                auto dot3 = combined(kNormals, function, {{{S::Texture}, {S::Constant}, {S::Constant}}},
                                     O::SrcColor, 1, {0.755f, 0.345f, 0.905f, 1.0f});
                tiles.push_back(tile(
                    name,
                    {kChecker, dot3,
                     combined(kNoise, F::Modulate, {{{S::Previous}, {S::TextureUnit, 0}, {S::Constant}}})}));
            } else {
                tiles.push_back(tile(name, {kChecker, combined(kBricks, function, standard)}));
            }
        }
        for (const auto operand : allOperands())
            tiles.push_back(tile("MODULATE, Arg0 operand " + std::string(operandName(operand)),
                                 {kChecker, combined(kBricks, F::Modulate, standard, operand)}));
        for (const int scale : {1, 2, 4})
            tiles.push_back(tile("MODULATE, RGB_SCALE " + std::to_string(scale),
                                 {kChecker, combined(kBricks, F::Modulate, standard, O::SrcColor, scale)}));
        tiles.push_back(tile("ADD_SIGNED, RGB_SCALE 2",
                             {kChecker, combined(kBricks, F::AddSigned, standard, O::SrcColor, 2)}));
        for (const CombineSource source :
             {CombineSource{S::Texture}, CombineSource{S::TextureUnit, 0}, CombineSource{S::TextureUnit, 1},
              CombineSource{S::Constant}, CombineSource{S::PrimaryColor}, CombineSource{S::Previous}}) {
            auto t = tile("stage 2 REPLACE, Arg0 " + std::string(combineSourceName(source)),
                          {kChecker, combined(kBricks, F::Modulate, standard),
                           combined(kNoise, F::Replace, {{source, {S::Previous}, {S::Constant}}})});
            t.technique.material.diffuse = {0.95f, 0.8f, 0.55f, 1.0f};
            tiles.push_back(std::move(t));
        }
        // The crossbar in a three-argument function: TEXTURE0 and TEXTURE1 interpolated by stage 2's noise.
        tiles.push_back(tile(
            "stage 2 INTERPOLATE TEXTURE0, TEXTURE1 by TEXTURE",
            {kChecker, combined(kBricks, F::Modulate, standard),
             combined(kNoise, F::Interpolate, {{{S::TextureUnit, 0}, {S::TextureUnit, 1}, {S::Texture}}})}));
        tiles.back().technique.stages[2].combine.rgb.operands[2] = O::SrcColor;
        tiles.push_back(
            tile("stage 2 MODULATE PREVIOUS, CONSTANT",
                 {kChecker, combined(kBricks, F::Modulate, standard),
                  combined(kNoise, F::Modulate, {{{S::Previous}, {S::Constant}, {S::Constant}}})}));

        std::cout << "texgraph-combine: tiles, left to right, top to bottom (8 per row):\n";
        for (std::size_t i = 0; i < tiles.size(); ++i)
            std::cout << "  row " << i / 8 + 1 << ", column " << i % 8 + 1 << ": " << tiles[i].label << "\n";
        const auto result = program::renderSheet(options, tiles, 8);
        showAlpha(options.out);
        std::cout << "texgraph-combine: wrote " << options.out << " (" << options.size << ", "
                  << result.plans.size() << " tiles; DOT3_RGBA's alpha shown over a grey checker)\n";
    });
}
