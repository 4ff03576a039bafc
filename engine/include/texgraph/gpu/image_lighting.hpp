// Image-based lighting on the device (image_lighting.hpp's pieces uploaded): the prefiltered cube with one
// level per roughness, the directional-albedo table and the nine irradiance coefficients. What the glTF
// viewer's shading and techniques' METALLIC_ROUGHNESS combine function read. Move-only.
#pragma once

#include "texgraph/gpu/texture.hpp"
#include "texgraph/image_lighting.hpp"

#include <array>
#include <glm/glm.hpp>

namespace texgraph {

class Context;

class GpuImageLighting {
public:
    GpuImageLighting(const Context& context, const PrefilteredEnvironment& environment);

    const Texture& prefiltered() const { return prefiltered_; }
    const Texture& albedoTable() const { return albedoTable_; }
    const std::array<glm::vec3, 9>& irradiance() const { return irradiance_; }
    int levelCount() const { return levelCount_; }

private:
    Texture prefiltered_;
    Texture albedoTable_;
    std::array<glm::vec3, 9> irradiance_{};
    int levelCount_ = 1;
};

} // namespace texgraph
