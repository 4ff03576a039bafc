#include "bake/texel_lighting.hpp"

#include "bake/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace texgraph::lightmap {
namespace {

// The random streams of one texel: ambient occlusion's directions and the indirect light's paths.
constexpr std::uint64_t kAmbientStream = 0, kIndirectStream = 1;

} // namespace

TexelLighting::TexelLighting(const EmbreeScene& rays, const Scene& scene, const LightSet& lights,
                             const AmbientOcclusion& ambient, const IndirectLight& indirect)
    : rays_(rays), transport_(rays, scene, lights), ambient_(ambient), indirect_(indirect),
      aoDistance_(ambient.maxDistance > 0.0 ? ambient.maxDistance : std::max(rays.diagonal(), 1e-3)) {
    if (!transport_.indirectMatters(indirect_.bounces)) indirect_.samples = 0;
}

TexelEstimate TexelLighting::irradiance(const TexelSample& sample, RayCounts& counts) const {
    const SurfacePoint point{sample.position, sample.normal, sample.geometricNormal};
    TexelEstimate estimate;
    estimate.irradiance = transport_.punctual(point, counts);
    const glm::dvec3 origin = sample.position + rayOffset() * sample.geometricNormal;
    if (ambient_.samples > 0 && ambient_.irradiance > 0.0)
        estimate.irradiance +=
            ambient_.color * (ambient_.irradiance * ambientVisibility(sample, origin, counts));
    if (indirect_.samples <= 0) return estimate;

    SplitMix random = texelRandom(indirect_.seed, kIndirectStream, sample.atlas, sample.x, sample.y);
    SampleMean samples;
    for (int i = 0; i < indirect_.samples; ++i) {
        glm::dvec3 value =
            transport_.emitterSample(point, random, counts) + transport_.skySample(point, random, counts);
        // A cosine-weighted direction has density cos θ / π, so irradiance (∫ L cos θ dω) is π × the mean
        // radiance; directions behind the face bring nothing.
        const double u1 = random.uniform(), u2 = random.uniform();
        const glm::dvec3 direction = cosineDirection(sample.normal, u1, u2);
        if (glm::dot(direction, sample.geometricNormal) > 0.0)
            value += glm::pi<double>() *
                     transport_.pathRadiance(origin, direction,
                                             glm::dot(direction, sample.normal) * glm::one_over_pi<double>(),
                                             indirect_.bounces, random, counts);
        samples.add(value);
    }
    estimate.irradiance += samples.mean();
    estimate.variance = samples.varianceOfMean();
    return estimate;
}

double TexelLighting::ambientVisibility(const TexelSample& sample, const glm::dvec3& origin,
                                        RayCounts& counts) const {
    SplitMix random = texelRandom(ambient_.seed, kAmbientStream, sample.atlas, sample.x, sample.y);
    int open = 0;
    for (int i = 0; i < ambient_.samples; ++i) {
        const double u1 = random.uniform(), u2 = random.uniform();
        ++counts.occlusion;
        if (!rays_.occluded(origin, cosineDirection(sample.geometricNormal, u1, u2), aoDistance_)) ++open;
    }
    return static_cast<double>(open) / ambient_.samples;
}

} // namespace texgraph::lightmap
