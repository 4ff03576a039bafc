#include "scenes.hpp"

namespace texbench {

using namespace texgraph;

namespace {

Stage stage(ProceduralTexture texture, EnvMode mode, BaseFormat format, SamplerDesc sampler) {
    Stage s{.sampler = sampler, .mode = mode};
    s.texture.procedural = texture;
    s.texture.baseFormat = format;
    s.texture.mipmaps = sampler.mipMode != MipMode::None;
    return s;
}

} // namespace

std::vector<Technique> glComparisonScenes() {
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
    Technique one{.name = "stage1", .stages = {bricks}};
    return {one, modulate, chain, abcd};
}

} // namespace texbench
