// The technique's final blend (glBlendFunc with one factor pair for colour and alpha) in double precision.
#include "texgraph/reference_technique.hpp"

namespace texgraph {
namespace {

double blendFactor(BlendFactor factor, const glm::dvec4& source, const glm::dvec4& destination,
                   const glm::dvec4& constant, int channel) {
    switch (factor) {
    case BlendFactor::Zero:
        return 0.0;
    case BlendFactor::One:
        return 1.0;
    case BlendFactor::SrcColor:
        return source[channel];
    case BlendFactor::OneMinusSrcColor:
        return 1.0 - source[channel];
    case BlendFactor::DstColor:
        return destination[channel];
    case BlendFactor::OneMinusDstColor:
        return 1.0 - destination[channel];
    case BlendFactor::SrcAlpha:
        return source.a;
    case BlendFactor::OneMinusSrcAlpha:
        return 1.0 - source.a;
    case BlendFactor::DstAlpha:
        return destination.a;
    case BlendFactor::OneMinusDstAlpha:
        return 1.0 - destination.a;
    case BlendFactor::ConstantColor:
        return constant[channel];
    case BlendFactor::OneMinusConstantColor:
        return 1.0 - constant[channel];
    }
    return 1.0;
}

} // namespace

glm::dvec4 referenceBlend(const Blending& blending, const glm::dvec4& source, const glm::dvec4& destination) {
    // The device clamps the blend constant to [0, 1] for normalized and float targets alike (the renderer
    // clamps it before vkCmdSetBlendConstants).
    const glm::dvec4 constant = glm::clamp(glm::dvec4(blending.constant), 0.0, 1.0);
    glm::dvec4 result;
    for (int c = 0; c < 4; ++c)
        result[c] = source[c] * blendFactor(blending.source, source, destination, constant, c) +
                    destination[c] * blendFactor(blending.destination, source, destination, constant, c);
    return result;
}

} // namespace texgraph
