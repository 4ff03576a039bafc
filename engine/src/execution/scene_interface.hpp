// C++ mirror of shaders/include/scene_interface.glsl. Only vec4 and mat4 members, so std140 and the C++
// layout agree without padding.
#pragma once

#include <glm/glm.hpp>

namespace texgraph {

struct SceneBlock {
    glm::mat4 viewProjection;
    glm::vec4 eyePosition;
    glm::vec4 lightDirection;
    glm::vec4 lightColor;
    glm::vec4 ambientColor;
};

struct DrawBlock {
    glm::mat4 model;
    glm::vec4 uvTransform; // xy scale, zw offset
    glm::vec4 material;    // x specular strength, y shininess
};

static_assert(sizeof(SceneBlock) == 128);
static_assert(sizeof(DrawBlock) == 96); // within the 128 bytes every Vulkan device allows

} // namespace texgraph
