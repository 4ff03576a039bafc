// Image-based lighting for the glTF metallic-roughness BRDF (the specification's appendix B), prepared on
// the CPU in double precision from any environment map:
//   - diffuse: the irradiance as nine spherical-harmonic coefficients, already convolved with the cosine
//     lobe (Ramamoorthi and Hanrahan 2001), so E(n) = sum c_i Y_i(n);
//   - specular: a cube map whose mip level k holds the radiance seen through the GGX lobe of roughness
//     k / (levels - 1) about each direction (the split-sum approximation, n = v = r), importance-sampled from
//     a box-filtered chain of the source (filtered importance sampling, Krivanek and Colbert 2008);
//   - the split sum's second factor: the directional albedo of the BRDF as scale and bias of F0, by n.v and
//     roughness, with the specification's height-correlated Smith visibility.
// Directions are in the map frame (environment_map.hpp, +z up).
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/image.hpp"

#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace texgraph {

struct PrefilteredEnvironment {
    // Per cube face (Vulkan order), its levels from `size` down to 1 texel; level k is roughness
    // k / (levelCount - 1). Linear RGBA float.
    std::array<std::vector<Image>, 6> faces;
    std::array<glm::vec3, 9> irradiance{}; // c_i, cosine-convolved: E(n) = sum c_i Y_i(n)
    int levelCount() const { return static_cast<int>(faces[0].size()); }
};

// `map` (any kind) resampled as a cube of `size` (a power of two), then prefiltered with `samples` GGX
// samples per texel.
PrefilteredEnvironment prefilterEnvironment(const EnvironmentImages& map, int size, int samples = 64);

// The nine real spherical harmonics of band 0 to 2 at a unit direction, in the order the shader uses.
std::array<double, 9> sphericalHarmonics(const glm::dvec3& direction);
// The irradiance the coefficients give at a surface facing `normal`.
glm::dvec3 evaluateIrradiance(const std::array<glm::vec3, 9>& coefficients, const glm::dvec3& normal);
// The cosine-convolved coefficients of a map, each texel weighted by its solid angle.
std::array<glm::vec3, 9> irradianceCoefficients(const EnvironmentImages& map);

// The glTF BRDF's pieces (appendix B), alpha = roughness^2.
double ggxDistribution(double nDotH, double alpha);
double smithVisibility(double nDotL, double nDotV, double alpha); // V, with the 1 / (4 n.l n.v) folded in
// The split sum's scale and bias of F0 for n.v and roughness, integrated with `samples` GGX samples.
glm::dvec2 directionalAlbedo(double nDotV, double roughness, int samples);
// The radiance the metallic-roughness BRDF reflects towards the eye, from the three lookups of image-based
// lighting: `irradiance` E(n), `prefiltered` the prefiltered cube at the reflected direction and level
// roughness x (levels - 1), `albedo` directionalAlbedo at (n.v, roughness). Single scattering by the split
// sum, Fdez-Aguera's multiple scattering for the energy it loses, and a diffuse layer lit by what neither
// reflects. The double-precision twin of shaders/include/image_lighting.glsl's function of the same name.
// `inverseIor` is 1 / the dielectric's index of refraction (KHR_materials_ior; 0: glTF's default 1.5).
glm::dvec3 metallicRoughnessRadiance(const glm::dvec3& baseColor, double metallic,
                                     const glm::dvec3& irradiance, const glm::dvec3& prefiltered,
                                     const glm::dvec2& albedo, double inverseIor = 0.0);
// The same BRDF with the dielectric's Fresnel given (KHR_materials_specular, _ior) and the light of its
// diffuse lobe named: F0 = mix(w x dielectricF0, baseColor, metallic) and F90 = mix(w, 1, metallic) for a
// specular weight w, the diffuse lobe lit by `diffuseRadiance` (irradiance / pi for reflection, what the
// environment sends through a thin transmissive surface for transmission) and the multiple scattering by
// the irradiance. metallicRoughnessRadiance is this at w = 1, F0 from the ior, irradiance / pi.
glm::dvec3 surfaceRadiance(const glm::dvec3& baseColor, double metallic, const glm::dvec3& dielectricF0,
                           double specularWeight, const glm::dvec3& irradiance,
                           const glm::dvec3& diffuseRadiance, const glm::dvec3& prefiltered,
                           const glm::dvec2& albedo);
// KHR_materials_sheen as three.js shades it: the sheen's roughness kept in [0.07, 1]; under the irradiance
// E its radiance is E x colour x sheenEnvironmentBrdf (Estevez and Kulla's fit of the Charlie sheen's
// directional albedo, / pi, at most 1); the layer below keeps sheenAlbedoScaling = 1 - 0.157 max(colour);
// a punctual light adds colour x D_Charlie x V_Neubelt x E_light. Twins of technique_image_lighting.glsl's.
double sheenRoughness(double roughness);
double sheenEnvironmentBrdf(double nDotV, double roughness);
double sheenAlbedoScaling(const glm::dvec3& color);
double charlieDistribution(double nDotH, double roughness);
double neubeltVisibility(double nDotL, double nDotV);
// KHR_materials_clearcoat as three.js shades it: the coat's roughness kept in [0.0525, 1]; F0 0.04, F90 1;
// the layer below keeps 1 - strength x F_Schlick(n.v) of its light.
inline constexpr double kClearcoatF0 = 0.04;
double clearcoatRoughness(double roughness);
// A dielectric's F0 from 1 / its index of refraction r: ((ior - 1) / (ior + 1))^2 = ((1 - r) / (1 + r))^2;
// 0 stands for glTF's default of 1.5, whose F0 is 0.04.
double dielectricF0(double inverseIor);
// A glTF KHR_lights_punctual light in world space. Intensity is in candela (point, spot) or lux
// (directional); a spot's cone is given as the extension recommends, attenuation = saturate(cos x scale +
// offset)^2 with scale 1 / max(0.001, cos(inner) - cos(outer)) and offset -cos(outer) x scale.
struct PunctualLight {
    enum class Type { Directional, Point, Spot };
    Type type = Type::Point;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // where it shines (unit)
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f; // 0: infinite
    float coneScale = 0.0f, coneOffset = 1.0f;
};
inline constexpr int kMaxPunctualLights =
    8; // what a frame passes to the shaders (TEXGRAPH_MAX_PUNCTUAL_LIGHTS)
// The cone terms of a spot light of these half-angles (radians).
void setSpotCone(PunctualLight& light, double innerConeAngle, double outerConeAngle);
// The radiance the metallic-roughness BRDF reflects towards the eye from the lights, at a surface point of
// unit normal `n`, unit `toEye`, world position `position`: for each light, (diffuse (1 - F) c / pi +
// F D V) x colour x intensity x attenuation x n.l, with the extension's range window
// clamp(1 - (d / range)^4, 0, 1) / d^2 (1 / d^2 without a range) and the spot cone. The double-precision
// twin of shaders/include/technique_image_lighting.glsl's punctualRadiance.
glm::dvec3 punctualLightRadiance(const glm::dvec3& baseColor, double metallic, double roughness,
                                 const glm::dvec3& n, const glm::dvec3& toEye, const glm::dvec3& position,
                                 const std::vector<PunctualLight>& lights, double inverseIor = 0.0);
// The same with the dielectric's Fresnel given (surfaceRadiance's F0 and F90), and the diffuse lobe
// scaled by `diffuseWeight` (0 for a transmissive surface's light, which passes through it).
glm::dvec3 punctualLightRadiance(const glm::dvec3& baseColor, double metallic, double roughness,
                                 const glm::dvec3& n, const glm::dvec3& toEye, const glm::dvec3& position,
                                 const std::vector<PunctualLight>& lights, const glm::dvec3& dielectricF0,
                                 double specularWeight, double diffuseWeight = 1.0);
// What the lights add through a sheen (colour x D_Charlie x V_Neubelt per light).
glm::dvec3 punctualSheenRadiance(const glm::dvec3& color, double roughness, const glm::dvec3& n,
                                 const glm::dvec3& toEye, const glm::dvec3& position,
                                 const std::vector<PunctualLight>& lights);
// n.v as the albedo table is looked up at: kept off zero, where grazing views would divide by it.
double imageLightingNDotV(const glm::dvec3& normal, const glm::dvec3& toEye);

// The directional-albedo table every renderer samples: its size and the GGX samples per texel.
inline constexpr int kAlbedoTableSize = 32;
inline constexpr int kAlbedoTableSamples = 512;

// A size x size table of directionalAlbedo, columns by n.v (texel centres), rows by roughness; RGBA float
// with the scale in R, the bias in G.
Image directionalAlbedoTable(int size, int samples);

} // namespace texgraph
