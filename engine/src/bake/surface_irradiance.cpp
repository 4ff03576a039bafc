#include "bake/embree_scene.hpp"
#include "bake/texel_lighting.hpp"
#include "texgraph/lightmap_irradiance.hpp"

namespace texgraph::lightmap {

// TexelLighting refers to the scene and the lights, so they live here, at a stable address.
struct SurfaceIrradiance::State {
    EmbreeDevice device;
    Scene scene;
    EmbreeScene rays;
    TexelLighting lighting;

    explicit State(const Scene& source)
        : scene(source), rays(device, scene),
          lighting(rays, scene, scene.lights, AmbientOcclusion{.samples = 0}, IndirectLight{}) {}
};

SurfaceIrradiance::SurfaceIrradiance(const Scene& scene) : state_(std::make_unique<State>(scene)) {}
SurfaceIrradiance::SurfaceIrradiance(SurfaceIrradiance&&) noexcept = default;
SurfaceIrradiance& SurfaceIrradiance::operator=(SurfaceIrradiance&&) noexcept = default;
SurfaceIrradiance::~SurfaceIrradiance() = default;

glm::dvec3 SurfaceIrradiance::at(const glm::dvec3& position, const glm::dvec3& normal,
                                 const glm::dvec3& geometricNormal) const {
    RayCounts counts;
    return state_->lighting
        .irradiance({.position = position, .normal = normal, .geometricNormal = geometricNormal}, counts)
        .irradiance;
}

} // namespace texgraph::lightmap
