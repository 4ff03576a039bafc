#include "bake/texel_lighting.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace texgraph::lightmap {
namespace {

// SplitMix64: a tiny, well-mixed generator; seeded per texel, the samples do not depend on thread order.
struct SplitMix {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)
};

// Cosine-weighted direction about `normal` (Malley's method: uniform on the disc, lifted to the hemisphere).
glm::dvec3 cosineDirection(const glm::dvec3& normal, double u1, double u2) {
    const glm::dvec3 helper = std::abs(normal.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 tangent = glm::normalize(glm::cross(helper, normal));
    const glm::dvec3 bitangent = glm::cross(normal, tangent);
    const double radius = std::sqrt(u1), angle = glm::two_pi<double>() * u2;
    return radius * std::cos(angle) * tangent + radius * std::sin(angle) * bitangent +
           std::sqrt(std::max(0.0, 1.0 - u1)) * normal;
}

} // namespace

TexelLighting::TexelLighting(const EmbreeScene& scene, const LightSet& lights,
                             const AmbientOcclusion& ambient)
    : scene_(scene), lights_(lights), ambient_(ambient),
      // 1e-4 of the scene's size is hundreds of float steps at its coordinates, and far below a texel.
      rayOffset_(1e-4 * std::max(scene.diagonal(), 1e-3)),
      aoDistance_(ambient.maxDistance > 0.0 ? ambient.maxDistance : std::max(scene.diagonal(), 1e-3)) {}

glm::dvec3 TexelLighting::irradiance(const TexelSample& sample, RayCounts& counts) const {
    const glm::dvec3 origin = sample.position + rayOffset_ * sample.geometricNormal;
    glm::dvec3 total(0.0);
    for (const Light& light : lights_.lights) {
        const LightSample toLight = sampleLight(light, sample.position, rayOffset_);
        if (toLight.normalIrradiance == glm::dvec3(0.0)) continue;
        // Light-map surfaces are one-sided: a light behind the face lights nothing, whatever the
        // interpolated normal says.
        if (glm::dot(sample.geometricNormal, toLight.towardsLight) <= 0.0) continue;
        const double cosine = glm::dot(sample.normal, toLight.towardsLight);
        if (cosine <= 0.0) continue;
        ++counts.shadow;
        const double tFar =
            std::isinf(toLight.distance) ? toLight.distance : toLight.distance - 2.0 * rayOffset_;
        if (tFar > 0.0 && scene_.occluded(origin, toLight.towardsLight, tFar)) continue;
        total += toLight.normalIrradiance * cosine;
    }
    if (ambient_.samples > 0 && ambient_.irradiance > 0.0)
        total += ambient_.color * (ambient_.irradiance * ambientVisibility(sample, origin, counts));
    return total;
}

double TexelLighting::ambientVisibility(const TexelSample& sample, const glm::dvec3& origin,
                                        RayCounts& counts) const {
    const std::uint64_t texel = (static_cast<std::uint64_t>(sample.atlas) << 32) |
                                (static_cast<std::uint64_t>(sample.y) << 16) |
                                static_cast<std::uint64_t>(sample.x);
    SplitMix random{(static_cast<std::uint64_t>(ambient_.seed) * 0x9e3779b97f4a7c15ull) ^ texel};
    random.next();
    int open = 0;
    for (int i = 0; i < ambient_.samples; ++i) {
        const double u1 = random.uniform(), u2 = random.uniform();
        ++counts.occlusion;
        if (!scene_.occluded(origin, cosineDirection(sample.geometricNormal, u1, u2), aoDistance_)) ++open;
    }
    return static_cast<double>(open) / ambient_.samples;
}

} // namespace texgraph::lightmap
