// The technique's final blend (glBlendFunc with one factor pair for colour and alpha) in double precision.
#include "reference/reference_technique.hpp"
#include "texgraph/combine_table.hpp"

namespace texgraph {

glm::dvec4 referenceBlend(const Blending& blending, const glm::dvec4& source, const glm::dvec4& destination) {
    // The device clamps the blend constant to [0, 1] for normalized and float targets alike (the renderer
    // clamps it before vkCmdSetBlendConstants).
    const glm::dvec4 constant = glm::clamp(glm::dvec4(blending.constant), 0.0, 1.0);
    glm::dvec4 result;
    for (int c = 0; c < 4; ++c)
        result[c] =
            source[c] * blendFactorInfo(blending.source).evaluate(source, destination, constant, c) +
            destination[c] * blendFactorInfo(blending.destination).evaluate(source, destination, constant, c);
    return result;
}

} // namespace texgraph
