#include "bake/embree_scene.hpp"
#include "bake/light_transport.hpp"
#include "bake/sampling.hpp"
#include "texgraph/lightmap_reference.hpp"

#include <algorithm>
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
    glm::dvec3 sum(0.0);
    double sumLuminance = 0.0, sumSquares = 0.0;
    for (int i = 0; i < samples; ++i) {
        const double u1 = random.uniform(), u2 = random.uniform();
        const glm::dvec3 direction = cosineDirection(normal, u1, u2);
        glm::dvec3 value(0.0);
        if (glm::dot(direction, geometricNormal) > 0.0)
            value =
                glm::pi<double>() * transport.referenceRadiance(origin, direction, bounces, random, counts);
        sum += value;
        const double y = luminance(value);
        sumLuminance += y;
        sumSquares += y * y;
    }
    const double n = samples;
    estimate.irradiance += sum / n;
    if (samples > 1) {
        const double mean = sumLuminance / n;
        estimate.standardError = std::sqrt(std::max(0.0, (sumSquares - n * mean * mean) / (n - 1.0)) / n);
    }
    return estimate;
}

} // namespace texgraph::lightmap
