#include "texgraph/image_lighting.hpp"

#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/mipmap.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <glm/gtc/constants.hpp>

namespace texgraph {
namespace {

constexpr double kPi = glm::pi<double>();
constexpr double kMinPunctualAlpha = 0.002; // technique_image_lighting.glsl's too

// The Hammersley point set: evenly spread and the same every run, so prefiltering is deterministic.
glm::dvec2 hammersley(int i, int count) {
    auto bits = static_cast<std::uint32_t>(i);
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {(i + 0.5) / count, static_cast<double>(bits) * 2.3283064365386963e-10};
}

// A half vector drawn with density D(h) (n.h) about +z.
glm::dvec3 sampleGgxHalfVector(const glm::dvec2& u, double alpha) {
    const double phi = 2.0 * kPi * u.x;
    const double cosTheta = std::sqrt((1.0 - u.y) / (1.0 + (alpha * alpha - 1.0) * u.y));
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

// An orthonormal frame with `n` as its z axis.
glm::dmat3 frameAbout(const glm::dvec3& n) {
    const glm::dvec3 helper = std::abs(n.z) < 0.999 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    const glm::dvec3 x = glm::normalize(glm::cross(helper, n));
    return {x, glm::cross(n, x), n};
}

EnvironmentImages cubeLevel(const std::array<std::vector<Image>, 6>& chain, std::size_t level) {
    EnvironmentImages map{.kind = EnvironmentMapKind::Cube, .layers = {}};
    for (const auto& face : chain)
        map.layers.push_back(face[level]);
    return map;
}

// The radiance the GGX lobe of `alpha` about `direction` gathers from the source chain.
glm::dvec3 prefilteredRadiance(const std::vector<EnvironmentImages>& chain, const glm::dvec3& direction,
                               double alpha, int samples, double texelSolidAngle) {
    const glm::dmat3 frame = frameAbout(direction);
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    const double maxLevel = static_cast<double>(chain.size() - 1);
    for (int i = 0; i < samples; ++i) {
        const glm::dvec3 h = frame * sampleGgxHalfVector(hammersley(i, samples), alpha);
        const double vDotH = glm::dot(direction, h);
        const glm::dvec3 l = 2.0 * vDotH * h - direction;
        const double nDotL = glm::dot(direction, l);
        if (nDotL <= 0.0) continue;
        // With n = v the sample's density over directions is D / 4; the level whose texel covers the solid
        // angle one sample stands for keeps the few samples from aliasing.
        const double pdf = ggxDistribution(glm::dot(direction, h), alpha) / 4.0;
        const double sampleSolidAngle = 1.0 / (samples * pdf + 1e-12);
        const double level =
            std::clamp(0.5 * std::log2(sampleSolidAngle / texelSolidAngle) + 1.0, 0.0, maxLevel);
        const auto below = static_cast<std::size_t>(std::floor(level));
        const std::size_t above = std::min(below + 1, chain.size() - 1);
        const double t = level - static_cast<double>(below);
        const glm::dvec3 radiance =
            glm::mix(sampleEnvironment(chain[below], l), sampleEnvironment(chain[above], l), t);
        sum += radiance * nDotL;
        weight += nDotL;
    }
    return weight > 0.0 ? sum / weight : glm::dvec3(0.0);
}

} // namespace

double ggxDistribution(double nDotH, double alpha) {
    const double a2 = alpha * alpha;
    const double d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

double smithVisibility(double nDotL, double nDotV, double alpha) {
    const double a2 = alpha * alpha;
    const double ggxV = nDotL * std::sqrt(nDotV * nDotV * (1.0 - a2) + a2);
    const double ggxL = nDotV * std::sqrt(nDotL * nDotL * (1.0 - a2) + a2);
    const double sum = ggxV + ggxL;
    return sum > 0.0 ? 0.5 / sum : 0.0;
}

void setSpotCone(PunctualLight& light, double innerConeAngle, double outerConeAngle) {
    const double scale = 1.0 / std::max(0.001, std::cos(innerConeAngle) - std::cos(outerConeAngle));
    light.coneScale = static_cast<float>(scale);
    light.coneOffset = static_cast<float>(-std::cos(outerConeAngle) * scale);
}

namespace {

// Each light as it reaches a surface point of unit normal `n`: `shade(toLight, nDotL)` times the light's
// colour x intensity x attenuation x n.l, summed; the extension's range window clamp(1 - (d / range)^4, 0,
// 1) / d^2 (1 / d^2 without a range) and the spot cone. One loop for every lobe a light lights.
template <typename Shade>
glm::dvec3 sumPunctualLights(const glm::dvec3& n, const glm::dvec3& position,
                             const std::vector<PunctualLight>& lights, Shade shade) {
    glm::dvec3 radiance(0.0);
    for (std::size_t i = 0; i < lights.size() && i < static_cast<std::size_t>(kMaxPunctualLights); ++i) {
        const PunctualLight& light = lights[i];
        glm::dvec3 toLight = -glm::dvec3(light.direction);
        double attenuation = 1.0;
        if (light.type != PunctualLight::Type::Directional) {
            const glm::dvec3 offset = glm::dvec3(light.position) - position;
            const double distance = glm::length(offset);
            if (distance <= 0.0) continue;
            toLight = offset / distance;
            const double window =
                light.range > 0.0f ? std::clamp(1.0 - std::pow(distance / light.range, 4.0), 0.0, 1.0) : 1.0;
            attenuation = window / (distance * distance);
            if (light.type == PunctualLight::Type::Spot) {
                const double cone = std::clamp(
                    glm::dot(glm::dvec3(light.direction), -toLight) * light.coneScale + light.coneOffset, 0.0,
                    1.0);
                attenuation *= cone * cone;
            }
        }
        const double nDotL = std::clamp(glm::dot(n, toLight), 0.0, 1.0);
        if (nDotL <= 0.0 || attenuation <= 0.0) continue;
        radiance += shade(toLight, nDotL) * glm::dvec3(light.color) * static_cast<double>(light.intensity) *
                    attenuation * nDotL;
    }
    return radiance;
}

} // namespace

glm::dvec3 punctualLightRadiance(const glm::dvec3& baseColor, double metallic, double roughness,
                                 const glm::dvec3& n, const glm::dvec3& toEye, const glm::dvec3& position,
                                 const std::vector<PunctualLight>& lights, double inverseIor) {
    return punctualLightRadiance(baseColor, metallic, roughness, n, toEye, position, lights,
                                 glm::dvec3(dielectricF0(inverseIor)), 1.0);
}

glm::dvec3 punctualLightRadiance(const glm::dvec3& baseColor, double metallic, double roughness,
                                 const glm::dvec3& n, const glm::dvec3& toEye, const glm::dvec3& position,
                                 const std::vector<PunctualLight>& lights, const glm::dvec3& dielectricF0,
                                 double specularWeight, double diffuseWeight) {
    // A mirror's highlight of a point light is a delta: alpha is kept off zero, where D divides by zero.
    const double alpha = std::max(roughness * roughness, kMinPunctualAlpha);
    const glm::dvec3 f0 = glm::mix(specularWeight * dielectricF0, baseColor, metallic);
    const double f90 = specularWeight + (1.0 - specularWeight) * metallic; // exactly 1 at w = 1
    const glm::dvec3 diffuseColor = diffuseWeight * glm::mix(baseColor, glm::dvec3(0.0), metallic);
    const double nDotV = std::clamp(glm::dot(n, toEye), 0.0, 1.0);
    return sumPunctualLights(n, position, lights, [&](const glm::dvec3& toLight, double nDotL) {
        const glm::dvec3 h = glm::normalize(toLight + toEye);
        const double nDotH = std::clamp(glm::dot(n, h), 0.0, 1.0);
        const double vDotH = std::clamp(glm::dot(toEye, h), 0.0, 1.0);
        const glm::dvec3 fresnel = f0 + (f90 - f0) * std::pow(1.0 - vDotH, 5.0);
        const glm::dvec3 diffuse = (1.0 - fresnel) * diffuseColor / kPi;
        return diffuse + fresnel * ggxDistribution(nDotH, alpha) * smithVisibility(nDotL, nDotV, alpha);
    });
}

glm::dvec3 punctualSheenRadiance(const glm::dvec3& color, double roughness, const glm::dvec3& n,
                                 const glm::dvec3& toEye, const glm::dvec3& position,
                                 const std::vector<PunctualLight>& lights) {
    const double nDotV = std::clamp(glm::dot(n, toEye), 0.0, 1.0);
    return sumPunctualLights(n, position, lights, [&](const glm::dvec3& toLight, double nDotL) {
        const double nDotH = std::clamp(glm::dot(n, glm::normalize(toLight + toEye)), 0.0, 1.0);
        return color * charlieDistribution(nDotH, roughness) * neubeltVisibility(nDotL, nDotV);
    });
}

double sheenRoughness(double roughness) {
    return std::clamp(roughness, 0.07, 1.0);
}

double sheenEnvironmentBrdf(double nDotV, double roughness) {
    const double r = sheenRoughness(roughness);
    const double r2 = r * r;
    const double a = r < 0.25 ? -339.2 * r2 + 161.4 * r - 25.9 : -8.48 * r2 + 14.3 * r - 9.95;
    const double b = r < 0.25 ? 44.0 * r2 - 23.7 * r + 3.26 : 1.97 * r2 - 3.27 * r + 0.72;
    const double dg = std::exp(a * std::clamp(nDotV, 0.0, 1.0) + b) + (r < 0.25 ? 0.0 : 0.1 * (r - 0.25));
    return std::clamp(dg / kPi, 0.0, 1.0);
}

double sheenAlbedoScaling(const glm::dvec3& color) {
    return 1.0 - 0.157 * std::max({color.r, color.g, color.b});
}

double charlieDistribution(double nDotH, double roughness) {
    const double alpha = sheenRoughness(roughness) * sheenRoughness(roughness);
    const double inverseAlpha = 1.0 / alpha;
    const double sin2h = std::max(1.0 - nDotH * nDotH, 0.0078125);
    return (2.0 + inverseAlpha) * std::pow(sin2h, inverseAlpha * 0.5) / (2.0 * kPi);
}

double neubeltVisibility(double nDotL, double nDotV) {
    return std::clamp(1.0 / (4.0 * (nDotL + nDotV - nDotL * nDotV)), 0.0, 1.0);
}

double clearcoatRoughness(double roughness) {
    return std::clamp(roughness, 0.0525, 1.0);
}

glm::dvec2 directionalAlbedo(double nDotV, double roughness, int samples) {
    const double alpha = roughness * roughness;
    const glm::dvec3 v(std::sqrt(std::max(0.0, 1.0 - nDotV * nDotV)), 0.0, nDotV);
    glm::dvec2 result(0.0);
    for (int i = 0; i < samples; ++i) {
        const glm::dvec3 h = sampleGgxHalfVector(hammersley(i, samples), alpha);
        const double vDotH = glm::dot(v, h);
        const glm::dvec3 l = 2.0 * vDotH * h - v;
        const double nDotL = l.z, nDotH = h.z;
        if (nDotL <= 0.0 || vDotH <= 0.0) continue;
        // f n.l / pdf with f = F D V and pdf = D n.h / (4 v.h): D cancels.
        const double weight = smithVisibility(nDotL, nDotV, alpha) * nDotL * 4.0 * vDotH / nDotH;
        const double fresnel = std::pow(1.0 - vDotH, 5.0);
        result += glm::dvec2((1.0 - fresnel) * weight, fresnel * weight);
    }
    return result / static_cast<double>(samples);
}

glm::dvec3 metallicRoughnessRadiance(const glm::dvec3& baseColor, double metallic,
                                     const glm::dvec3& irradiance, const glm::dvec3& prefiltered,
                                     const glm::dvec2& albedo, double inverseIor) {
    return surfaceRadiance(baseColor, metallic, glm::dvec3(dielectricF0(inverseIor)), 1.0, irradiance,
                           irradiance / kPi, prefiltered, albedo);
}

glm::dvec3 surfaceRadiance(const glm::dvec3& baseColor, double metallic, const glm::dvec3& dielectricF0,
                           double specularWeight, const glm::dvec3& irradiance,
                           const glm::dvec3& diffuseRadiance, const glm::dvec3& prefiltered,
                           const glm::dvec2& albedo) {
    const glm::dvec3 f0 = glm::mix(specularWeight * dielectricF0, baseColor, metallic);
    const double f90 = specularWeight + (1.0 - specularWeight) * metallic; // exactly 1 at w = 1
    const glm::dvec3 diffuseColor = glm::mix(baseColor, glm::dvec3(0.0), metallic);
    const glm::dvec3 singleScatter = f0 * albedo.x + f90 * albedo.y;
    const double singleAlbedo = albedo.x + albedo.y;
    const glm::dvec3 averageFresnel = f0 + (f90 - f0) / 21.0;
    const glm::dvec3 multiScatter =
        singleScatter * averageFresnel * (1.0 - singleAlbedo) / (1.0 - (1.0 - singleAlbedo) * averageFresnel);
    const glm::dvec3 diffuse = diffuseColor * (1.0 - singleScatter - multiScatter) * diffuseRadiance;
    const glm::dvec3 specular = prefiltered * singleScatter + multiScatter * irradiance / kPi;
    return diffuse + specular;
}

double dielectricF0(double inverseIor) {
    if (inverseIor <= 0.0) return 0.04;
    const double q = (1.0 - inverseIor) / (1.0 + inverseIor);
    return q * q;
}

double imageLightingNDotV(const glm::dvec3& normal, const glm::dvec3& toEye) {
    return std::clamp(glm::dot(normal, toEye), 1e-4, 1.0);
}

Image directionalAlbedoTable(int size, int samples) {
    Image table(size, size, 4, ColorSpace::Linear, Precision::F32);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::dvec2 albedo = directionalAlbedo((x + 0.5) / size, (y + 0.5) / size, samples);
            table.at(x, y, 0) = static_cast<float>(albedo.x);
            table.at(x, y, 1) = static_cast<float>(albedo.y);
            table.at(x, y, 2) = 0.0f;
            table.at(x, y, 3) = 1.0f;
        }
    return table;
}

std::array<double, 9> sphericalHarmonics(const glm::dvec3& d) {
    return {0.282095,
            0.488603 * d.y,
            0.488603 * d.z,
            0.488603 * d.x,
            1.092548 * d.x * d.y,
            1.092548 * d.y * d.z,
            0.315392 * (3.0 * d.z * d.z - 1.0),
            1.092548 * d.x * d.z,
            0.546274 * (d.x * d.x - d.y * d.y)};
}

glm::dvec3 evaluateIrradiance(const std::array<glm::vec3, 9>& coefficients, const glm::dvec3& normal) {
    const auto basis = sphericalHarmonics(glm::normalize(normal));
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < 9; ++i)
        sum += glm::dvec3(coefficients[i]) * basis[i];
    return sum;
}

std::array<glm::vec3, 9> irradianceCoefficients(const EnvironmentImages& map) {
    // The cosine lobe's band factors: pi, 2 pi / 3, pi / 4.
    constexpr double band[9] = {kPi,     2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4,
                                kPi / 4, kPi / 4,     kPi / 4,     kPi / 4};
    std::array<glm::dvec3, 9> sum{};
    for (int layer = 0; layer < static_cast<int>(map.layers.size()); ++layer) {
        const Image& image = map.layers[static_cast<std::size_t>(layer)];
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const glm::dvec2 st((x + 0.5) / image.width, (y + 0.5) / image.height);
                const auto direction = environmentDirection(map.kind, layer, st);
                if (!direction) continue;
                const double solidAngle = texelSolidAngle(map.kind, layer, st, image.width, image.height);
                const glm::dvec3 radiance(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
                const auto basis = sphericalHarmonics(*direction);
                for (std::size_t i = 0; i < 9; ++i)
                    sum[i] += radiance * (basis[i] * solidAngle);
            }
    }
    std::array<glm::vec3, 9> coefficients{};
    for (std::size_t i = 0; i < 9; ++i)
        coefficients[i] = glm::vec3(sum[i] * band[i]);
    return coefficients;
}

PrefilteredEnvironment prefilterEnvironment(const EnvironmentImages& map, int size, int samples) {
    if (size < 1 || (size & (size - 1)) != 0)
        throw Error("prefilterEnvironment: size " + std::to_string(size) + " is not a power of two");
    const EnvironmentImages cube = map.kind == EnvironmentMapKind::Cube && map.layers[0].width == size
                                       ? map
                                       : convertEnvironment(map, EnvironmentMapKind::Cube, size);
    std::array<std::vector<Image>, 6> sourceChain;
    for (std::size_t f = 0; f < 6; ++f)
        sourceChain[f] = generateMipChain(cube.layers[f]);
    std::vector<EnvironmentImages> chain;
    for (std::size_t level = 0; level < sourceChain[0].size(); ++level)
        chain.push_back(cubeLevel(sourceChain, level));

    PrefilteredEnvironment result;
    result.irradiance = irradianceCoefficients(cube);
    const int levels = static_cast<int>(chain.size());
    const double texelSolidAngleAtBase = 4.0 * kPi / (6.0 * size * size);
    // The faces are independent (each texel reads only the shared, constant chain), so they are filtered on
    // every core at once; each texel's sum is the same whichever thread forms it.
    std::array<std::future<void>, 6> filtering;
    for (std::size_t f = 0; f < 6; ++f)
        filtering[f] = std::async(std::launch::async, [&, f] {
            result.faces[f].push_back(cube.layers[f]); // roughness 0: the mirror reflection itself
            for (int level = 1; level < levels; ++level) {
                const double roughness = static_cast<double>(level) / (levels - 1);
                const double alpha = roughness * roughness;
                const int levelSize = std::max(1, size >> level);
                Image face(levelSize, levelSize, 4, ColorSpace::Linear, Precision::F32);
                for (int y = 0; y < levelSize; ++y)
                    for (int x = 0; x < levelSize; ++x) {
                        const glm::dvec2 st((x + 0.5) / levelSize, (y + 0.5) / levelSize);
                        const glm::dvec3 direction =
                            *environmentDirection(EnvironmentMapKind::Cube, static_cast<int>(f), st);
                        const glm::dvec3 radiance = prefilteredRadiance(
                            chain, glm::normalize(direction), alpha, samples, texelSolidAngleAtBase);
                        for (int c = 0; c < 3; ++c)
                            face.at(x, y, c) = static_cast<float>(radiance[c]);
                        face.at(x, y, 3) = 1.0f;
                    }
                result.faces[f].push_back(std::move(face));
            }
        });
    for (auto& face : filtering)
        face.get(); // rethrows what the face's filtering threw
    return result;
}

} // namespace texgraph
