// The lights a light map is baked from, and the direct irradiance each delivers to a surface point. Units
// are radiometric and linear: a point or spot light's intensity I is radiant intensity (W/sr, or candela as
// glTF's KHR_lights_punctual gives it), a directional light's E0 is the irradiance on a surface facing it
// (W/m², or lux). A texel stores irradiance E: I·cosθ/d² for a point light, E0·cosθ for a directional one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace texgraph::lightmap {

// The luminance of linear RGB (Rec. 709 weights): how the bake weighs light when it picks emitters and sky
// directions and measures its noise.
inline double luminance(const glm::dvec3& rgb) {
    return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
}

struct PointLight {
    glm::dvec3 position{0.0};
    glm::dvec3 color{1.0}; // linear RGB weights of the intensity
    double intensity = 1.0;
};

// A point light limited to a cone. Inside innerConeDegrees (the half-angle from `direction`) it is a point
// light; between the inner and outer half-angles it fades as KHR_lights_punctual defines it, with the
// square of a ramp that is linear in cos(angle); outside the outer cone it is dark.
struct SpotLight {
    glm::dvec3 position{0.0};
    glm::dvec3 direction{0.0, -1.0, 0.0}; // where the cone points; normalized when used
    double innerConeDegrees = 0.0;
    double outerConeDegrees = 45.0;
    glm::dvec3 color{1.0};
    double intensity = 1.0;
};

// Light from far away (the sun): parallel rays travelling along `direction`.
struct DirectionalLight {
    glm::dvec3 direction{0.0, -1.0, 0.0}; // the direction the light travels; normalized when used
    glm::dvec3 color{1.0};
    double irradiance = 1.0;
};

using Light = std::variant<PointLight, SpotLight, DirectionalLight>;

// Light from a uniform sky, attenuated by ambient occlusion: a texel receives color·irradiance times the
// cosine-weighted fraction of its hemisphere from which a ray travels `maxDistance` without hitting
// anything. `samples` = 0 turns it off. The sample directions come from `seed` and the texel alone, so a
// bake is the same on any number of threads.
struct AmbientOcclusion {
    int samples = 0;
    double maxDistance = 0.0; // 0: the scene's bounding-box diagonal
    glm::dvec3 color{1.0};
    double irradiance = 0.2;
    std::uint32_t seed = 1;
};

// Light from the sky: the radiance arriving along each direction that leaves the scene, from an
// environment map (the formats texview reads; environment_sources.hpp) or any function. A texel gets the
// sky through the cosine-weighted paths of the bake's indirect light (BakeOptions::samples) that escape,
// directly or after bounces; unlike ambient occlusion, a ray escapes only when it hits nothing at all.
struct SkyLight {
    // Linear RGB radiance arriving from the world direction (unit length, towards the sky; glTF's +y up).
    // Empty: no sky.
    std::function<glm::dvec3(const glm::dvec3& towardsSky)> radiance;
    double intensity = 1.0;
};

struct LightSet {
    std::vector<Light> lights;
    AmbientOcclusion ambientOcclusion;
    SkyLight sky;
};

// Parses the lights file format (samples/bake/README.md). Errors name `sourceName` and the JSON path:
// `lights.json: lights[1].intensity: expected a number, got a string`.
LightSet parseLights(std::string_view json, const std::string& sourceName);
LightSet readLightsFile(const std::filesystem::path& path);

// What one light delivers to a surface point before shadowing: the unit vector towards the light, the
// distance to it (infinity for a directional light) and the irradiance on a surface facing it (already
// including d², the spot cone and the colour); the caller multiplies by cosθ and by visibility.
struct LightSample {
    glm::dvec3 towardsLight{0.0, 1.0, 0.0};
    double distance = 0.0;
    glm::dvec3 normalIrradiance{0.0};
};

// A point within `minimumDistance` of a point or spot light gets no light from it: I/d² has no finite value
// there and the direction to the light is undefined.
LightSample sampleLight(const Light& light, const glm::dvec3& point, double minimumDistance);

// KHR_lights_punctual's spot attenuation for the angle whose cosine is `cosAngle` (1 inside the inner cone,
// 0 outside the outer one; a hard edge when the cones are equal).
double spotAttenuation(const SpotLight& spot, double cosAngle);

} // namespace texgraph::lightmap
