// A path-traced reference of the irradiance texgraph-bake stores, for measuring the bake's error: the same
// light (punctual lights, the sky, emissive surfaces, diffuse bounces by each mesh's albedo), estimated
// another way. Paths are cosine-sampled from the point and pick up emission only where they hit it, with no
// light sampling of the emitters and no weighting between strategies, so a mistake in the bake's light
// sampling or its weights shows as a difference that more samples do not remove. Punctual lights, which no
// ray can hit, are sampled by a shadow ray at every vertex, as in the bake.
#pragma once

#include "texgraph/lightmap_scene.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>

namespace texgraph::lightmap {

struct ReferenceEstimate {
    glm::dvec3 irradiance{0.0};
    double standardError = 0.0; // of the luminance, from the spread of the samples
};

class ReferenceIrradiance {
public:
    // Builds the ray-casting scene and keeps a copy of `scene`. Throws texgraph::Error for Embree failures.
    explicit ReferenceIrradiance(const Scene& scene);
    ReferenceIrradiance(ReferenceIrradiance&&) noexcept;
    ReferenceIrradiance& operator=(ReferenceIrradiance&&) noexcept;
    ~ReferenceIrradiance();

    // The irradiance at a point of a one-sided surface (as SurfaceIrradiance::at) with up to `bounces`
    // diffuse bounces, from `samples` paths drawn from `seed` and `stream` (callers pass the texel's index,
    // so that every point gets its own numbers). Thread-safe.
    ReferenceEstimate at(const glm::dvec3& position, const glm::dvec3& normal,
                         const glm::dvec3& geometricNormal, int bounces, int samples, std::uint32_t seed,
                         std::uint64_t stream) const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace texgraph::lightmap
