// The tone curves' double-precision twins (tone_map.hpp); shaders/include/tone_map.glsl is the device's.
#include "texgraph/tone_map.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace texgraph {
namespace {

glm::dvec3 saturate(const glm::dvec3& v) {
    return glm::clamp(v, 0.0, 1.0);
}

glm::dvec3 clampOnly(const glm::dvec3& linear) {
    return saturate(linear);
}

// Khronos PBR Neutral, from the specification's description of its three parts: the toe's offset, the
// highlight compression above 0.76 and the desaturation towards white of what was compressed.
glm::dvec3 neutral(const glm::dvec3& linear) {
    constexpr double startCompression = 0.8 - 0.04, desaturation = 0.15;
    glm::dvec3 color = glm::max(linear, 0.0);
    const double lowest = std::min({color.r, color.g, color.b});
    const double offset = lowest < 0.08 ? lowest - 6.25 * lowest * lowest : 0.04;
    color -= offset;
    const double peak = std::max({color.r, color.g, color.b});
    if (peak < startCompression) return saturate(color);
    constexpr double d = 1.0 - startCompression;
    const double newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    const double g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return saturate(glm::mix(color, glm::dvec3(newPeak), g));
}

// glm's matrices are column-major: each dvec3 below is a column, as GLSL's mat3 constructor takes them.
glm::dvec3 aces(const glm::dvec3& linear) {
    const glm::dmat3 input(glm::dvec3(0.59719, 0.07600, 0.02840), glm::dvec3(0.35458, 0.90834, 0.13383),
                           glm::dvec3(0.04823, 0.01566, 0.83777));
    const glm::dmat3 output(glm::dvec3(1.60475, -0.10208, -0.00327), glm::dvec3(-0.53108, 1.10813, -0.07276),
                            glm::dvec3(-0.07367, -0.00605, 1.07602));
    const glm::dvec3 v = input * (glm::max(linear, 0.0) / 0.6);
    const glm::dvec3 a = v * (v + 0.0245786) - 0.000090537;
    const glm::dvec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return saturate(output * (a / b));
}

glm::dvec3 agxContrast(const glm::dvec3& x) {
    const glm::dvec3 x2 = x * x, x4 = x2 * x2;
    return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
}

glm::dvec3 agx(const glm::dvec3& linear) {
    // Rec. 2020 to sRGB primaries (ITU-R BT.2407), given by rows there: transposed into columns.
    const glm::dmat3 rec2020ToSrgb =
        glm::transpose(glm::dmat3(glm::dvec3(1.6605, -0.5876, -0.0728), glm::dvec3(-0.1246, 1.1329, -0.0083),
                                  glm::dvec3(-0.0182, -0.1006, 1.1187)));
    const glm::dmat3 inset(glm::dvec3(0.856627153315983, 0.137318972929847, 0.11189821299995),
                           glm::dvec3(0.0951212405381588, 0.761241990602591, 0.0767994186031903),
                           glm::dvec3(0.0482516061458583, 0.101439036467562, 0.811302368396859));
    const glm::dmat3 outsetInverse(glm::dvec3(0.899796955911611, 0.11142098895748, 0.11142098895748),
                                   glm::dvec3(0.0871996192028351, 0.875575586156966, 0.0871996192028349),
                                   glm::dvec3(0.013003424885555, 0.0130034248855548, 0.801379391839686));
    constexpr double minEv = -12.47393, maxEv = 4.026069;
    glm::dvec3 v = glm::max(glm::inverse(rec2020ToSrgb) * glm::max(linear, 0.0), 0.0);
    v = glm::max(inset * v, 1e-10);
    v = glm::clamp((glm::log2(v) - minEv) / (maxEv - minEv), 0.0, 1.0);
    v = glm::inverse(outsetInverse) * agxContrast(v);
    v = glm::pow(glm::max(v, 0.0), glm::dvec3(2.2));
    return saturate(rec2020ToSrgb * v);
}

constexpr ToneMapperInfo kToneMappers[] = {
    {ToneMapper::None, "none", "none (clamped)", 0, clampOnly},
    {ToneMapper::Neutral, "neutral", "Khronos PBR Neutral", 1, neutral},
    {ToneMapper::Aces, "aces", "ACES filmic (Hill)", 2, aces},
    {ToneMapper::Agx, "agx", "AgX", 3, agx},
};

} // namespace

std::span<const ToneMapperInfo> toneMappers() {
    return kToneMappers;
}

const ToneMapperInfo& toneMapperInfo(ToneMapper mapper) {
    for (const auto& info : kToneMappers)
        if (info.mapper == mapper) return info;
    throw Error("unknown tone mapper " + std::to_string(static_cast<int>(mapper)));
}

std::optional<ToneMapper> toneMapperFromName(std::string_view name) {
    for (const auto& info : kToneMappers)
        if (info.name == name) return info.mapper;
    return std::nullopt;
}

glm::dvec3 toneMap(ToneMapper mapper, const glm::dvec3& linear) {
    return toneMapperInfo(mapper).apply(linear);
}

} // namespace texgraph
