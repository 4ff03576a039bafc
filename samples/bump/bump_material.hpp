// The bumped brick material of texgraph-bump and the demo: lit bricks (LIGHTING_PER_PIXEL) whose shading
// normal is bumped by SINE_BUMPS, and the same surface's shading normals as colour.
#pragma once

#include "texgraph/technique.hpp"

namespace texgraph::samples {

// `cells` periods of SINE_BUMPS across uv; a normal map made for `uvLength` world units per unit of u and v.
inline Technique bumpedBricks(BumpVariant variant, BumpStorage storage, float scale, int cells = 12,
                              float uvLength = 2.5f) {
    Technique lit{.name = "bumped bricks", .primary = PrimaryColor::LightingPerPixel};
    lit.material = {.diffuse = {0.9f, 0.85f, 0.8f, 1.0f}, .specular = {0.5f, 0.5f, 0.5f}, .shininess = 40.0f};
    Stage bricks;
    bricks.texture.procedural = {.kind = ProceduralKind::Bricks,
                                 .size = 256,
                                 .cells = 8,
                                 .colorA = {0.75f, 0.4f, 0.28f, 1.0f},
                                 .colorB = {0.85f, 0.82f, 0.75f, 1.0f}};
    bricks.texture.baseFormat = BaseFormat::Rgb;
    bricks.mode = EnvMode::Modulate;
    lit.stages = {bricks};
    lit.bump = {.variant = variant,
                .height = {.kind = TextureSource::Kind::Procedural,
                           .procedural = {.kind = ProceduralKind::SineBumps, .size = 256, .cells = cells},
                           .mipmaps = false},
                .sampler = SamplerDesc::bilinear(Wrap::Repeat),
                .scale = scale,
                .storage = storage,
                .normalMapUvLength = uvLength};
    return lit;
}

// The same surface, showing its shading normal (SURFACE_NORMAL) instead of lighting it.
inline Technique normalsOf(Technique technique) {
    technique.name = "bumped normals";
    technique.primary = PrimaryColor::SurfaceNormal;
    technique.stages[0].mode = EnvMode::Combine; // REPLACE by PRIMARY_COLOR: the normal as it is
    technique.stages[0].combine.rgb = {.function = CombineFunction::Replace,
                                       .sources = {{{SourceKind::PrimaryColor}}}};
    technique.stages[0].combine.alpha = {.function = CombineFunction::Replace,
                                         .sources = {{{SourceKind::PrimaryColor}}}};
    return technique;
}

} // namespace texgraph::samples
