// C++ mirror of shaders/include/view_interface.glsl. Only vec4 and mat4 members, so std140 and the C++
// layout agree without padding.
#pragma once

#include <array>
#include <glm/glm.hpp>

namespace texgraph {

struct ViewFrameBlock {
    glm::mat4 viewProjection;
    glm::vec4 eyePosition;
    std::array<glm::vec4, 9> irradiance;
    glm::vec4 lightDirection;
    glm::vec4 lightColor;
    glm::vec4 ambientColor;
    glm::vec4 params; // levels - 1, exposure, debug view
};

struct ViewMaterialBlock {
    glm::vec4 baseColorFactor;
    glm::vec4 emissive;
    glm::vec4 factors; // metallic, roughness, normal scale, occlusion strength
    glm::vec4 alpha;   // cutoff
    std::array<glm::vec4, 2> texCoordSets;
    std::array<glm::vec4, 10> transforms;
};

struct ViewDrawBlock {
    glm::mat4 model;
};

static_assert(sizeof(ViewFrameBlock) == 64 + 16 * 14);
static_assert(sizeof(ViewMaterialBlock) == 256);
static_assert(sizeof(ViewDrawBlock) == 64);

} // namespace texgraph
