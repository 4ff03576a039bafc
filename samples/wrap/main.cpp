// texgraph-wrap: the lecture's "what happens outside the 0-1 range?" for the four wrap modes, as a 2x2 grid
// (REPEAT, MIRRORED_REPEAT / CLAMP_TO_EDGE, CLAMP_TO_BORDER) over texture coordinates in [-1, 2], so the
// texture's own square is the middle ninth of each tile. The texture is a 4x4 checker (cream and blue)
// modulated by value noise: the noise has no symmetry, so MIRRORED_REPEAT's flips are plain to see (and the
// checker shows two like squares meeting at each mirror line), CLAMP_TO_EDGE smears the edge texels
// outwards, and CLAMP_TO_BORDER shows orange outside (the noise stage's border is white, so it keeps the
// orange). Both stages use the same wrap mode and a NEAREST filter (no mips: --size magnifies or minifies
// without blurring what the wrap mode does at a seam).
#include "technique_sample.hpp"
#include "texgraph/technique_names.hpp"

#include <iostream>

using namespace texgraph;

namespace {

Technique wrapTechnique(Wrap wrap) {
    SamplerDesc sampler = SamplerDesc::nearest(wrap);
    sampler.mipMode = MipMode::None;
    Stage checker{.texture = {.procedural = {.kind = ProceduralKind::Checker,
                                             .size = 64,
                                             .cells = 4,
                                             .colorA = {0.95f, 0.9f, 0.75f, 1.0f},
                                             .colorB = {0.15f, 0.3f, 0.7f, 1.0f}},
                              .baseFormat = BaseFormat::Rgb,
                              .mipmaps = false},
                  .sampler = sampler,
                  .mode = EnvMode::Replace};
    checker.sampler.borderColor = {1.0f, 0.25f, 0.0f, 1.0f}; // orange (linear)
    Stage noise{.texture = {.procedural = {.kind = ProceduralKind::Noise, .size = 64, .cells = 2, .seed = 5},
                            .baseFormat = BaseFormat::Luminance,
                            .mipmaps = false},
                .sampler = sampler,
                .mode = EnvMode::Modulate};
    noise.sampler.borderColor = {1.0f, 1.0f, 1.0f, 1.0f};
    return Technique{.name = std::string(wrapName(wrap)), .stages = {checker, noise}};
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("The four wrap modes over texture coordinates in [-1, 2]", "texgraph-wrap");
    program::TechniqueSampleOptions options;
    program::addTechniqueSampleOptions(app, options, "out/wrap.png");
    double uvOffset = 0.0;
    app.add_option("--uv-offset", uvOffset,
                   "Added to every texture coordinate: far from 0 the coordinates are rebased unless "
                   "--no-rebase")
        ->capture_default_str();

    return program::run(app, argc, argv, [&] {
        std::vector<program::Tile> tiles;
        for (const Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder})
            tiles.push_back({.label = std::string(wrapName(wrap)),
                             .technique = wrapTechnique(wrap),
                             .uvMin = glm::vec2(static_cast<float>(uvOffset - 1.0)),
                             .uvMax = glm::vec2(static_cast<float>(uvOffset + 2.0))});

        std::cout
            << "texgraph-wrap: uv from -1 (top left) to 2 (bottom right); filter NEAREST, no mipmaps;"
               " CLAMP_TO_BORDER border colour orange (linear 1, 0.25, 0, 1)\n"
               "texgraph-wrap: top row REPEAT, MIRRORED_REPEAT; bottom row CLAMP_TO_EDGE, CLAMP_TO_BORDER\n";
        const auto result = program::renderSheet(options, tiles, 2);
        std::cout << "texgraph-wrap: wrote " << options.out << " (" << options.size << ", "
                  << result.plans.size() << " tiles)\n";
    });
}
