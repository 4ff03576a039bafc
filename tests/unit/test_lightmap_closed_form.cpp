// The bake against the closed forms of direct irradiance: at every covered texel centre of a floor, a point
// light gives E = I cos(theta) / d^2, a directional light E0 cos(theta), a spot light the point light's
// value times KHR_lights_punctual's cone falloff; and ambient occlusion under an open sky is the ambient
// irradiance itself.
#include "lightmap_test_support.hpp"
#include "texgraph/lightmap_bake.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::lightmap {
namespace {

using namespace testing;

// The largest relative error over the floor's covered texels, with `expected` the closed form at a point.
double worstRelativeError(const BakeResult& result,
                          const std::function<glm::dvec3(const glm::dvec3&)>& expected, std::size_t& texels) {
    double worst = 0.0;
    texels = 0;
    forEachCoveredTexel(result, [&](int a, int x, int y, int chart) {
        const glm::dvec3 point = texelCentreOnPlane(result, chart, x, y);
        const glm::dvec3 want = expected(point);
        const Image& image = result.atlases[static_cast<std::size_t>(a)].irradiance;
        for (int c = 0; c < 3; ++c) {
            const double got = image.at(x, y, c);
            const double error = want[c] > 0.0 ? std::abs(got - want[c]) / want[c] : std::abs(got);
            worst = std::max(worst, error);
        }
        ++texels;
    });
    return worst;
}

TEST(LightmapClosedForm, PointLightOverAPlaneIsIntensityTimesCosineOverDistanceSquared) {
    Scene scene;
    scene.meshes.push_back(floorMesh(2.0f, 3));
    const PointLight light{.position = {0.3, 1.5, -0.2}, .color = {1.0, 0.5, 0.25}, .intensity = 10.0};
    scene.lights.lights.push_back(light);
    const BakeResult result = bake(scene, smallBake(16, 128));
    ASSERT_EQ(result.packed.charts.size(), 1u) << "a flat floor is one chart";
    std::size_t texels = 0;
    const double worst = worstRelativeError(
        result,
        [&](const glm::dvec3& p) {
            const glm::dvec3 toLight = light.position - p;
            const double d = glm::length(toLight);
            const double cosine = toLight.y / d; // the floor's normal is +y
            return light.color * (light.intensity * cosine / (d * d));
        },
        texels);
    EXPECT_EQ(texels, 64u * 64u) << "4 x 4 m at 16 texels per metre";
    EXPECT_LT(worst, 0.01);
    RecordProperty("worstRelativeError", std::to_string(worst));
    std::cout << "point light: worst relative error " << worst << " over " << texels << " texels\n";
    EXPECT_LT(worst, 1e-5) << "float storage is the only error left";
}

TEST(LightmapClosedForm, DirectionalLightIsIrradianceTimesCosine) {
    Scene scene;
    scene.meshes.push_back(floorMesh(1.0f));
    const DirectionalLight light{.direction = {0.6, -0.8, 0.0}, .color = {1, 1, 1}, .irradiance = 2.0};
    scene.lights.lights.push_back(light);
    const BakeResult result = bake(scene, smallBake(8, 64));
    std::size_t texels = 0;
    const double worst = worstRelativeError(
        result, [&](const glm::dvec3&) { return glm::dvec3(2.0 * 0.8); }, texels);
    EXPECT_GT(texels, 0u);
    EXPECT_LT(worst, 1e-5);
}

TEST(LightmapClosedForm, SpotLightFollowsTheConeFalloff) {
    Scene scene;
    scene.meshes.push_back(floorMesh(2.0f));
    const SpotLight spot{.position = {0, 1, 0},
                         .direction = {0, -1, 0},
                         .innerConeDegrees = 20,
                         .outerConeDegrees = 40,
                         .color = {1, 1, 1},
                         .intensity = 5};
    scene.lights.lights.push_back(spot);
    const BakeResult result = bake(scene, smallBake(16, 128));
    const double cosInner = std::cos(glm::radians(20.0)), cosOuter = std::cos(glm::radians(40.0));
    std::size_t texels = 0, inside = 0, outside = 0, ramp = 0;
    const double worst = worstRelativeError(
        result,
        [&](const glm::dvec3& p) {
            const glm::dvec3 toLight = spot.position - p;
            const double d = glm::length(toLight), cosAngle = toLight.y / d; // also the angle off the axis
            const double t = std::clamp((cosAngle - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
            (t == 1.0 ? inside : t == 0.0 ? outside : ramp) += 1;
            return glm::dvec3(spot.intensity * t * t * cosAngle / (d * d));
        },
        texels);
    EXPECT_GT(inside, 100u);
    EXPECT_GT(ramp, 100u);
    EXPECT_GT(outside, 100u);
    EXPECT_LT(worst, 1e-5);
}

TEST(LightmapClosedForm, AmbientOcclusionUnderAnOpenSkyIsTheAmbientIrradiance) {
    Scene scene;
    scene.meshes.push_back(floorMesh(1.0f));
    scene.lights.ambientOcclusion = {
        .samples = 16, .maxDistance = 0, .color = {1, 1, 1}, .irradiance = 0.3, .seed = 7};
    const BakeResult result = bake(scene, smallBake(8, 64));
    std::size_t texels = 0;
    const double worst = worstRelativeError(
        result, [](const glm::dvec3&) { return glm::dvec3(0.3); }, texels);
    EXPECT_LT(worst, 1e-6) << "nothing above the floor occludes it";
    EXPECT_EQ(result.stats.occlusionRays, 16u * texels);
}

// Bilinear filtering as a GPU does it (texel centres at i + 0.5, clamp to edge), red channel.
double bilinear(const Image& image, glm::dvec2 at) {
    const double x = at.x - 0.5, y = at.y - 0.5;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto texel = [&](int i, int j) {
        return static_cast<double>(
            image.at(std::clamp(i, 0, image.width - 1), std::clamp(j, 0, image.height - 1), 0));
    };
    return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
           fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

TEST(LightmapClosedForm, LookupsAtUv1OnASphereGiveTheLightAtThePoint) {
    // End to end through the mapping: a point on a triangle, looked up at its interpolated uv1 with
    // bilinear filtering, reads the irradiance there (to the accuracy of bilinear interpolation over a
    // texel). The sphere is convex, so nothing shadows its lit side; points near the terminator, where the
    // cosine's clamp at 0 bends the curve, are left out.
    Scene scene;
    scene.meshes.push_back({"sphere", makeUvSphere(1.0f, 32, 16)});
    const PointLight light{.position = {2.0, 2.5, 1.0}, .color = {1, 1, 1}, .intensity = 20.0};
    scene.lights.lights.push_back(light);
    const BakeResult result = bake(scene, smallBake(48, 512, 2));
    const BakedMesh& baked = result.meshes[0];
    const Image& image = result.atlases[0].irradiance;
    double worst = 0.0, sum = 0.0;
    std::size_t points = 0;
    for (std::size_t t = 0; t + 2 < baked.geometry.indices.size(); t += 3) {
        const Vertex* v[3];
        for (int k = 0; k < 3; ++k)
            v[k] = &baked.geometry.vertices[baked.geometry.indices[t + static_cast<std::size_t>(k)]];
        if (glm::length(glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position)) < 1e-6f)
            continue; // the poles' degenerate triangles
        for (const glm::dvec3 w : {glm::dvec3(1, 1, 1) / 3.0, glm::dvec3(0.6, 0.2, 0.2),
                                   glm::dvec3(0.2, 0.6, 0.2), glm::dvec3(0.2, 0.2, 0.6)}) {
            glm::dvec3 p(0.0), n(0.0);
            glm::dvec2 uv(0.0);
            for (int k = 0; k < 3; ++k) {
                p += w[k] * glm::dvec3(v[k]->position);
                n += w[k] * glm::dvec3(v[k]->normal);
                uv += w[k] * glm::dvec2(v[k]->uv1);
            }
            const glm::dvec3 toLight = light.position - p;
            const double d = glm::length(toLight);
            const double cosine = glm::dot(glm::normalize(n), toLight / d);
            if (cosine < 0.3) continue;
            const double want = light.intensity * cosine / (d * d);
            const double error = std::abs(bilinear(image, uv * 512.0) - want) / want;
            worst = std::max(worst, error);
            sum += error;
            ++points;
        }
    }
    ASSERT_GT(points, 500u);
    std::cout << "sphere lookups: mean relative error " << sum / points << ", worst " << worst << " over "
              << points << " points\n";
    EXPECT_LT(sum / points, 0.002);
    // Charts reach 45 degrees from their plane, where a texel spans up to 1 / cos 45 = 1.41 times its
    // planar size on the surface: bilinear interpolation's error grows with the square of the spacing,
    // so the bound of 2 % that held for charts within 10 degrees doubles.
    EXPECT_LT(worst, 0.04);
    // The mapping holds for charts the packer turned as well as for upright ones.
    EXPECT_TRUE(std::any_of(result.packed.placements.begin(), result.packed.placements.end(),
                            [](const ChartPlacement& p) { return p.turned; }));
    EXPECT_TRUE(std::any_of(result.packed.placements.begin(), result.packed.placements.end(),
                            [](const ChartPlacement& p) { return !p.turned; }));
}

} // namespace
} // namespace texgraph::lightmap
