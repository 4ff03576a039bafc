// The illumination at one surface point: direct diffuse irradiance from each light, each shadowed by one
// ray, plus the ambient term weighted by ambient occlusion.
#pragma once

#include "bake/embree_scene.hpp"
#include "bake/texel_raster.hpp"
#include "texgraph/lightmap_lights.hpp"

#include <cstdint>
#include <glm/glm.hpp>

namespace texgraph::lightmap {

struct RayCounts {
    std::uint64_t shadow = 0;
    std::uint64_t occlusion = 0;
};

class TexelLighting {
public:
    TexelLighting(const EmbreeScene& scene, const LightSet& lights, const AmbientOcclusion& ambient);

    glm::dvec3 irradiance(const TexelSample& sample, RayCounts& counts) const;
    // How far rays start off the surface, along its face normal: enough to clear float rounding of the
    // surface itself (shadow acne), far below any texel.
    double rayOffset() const { return rayOffset_; }

private:
    double ambientVisibility(const TexelSample& sample, const glm::dvec3& origin, RayCounts& counts) const;

    const EmbreeScene& scene_;
    const LightSet& lights_;
    AmbientOcclusion ambient_;
    double rayOffset_;
    double aoDistance_;
};

} // namespace texgraph::lightmap
