// The light a light map stores, evaluated at any surface point instead of at texel centres: direct diffuse
// irradiance from every light of a scene, shadowed by ray casting against the scene's own triangles, exactly
// as the bake computes it for a texel. It is the per-pixel lighting a light map approximates, so the error a
// light map's resolution adds is measured against it. Neither ambient occlusion nor the indirect light
// (sky, emitters, bounces) is included: the bake draws their rays per texel, and a point has no texel; the
// path-traced reference (lightmap_reference.hpp) estimates them at any point.
#pragma once

#include "texgraph/lightmap_scene.hpp"

#include <glm/glm.hpp>
#include <memory>

namespace texgraph::lightmap {

class SurfaceIrradiance {
public:
    // Builds the ray-casting scene of `scene`'s meshes and keeps a copy of its lights. Throws
    // texgraph::Error for Embree failures.
    explicit SurfaceIrradiance(const Scene& scene);
    SurfaceIrradiance(SurfaceIrradiance&&) noexcept;
    SurfaceIrradiance& operator=(SurfaceIrradiance&&) noexcept;
    ~SurfaceIrradiance();

    // The irradiance (linear RGB) at `position` on a one-sided surface whose face normal is
    // `geometricNormal` and whose shading normal is `normal` (both unit length). Thread-safe.
    glm::dvec3 at(const glm::dvec3& position, const glm::dvec3& normal,
                  const glm::dvec3& geometricNormal) const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace texgraph::lightmap
