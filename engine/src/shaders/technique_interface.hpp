// C++ mirror of shaders/include/technique_interface.glsl.
#pragma once

#include <array>
#include <glm/glm.hpp>

namespace texgraph {

inline constexpr int kMaxStageSlots = 32;
inline constexpr int kFirstUnitBinding = 2;

struct FrameBlock {
    glm::mat4 viewProjection;
    glm::mat4 view;
    glm::vec4 eyePosition;
    glm::vec4 lightDirection;
    glm::vec4 lightColor;
    glm::vec4 ambientColor;
    glm::vec4 lightSpecular;
    glm::mat4 environmentFromWorld{1.0f};
    std::array<glm::vec4, 9> irradiance{};
    // x: prefiltered levels - 1, y: exposure, z: the environment's intensity
    glm::vec4 imageLighting{0.0f, 1.0f, 1.0f, 0.0f};
    std::array<glm::vec4, 4 * 8> punctual{}; // kMaxPunctualLights lights of four vec4
    glm::vec4 punctualCount{0.0f};
};

struct StageUniforms {
    glm::mat4 textureMatrix{1.0f};
    glm::vec4 constant{0.0f};
    std::array<glm::vec4, 4> planes{};
};

struct PassBlock {
    std::array<StageUniforms, kMaxStageSlots> stages{};
    glm::vec4 materialDiffuse{1.0f};
    glm::vec4 materialSpecular{0.0f};
    glm::vec4 alphaTest{0.0f};
    glm::vec4 bump{0.0f};         // x: the bump map's range (BumpMap::range)
    glm::vec4 displacement{0.0f}; // x: scale, y: tessellation level
};

struct TechniqueDrawBlock {
    glm::mat4 model;
};

static_assert(sizeof(StageUniforms) == 144);
static_assert(sizeof(FrameBlock) == 2 * 64 + 5 * 16 + 64 + 9 * 16 + 16 + 4 * 8 * 16 + 16);
static_assert(sizeof(PassBlock) == 144 * kMaxStageSlots + 80);

} // namespace texgraph
