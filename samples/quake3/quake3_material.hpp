// A many-stage material in the spirit of Quake III's shader stages, as one technique (shared by
// texgraph-quake3 and texgraph-bench-techniques): base texture, light map, specular, emissive glow, fog and a
// screen flash.
#pragma once

#include "sample_stages.hpp"
#include "texgraph/technique.hpp"

namespace texgraph::samples {

// COMBINE_RGB = function(sources) with COMBINE_ALPHA = REPLACE(PREVIOUS), so alpha stays the base's.
inline Combine combineRgb(CombineFunction function, std::array<CombineSource, 3> sources,
                          std::array<Operand, 3> operands = {Operand::SrcColor, Operand::SrcColor,
                                                             Operand::SrcAlpha}) {
    Combine combine;
    combine.rgb = {.function = function, .sources = sources, .operands = operands};
    combine.alpha.function = CombineFunction::Replace;
    combine.alpha.sources[0] = {SourceKind::Previous};
    return combine;
}

inline Technique quake3Material() {
    using K = SourceKind;
    Technique technique;
    technique.name = "quake3";
    // 0. Base texture: bricks.
    const Stage base = program::bricksBaseStage({0.72f, 0.36f, 0.22f, 1.0f}, {0.62f, 0.6f, 0.55f, 1.0f});
    // 1. Light map: value noise on UV1, linear luminance, MODULATE.
    const Stage lightMap = program::noiseLightMapStage();
    // 2. Specular: a gloss map (bright bricks, dull mortar) times a constant highlight colour, made by
    //    COMBINE MODULATE in an extra pass and ADDed here.
    Stage gloss;
    gloss.texture.procedural = {.kind = ProceduralKind::Bricks,
                                .size = 256,
                                .cells = 8,
                                .colorA = {1.0f, 1.0f, 1.0f, 1.0f},
                                .colorB = {0.0f, 0.0f, 0.0f, 1.0f}};
    gloss.texture.baseFormat = BaseFormat::Luminance;
    gloss.texture.colorSpace = ColorSpace::Linear;
    gloss.mode = EnvMode::Combine;
    gloss.combine = combineRgb(CombineFunction::Modulate, {{{K::Texture}, {K::Constant}, {K::Constant}}});
    gloss.constant = {0.14f, 0.13f, 0.1f, 1.0f};
    technique.passes = {{.name = "specular", .stages = {gloss}}};
    Stage specular;
    specular.texture = {.kind = TextureSource::Kind::Pass, .pass = "specular", .mipmaps = false};
    specular.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
    specular.sampler.mipMode = MipMode::None;
    specular.mode = EnvMode::Add;
    // 3. Emissive: a small glowing checker, a sixth of the quad wide, black outside (CLAMP_TO_BORDER).
    Stage glow;
    glow.texture.procedural = {.kind = ProceduralKind::Checker,
                               .size = 64,
                               .cells = 4,
                               .colorA = {1.0f, 0.3f, 0.01f, 1.0f},
                               .colorB = {0.03f, 0.004f, 0.0f, 1.0f}};
    glow.texture.baseFormat = BaseFormat::Rgb;
    glow.texture.colorSpace = ColorSpace::Linear; // emission in linear units
    glow.sampler.wrapU = glow.sampler.wrapV = Wrap::ClampToBorder;
    glow.textureMatrix = textureMatrixFrom({-1.5f, 1.5f}, {6.0f, 6.0f}, 0.0f); // centred at uv (0.75, 0.25)
    glow.mode = EnvMode::Add;
    // 4. Fog: INTERPOLATE towards the constant fog colour by a texture's alpha: a 2x2-texel ALPHA checker,
    //    bilinear, read down one column, makes a gradient from clear at the top to 0.6 at the bottom.
    Stage fog;
    fog.texture.procedural = {.kind = ProceduralKind::Checker,
                              .size = 2,
                              .cells = 2,
                              .colorA = {0.0f, 0.0f, 0.0f, 0.0f},
                              .colorB = {0.0f, 0.0f, 0.0f, 0.6f}};
    fog.texture.baseFormat = BaseFormat::Alpha;
    fog.texture.colorSpace = ColorSpace::Linear;
    fog.texture.mipmaps = false;
    fog.sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
    fog.textureMatrix = textureMatrixFrom({-0.25f, 0.0f}, {0.0f, 0.5f}, 0.0f); // s = 1/4, t = v / 2 + 1/4
    fog.mode = EnvMode::Combine;
    fog.combine = combineRgb(CombineFunction::Interpolate, {{{K::Constant}, {K::Previous}, {K::Texture}}},
                             {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha});
    fog.constant = {0.45f, 0.5f, 0.6f, 1.0f};
    // 5. Screen flash: ADD a constant.
    Stage flash;
    flash.mode = EnvMode::Combine;
    flash.combine = combineRgb(CombineFunction::Add, {{{K::Constant}, {K::Previous}, {K::Constant}}});
    flash.constant = {0.06f, 0.03f, 0.0f, 0.0f};
    technique.stages = {base, lightMap, specular, glow, fog, flash};
    return technique;
}

} // namespace texgraph::samples
