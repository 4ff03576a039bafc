// Light arriving at a surface point, piece by piece, for the bake's estimator and the path-traced
// reference: the punctual lights (a shadow ray each), one light sample of the emissive triangles (area
// lights, picked by power), the sky along a direction, and the radiance a diffuse path brings back.
#pragma once

#include "bake/embree_scene.hpp"
#include "bake/sampling.hpp"
#include "bake/sky_sampling.hpp"
#include "texgraph/lightmap_scene.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace texgraph::lightmap {

struct RayCounts {
    std::uint64_t shadow = 0;
    std::uint64_t occlusion = 0;
    std::uint64_t path = 0;
};

// A point of a one-sided surface: light from behind its face (geometricNormal) does not reach it.
struct SurfacePoint {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};          // shading normal: the cosine of received light
    glm::dvec3 geometricNormal{0.0, 0.0, 1.0}; // face normal: which side is the front
};

class LightTransport {
public:
    // Refers to all three; they must outlive it.
    LightTransport(const EmbreeScene& rays, const Scene& scene, const LightSet& lights);

    // How far rays start off the surface, along its face normal: enough to clear float rounding of the
    // surface itself (shadow acne), far below any texel.
    double rayOffset() const { return rayOffset_; }
    std::size_t emissiveTriangles() const { return emitters_.size(); }
    bool hasSky() const { return static_cast<bool>(lights_.sky.radiance) && lights_.sky.intensity > 0.0; }
    // Whether a path of `bounces` could bring back anything: a sky, emitters, or light and a surface that
    // reflects it.
    bool indirectMatters(int bounces) const;

    // Direct irradiance from the punctual lights, each shadowed by one ray.
    glm::dvec3 punctual(const SurfacePoint& point, RayCounts& counts) const;
    // The light-sampling half of a one-sample estimate of the direct irradiance from the emissive
    // triangles: a point drawn on one (chosen in proportion to its emitted power, uniformly over its area),
    // shadowed by one ray, weighted by the balance heuristic against cosine sampling, whose half
    // pathRadiance adds where a path hits an emitter. Near where two emitters meet (a corner of a glowing
    // room) light sampling alone has unbounded variance (1/d²); the weights keep each sample at most π × the
    // emitted radiance there.
    glm::dvec3 emitterSample(const SurfacePoint& point, SplitMix& random, RayCounts& counts) const;
    glm::dvec3 sky(const glm::dvec3& direction) const;
    // The light-sampling half of the sky's irradiance: a direction drawn by the sky's brightness
    // (SkySampler), shadowed by one ray, weighted by the balance heuristic against cosine sampling, whose
    // half pathRadiance adds where a path escapes.
    glm::dvec3 skySample(const SurfacePoint& point, SplitMix& random, RayCounts& counts) const;

    // The radiance arriving at `origin` along `direction`, drawn by cosine sampling with density
    // `cosineDensity` (cos θ / π): the sky if the ray escapes and an emitter's radiance where it hits one,
    // each weighted by the balance heuristic against skySample and emitterSample; off a surface, while
    // `bouncesLeft` > 0, its albedo times what lights it (punctual lights, one emitter and one sky sample,
    // over π, plus one further cosine-sampled path); nothing else past the last bounce or off a back face.
    glm::dvec3 pathRadiance(const glm::dvec3& origin, const glm::dvec3& direction, double cosineDensity,
                            int bouncesLeft, SplitMix& random, RayCounts& counts) const;
    // The same radiance *including* emission seen directly, with no light sampling of the emitters: the
    // path-traced reference's estimator (paths pick up emission only where they hit it).
    glm::dvec3 referenceRadiance(const glm::dvec3& origin, const glm::dvec3& direction, int bouncesLeft,
                                 SplitMix& random, RayCounts& counts) const;

private:
    struct Emitter {
        int mesh;
        glm::dvec3 corners[3];
        glm::dvec3 normal;
        double area;
    };
    // The density in solid angle at which emitterSample picks the point `distance` away on a triangle of
    // `mesh` seen at `cosEmitter` from its front.
    double emitterDensity(const SceneMesh& mesh, double distance, double cosEmitter) const;
    // The surface point a ray hit, on the side it came from, or false for a back face.
    bool hitPoint(const EmbreeScene::Hit& hit, const glm::dvec3& origin, const glm::dvec3& direction,
                  SurfacePoint& point) const;

    const EmbreeScene& rays_;
    const Scene& scene_;
    const LightSet& lights_;
    double rayOffset_;
    SkySampler skySampler_;
    std::vector<std::vector<glm::dvec3>> faceNormals_; // per mesh, per triangle (zero for degenerate ones)
    std::vector<Emitter> emitters_;
    std::vector<double> emitterCdf_; // cumulative power, normalized to end at 1
    double emittedPower_ = 0.0;
};

} // namespace texgraph::lightmap
