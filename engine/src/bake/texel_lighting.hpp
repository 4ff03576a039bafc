// The illumination at one surface point: direct diffuse irradiance from each light, each shadowed by one
// ray, plus the ambient term weighted by ambient occlusion, plus the indirect light (sky, emissive
// surfaces, bounces) by Monte Carlo, with the spread of its samples.
#pragma once

#include "bake/embree_scene.hpp"
#include "bake/light_transport.hpp"
#include "bake/texel_raster.hpp"
#include "texgraph/lightmap_lights.hpp"

#include <glm/glm.hpp>

namespace texgraph::lightmap {

struct IndirectLight {
    int bounces = 0;
    int samples = 0; // 0: none
    std::uint32_t seed = 1;
};

struct TexelEstimate {
    glm::dvec3 irradiance{0.0};
    double variance = 0.0; // of the estimate's luminance (the samples' variance over their count)
};

class TexelLighting {
public:
    // Refers to the scene, its rays and the lights; they must outlive it.
    TexelLighting(const EmbreeScene& rays, const Scene& scene, const LightSet& lights,
                  const AmbientOcclusion& ambient, const IndirectLight& indirect);

    TexelEstimate irradiance(const TexelSample& sample, RayCounts& counts) const;
    double rayOffset() const { return transport_.rayOffset(); }
    std::size_t emissiveTriangles() const { return transport_.emissiveTriangles(); }
    // Whether the indirect light is sampled at all (see BakeOptions).
    bool samplesIndirect() const { return indirect_.samples > 0; }

private:
    double ambientVisibility(const TexelSample& sample, const glm::dvec3& origin, RayCounts& counts) const;

    const EmbreeScene& rays_;
    LightTransport transport_;
    AmbientOcclusion ambient_;
    IndirectLight indirect_;
    double aoDistance_;
};

} // namespace texgraph::lightmap
