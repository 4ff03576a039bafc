// Tone curves: how linear light, brighter than 1 where a lit stage made it so (ValueRange::Unbounded), is
// brought into the [0, 1] an 8-bit picture shows. One table, each curve once in GLSL
// (shaders/include/tone_map.glsl, what the device applies) and once here in double precision (its twin,
// what tests hold the device to). Exposure is not part of a curve: the scene is drawn at its exposure first.
//   none     clamped to [0, 1], as fixed function's values always are;
//   neutral  Khronos PBR Neutral (the glTF Sample Viewer's default): base colours up to 0.8 are kept, less a
//            0.04 offset that the toe takes back, and highlights compress towards white;
//   aces     the RRT + ODT fit of ACES by Stephen Hill with the 1 / 0.6 exposure boost, as three.js's
//            ACESFilmicToneMapping;
//   agx      AgX, in Rec. 2020 with its log2 encoding over [-12.47393, 4.026069] EV and the polynomial
//            sigmoid, as three.js's AgXToneMapping.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string_view>

namespace texgraph {

enum class ToneMapper { None, Neutral, Aces, Agx };

struct ToneMapperInfo {
    ToneMapper mapper;
    std::string_view name;  // "none", "neutral", "aces", "agx": the command line's and the window's names
    std::string_view title; // what a panel or caption shows
    int glslIndex;          // TONE_MAPPER in tone_map.glsl
    glm::dvec3 (*apply)(const glm::dvec3& linear);
};

std::span<const ToneMapperInfo> toneMappers();
const ToneMapperInfo& toneMapperInfo(ToneMapper mapper);
std::optional<ToneMapper> toneMapperFromName(std::string_view name);

// The curve applied to one linear colour (negative components count as 0); the result is in [0, 1].
glm::dvec3 toneMap(ToneMapper mapper, const glm::dvec3& linear);

} // namespace texgraph
