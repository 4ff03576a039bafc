// Direct irradiance from one light at a surface point, before the cosine and shadowing.
#include "texgraph/lightmap_lights.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <limits>

namespace texgraph::lightmap {
namespace {

// A zero direction cannot be normalized; such a light points nowhere and lights nothing.
glm::dvec3 unitOrZero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

LightSample fromPosition(const glm::dvec3& lightPosition, const glm::dvec3& point, double minimumDistance) {
    LightSample sample;
    const glm::dvec3 offset = lightPosition - point;
    sample.distance = glm::length(offset);
    if (!(sample.distance > minimumDistance)) { // also NaN: no light, rather than inf or NaN in a texel
        sample.distance = 0.0;
        return sample;
    }
    sample.towardsLight = offset / sample.distance;
    return sample;
}

} // namespace

double spotAttenuation(const SpotLight& spot, double cosAngle) {
    const double cosOuter = std::cos(glm::radians(spot.outerConeDegrees));
    const double cosInner = std::cos(glm::radians(std::min(spot.innerConeDegrees, spot.outerConeDegrees)));
    // Equal cones: a hard edge, where KHR_lights_punctual's 1 / (cosInner - cosOuter) would divide by zero.
    if (cosInner - cosOuter < 1e-9) return cosAngle >= cosOuter ? 1.0 : 0.0;
    const double ramp = std::clamp((cosAngle - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
    return ramp * ramp;
}

LightSample sampleLight(const Light& light, const glm::dvec3& point, double minimumDistance) {
    if (const auto* pointLight = std::get_if<PointLight>(&light)) {
        LightSample sample = fromPosition(pointLight->position, point, minimumDistance);
        if (sample.distance > 0.0)
            sample.normalIrradiance =
                pointLight->color * (pointLight->intensity / (sample.distance * sample.distance));
        return sample;
    }
    if (const auto* spot = std::get_if<SpotLight>(&light)) {
        LightSample sample = fromPosition(spot->position, point, minimumDistance);
        const glm::dvec3 axis = unitOrZero(spot->direction);
        if (sample.distance > 0.0 && axis != glm::dvec3(0.0)) {
            const double cone = spotAttenuation(*spot, glm::dot(-sample.towardsLight, axis));
            sample.normalIrradiance =
                spot->color * (spot->intensity * cone / (sample.distance * sample.distance));
        }
        return sample;
    }
    const auto& directional = std::get<DirectionalLight>(light);
    LightSample sample;
    sample.distance = std::numeric_limits<double>::infinity();
    sample.towardsLight = -unitOrZero(directional.direction);
    if (sample.towardsLight != glm::dvec3(0.0))
        sample.normalIrradiance = directional.color * directional.irradiance;
    return sample;
}

} // namespace texgraph::lightmap
