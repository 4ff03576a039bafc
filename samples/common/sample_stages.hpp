// Stages several samples build their techniques from, so each is written once.
#pragma once

#include "texgraph/technique.hpp"

namespace texgraph::program {

// A bricks colour texture (RGB), replacing PREVIOUS: the base of the light-mapped and Quake III materials.
inline Stage bricksBaseStage(glm::vec4 brick, glm::vec4 mortar) {
    Stage base;
    base.texture.procedural = {.kind = ProceduralKind::Bricks, .size = 256, .cells = 8, .colorA = brick, .colorB = mortar};
    base.texture.baseFormat = BaseFormat::Rgb;
    base.mode = EnvMode::Replace;
    return base;
}

// A light map: value noise on UV1 as linear luminance, clamped at the edges, modulating PREVIOUS.
inline Stage noiseLightMapStage() {
    Stage lightMap;
    lightMap.texture.procedural = {.kind = ProceduralKind::Noise, .size = 64, .cells = 2, .seed = 13};
    lightMap.texture.baseFormat = BaseFormat::Luminance;
    lightMap.texture.colorSpace = ColorSpace::Linear;
    lightMap.sampler.wrapU = lightMap.sampler.wrapV = Wrap::ClampToEdge;
    lightMap.texCoord.source = TexCoordSource::Uv1;
    lightMap.mode = EnvMode::Modulate;
    return lightMap;
}

} // namespace texgraph::program
