#include "bake/embree_scene.hpp"
#include "bake/light_transport.hpp"
#include "bake/sampling.hpp"
#include "texgraph/lightmap_reference.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace texgraph::lightmap {

// LightTransport refers to the scene, its rays and the lights, so they live here, at a stable address.
struct ReferenceIrradiance::State {
    EmbreeDevice device;
    Scene scene;
    EmbreeScene rays;
    LightTransport transport;

    explicit State(const Scene& source)
        : scene(source), rays(device, scene), transport(rays, scene, scene.lights) {}
};

ReferenceIrradiance::ReferenceIrradiance(const Scene& scene) : state_(std::make_unique<State>(scene)) {}
ReferenceIrradiance::ReferenceIrradiance(ReferenceIrradiance&&) noexcept = default;
ReferenceIrradiance& ReferenceIrradiance::operator=(ReferenceIrradiance&&) noexcept = default;
ReferenceIrradiance::~ReferenceIrradiance() = default;

ReferenceEstimate ReferenceIrradiance::at(const glm::dvec3& position, const glm::dvec3& normal,
                                          const glm::dvec3& geometricNormal, int bounces, int samples,
                                          std::uint32_t seed, std::uint64_t stream) const {
    const LightTransport& transport = state_->transport;
    RayCounts counts;
    const SurfacePoint point{position, normal, geometricNormal};
    ReferenceEstimate estimate;
    estimate.irradiance = transport.punctual(point, counts);
    if (samples <= 0) return estimate;
    // Its own stream of numbers, apart from any the bake draws for a texel.
    SplitMix random{(static_cast<std::uint64_t>(seed) * 0xd1b54a32d192ed03ull) ^
                    (stream * 0x9e3779b97f4a7c15ull)};
    random.next();
    const glm::dvec3 origin = position + transport.rayOffset() * geometricNormal;
    SampleMean paths;
    for (int i = 0; i < samples; ++i) {
        const double u1 = random.uniform(), u2 = random.uniform();
        const glm::dvec3 direction = cosineDirection(normal, u1, u2);
        glm::dvec3 value(0.0);
        if (glm::dot(direction, geometricNormal) > 0.0)
            value =
                glm::pi<double>() * transport.referenceRadiance(origin, direction, bounces, random, counts);
        paths.add(value);
    }
    estimate.irradiance += paths.mean();
    estimate.standardError = std::sqrt(paths.varianceOfMean());
    return estimate;
}

} // namespace texgraph::lightmap
