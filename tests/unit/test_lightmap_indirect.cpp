// The bake's indirect light against what can be reasoned about: a closed room glowing uniformly (the
// furnace: π·Le·(1 + ρ + … + ρ^N) with N bounces), a square area light over a floor (the form factor's
// closed form), a uniform and a procedural sky (π·L, and a quadrature of the sky), and the Cornell box's
// floor after one bounce against the path-traced reference, which samples the light another way.
#include "lightmap_test_support.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/lightmap_bake.hpp"
#include "texgraph/lightmap_reference.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::lightmap {
namespace {

using namespace testing;

double luminanceOf(const Image& image, int x, int y) {
    return luminance({image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)});
}

// The mean luminance of every covered texel of the bake.
double meanCovered(const BakeResult& result) {
    double sum = 0.0;
    std::size_t count = 0;
    forEachCoveredTexel(result, [&](int atlas, int x, int y, int) {
        sum += luminanceOf(result.atlases[static_cast<std::size_t>(atlas)].irradiance, x, y);
        ++count;
    });
    return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

BakeOptions indirectBake(double texelsPerUnit, int atlasSize, int bounces, int samples) {
    BakeOptions options = smallBake(texelsPerUnit, atlasSize);
    options.bounces = bounces;
    options.samples = samples;
    return options;
}

TEST(LightmapIndirect, TheFurnaceConvergesToItsAnalyticValueWithBounces) {
    // Every wall emits 1 and reflects 0.5: whatever the geometry of a closed room, each bounce adds
    // π·Le·ρ^k. Averaged over 1,536 texels of 64 samples the mean is known to about 0.1 %.
    const Scene scene = builtinScene("furnace");
    double previousError = 1.0;
    for (const int bounces : {0, 1, 2, 4, 8}) {
        const BakeResult result = bake(scene, indirectBake(8, 64, bounces, 64));
        double expected = 0.0;
        for (int k = 0; k <= bounces; ++k)
            expected += glm::pi<double>() * std::pow(0.5, k);
        const double error = std::abs(meanCovered(result) / expected - 1.0);
        const double limitError = std::abs(meanCovered(result) / (2.0 * glm::pi<double>()) - 1.0);
        std::cout << "furnace, " << bounces << " bounces: mean " << meanCovered(result) << ", expected "
                  << expected << " (relative error " << error << "), " << limitError
                  << " from the limit 2π; noise " << result.stats.noise << "\n";
        EXPECT_LT(error, 0.005) << bounces << " bounces";
        EXPECT_LT(limitError, previousError) << "more bounces come nearer the limit";
        previousError = limitError;
        EXPECT_LT(result.stats.noise, 0.05);
    }
    EXPECT_LT(previousError, 0.01) << "8 bounces reach 2π to within 0.4 % plus noise";
}

// The irradiance at a point of the floor from the rectangle [x0, x1] x [z0, z1] parallel to it at height
// h, emitting Le downwards: π·Le times the form factor, as the sum of four corner rectangles.
double rectangleIrradiance(double px, double pz, double x0, double x1, double z0, double z1, double h,
                           double le) {
    auto corner = [h](double a, double b) { // a rectangle a x b with a corner above the point (odd in a, b)
        const double A = a / h, B = b / h;
        return (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
               (2.0 * glm::pi<double>());
    };
    const double form = corner(x1 - px, z1 - pz) - corner(x0 - px, z1 - pz) - corner(x1 - px, z0 - pz) +
                        corner(x0 - px, z0 - pz);
    return glm::pi<double>() * le * form;
}

TEST(LightmapIndirect, AnAreaLightGivesTheFormFactorsClosedForm) {
    Scene scene;
    scene.meshes.push_back(floorMesh(2.0f));
    scene.meshes.push_back({.name = "light",
                            .geometry = makeQuad({-0.5f, 1.0f, -0.5f}, {1, 0, 0}, {0, 0, 1}),
                            .emission = glm::dvec3(4.0)});
    const BakeResult result = bake(scene, indirectBake(8, 64, 0, 2048));
    double worst = 0.0, sum = 0.0, signedSum = 0.0;
    std::size_t texels = 0;
    forEachCoveredTexel(result, [&](int atlas, int x, int y, int chart) {
        if (result.packed.charts[static_cast<std::size_t>(chart)].mesh != 0) return;
        const glm::dvec3 p = texelCentreOnPlane(result, chart, x, y);
        const double want = rectangleIrradiance(p.x, p.z, -0.5, 0.5, -0.5, 0.5, 1.0, 4.0);
        const double error =
            (luminanceOf(result.atlases[static_cast<std::size_t>(atlas)].irradiance, x, y) - want) / want;
        worst = std::max(worst, std::abs(error));
        sum += std::abs(error);
        signedSum += error;
        ++texels;
    });
    ASSERT_GT(texels, 900u);
    std::cout << "area light over " << texels << " floor texels: mean relative error " << sum / texels
              << " (signed " << signedSum / texels << "), worst " << worst << "; noise " << result.stats.noise
              << "\n";
    // 2048 samples: about 1.6 % noise per texel (more far from the light, at grazing angles), so the
    // signed mean over 1024 texels is known to about 0.05 %: a bias in the light sampling or its weights
    // would show there.
    EXPECT_LT(std::abs(signedSum / texels), 0.003);
    EXPECT_LT(sum / texels, 0.02);
    EXPECT_LT(worst, 0.1);
    EXPECT_EQ(result.stats.emissiveTriangles, 2u);
}

TEST(LightmapIndirect, AUniformSkyGivesPiTimesItsRadianceOnAnOpenFloor) {
    Scene scene;
    scene.meshes.push_back(floorMesh(1.0f));
    const glm::dvec3 sky(0.5, 1.0, 2.0);
    scene.lights.sky = {.radiance = [sky](const glm::dvec3&) { return sky; }, .intensity = 2.0};
    const BakeResult result = bake(scene, indirectBake(8, 64, 1, 64));
    // Each sample weighs a direction drawn from the sky's table against a cosine-weighted one, so it is
    // not exactly π·L, but every texel's mean is near it and the mean of all is within the noise.
    const double want = glm::pi<double>() * 2.0 * luminance(sky);
    double worst = 0.0;
    forEachCoveredTexel(result, [&](int atlas, int x, int y, int) {
        const Image& image = result.atlases[static_cast<std::size_t>(atlas)].irradiance;
        worst = std::max(worst, std::abs(luminanceOf(image, x, y) / want - 1.0));
        for (int c = 0; c < 3; ++c) // a grey sky weighs every channel alike
            ASSERT_NEAR(image.at(x, y, c) / (2.0 * glm::pi<double>() * sky[c]),
                        luminanceOf(image, x, y) / want, 1e-5);
    });
    std::cout << "uniform sky: mean " << meanCovered(result) / want << " of π·L, worst texel " << worst
              << " off, noise " << result.stats.noise << "\n";
    EXPECT_NEAR(meanCovered(result) / want, 1.0, 0.004); // three standard errors of the mean
    EXPECT_LT(worst, 6.0 * result.stats.noise);
}

TEST(LightmapIndirect, AnEnvironmentSkyMatchesAQuadratureOfItsUpperHemisphere) {
    // The closed-form environment of the engine, turned into the scene's frame as texgraph-bake does:
    // the floor facing +y receives ∫ L cos θ dω over the upper hemisphere.
    Scene scene;
    scene.meshes.push_back(floorMesh(1.0f));
    scene.lights.sky = {
        .radiance = [](const glm::dvec3& d) { return proceduralEnvironment(mapDirectionOfFile(d)); }};
    // The sun (3 degrees, 20 times the sky) is most of the noise: 1024 samples put it at about 0.15 % of the
    // mean over 1024 texels.
    const BakeResult result = bake(scene, indirectBake(8, 64, 0, 1024));
    // Midpoint rule in (cos² θ, φ): the cosine-weighted measure is uniform there.
    constexpr int rings = 256, sectors = 512;
    double want = 0.0;
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < sectors; ++j) {
            const double u = (i + 0.5) / rings, phi = glm::two_pi<double>() * (j + 0.5) / sectors;
            const double sinTheta = std::sqrt(1.0 - u), cosTheta = std::sqrt(u);
            const glm::dvec3 d(sinTheta * std::cos(phi), cosTheta, sinTheta * std::sin(phi));
            const glm::dvec3 l = proceduralEnvironment(mapDirectionOfFile(d));
            want += luminance(l);
        }
    want *= glm::pi<double>() / (rings * sectors);
    const double got = meanCovered(result);
    std::cout << "procedural sky: mean " << got << ", quadrature " << want << ", noise " << result.stats.noise
              << "\n";
    EXPECT_NEAR(got / want, 1.0, 0.005);
}

TEST(LightmapIndirect, TheCornellBoxFloorAfterOneBounceMatchesThePathTracedReference) {
    const Scene scene = builtinScene("cornell-box");
    const BakeResult result = bake(scene, indirectBake(8, 64, 1, 256));
    const ReferenceIrradiance reference(scene);
    struct Point {
        glm::dvec3 p;
        double baked;
    };
    std::vector<Point> points;
    forEachCoveredTexel(result, [&](int atlas, int x, int y, int chart) {
        if (result.packed.charts[static_cast<std::size_t>(chart)].mesh != 0 || (x + 3 * y) % 23 != 0) return;
        points.push_back({texelCentreOnPlane(result, chart, x, y),
                          luminanceOf(result.atlases[static_cast<std::size_t>(atlas)].irradiance, x, y)});
    });
    ASSERT_GE(points.size(), 8u);
    points.resize(8);
    double worstSigmas = 0.0, sumBaked = 0.0, sumReference = 0.0, varianceOfSum = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ReferenceEstimate want = reference.at(points[i].p, {0, 1, 0}, {0, 1, 0}, 1, 1 << 18, 7, i);
        const double wantLuminance = luminance(want.irradiance);
        const double bakedError = result.stats.noise * points[i].baked; // the bake's typical standard error
        const double sigma = std::sqrt(want.standardError * want.standardError + bakedError * bakedError);
        const double sigmas = std::abs(points[i].baked - wantLuminance) / sigma;
        std::cout << "floor at (" << points[i].p.x << ", " << points[i].p.z << "): baked " << points[i].baked
                  << ", reference " << wantLuminance << " ± " << want.standardError << " (" << sigmas
                  << " σ)\n";
        worstSigmas = std::max(worstSigmas, sigmas);
        sumBaked += points[i].baked;
        sumReference += wantLuminance;
        varianceOfSum += sigma * sigma;
    }
    EXPECT_LT(worstSigmas, 4.5);
    // The sum of eight points: any bias above about 1 % would show.
    EXPECT_NEAR(sumBaked, sumReference, 4.0 * std::sqrt(varianceOfSum));
}

TEST(LightmapIndirect, TheRedAndGreenWallsTintTheFloorBesideThem) {
    const BakeResult result = bake(builtinScene("cornell-box"), indirectBake(8, 64, 1, 64));
    glm::dvec3 nearRed(0.0), nearGreen(0.0);
    forEachCoveredTexel(result, [&](int atlas, int x, int y, int chart) {
        if (result.packed.charts[static_cast<std::size_t>(chart)].mesh != 0) return;
        const glm::dvec3 p = texelCentreOnPlane(result, chart, x, y);
        const Image& image = result.atlases[static_cast<std::size_t>(atlas)].irradiance;
        const glm::dvec3 value(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
        if (p.x < -0.8) nearRed += value;
        if (p.x > 0.8) nearGreen += value;
    });
    EXPECT_GT(nearRed.r / nearRed.g, 1.05 * nearGreen.r / nearGreen.g);
    EXPECT_GT(nearGreen.g / nearGreen.r, 1.05 * nearRed.g / nearRed.r);
    // Without bounces the light is white everywhere.
    const BakeResult direct = bake(builtinScene("cornell-box"), indirectBake(8, 64, 0, 64));
    forEachCoveredTexel(direct, [&](int atlas, int x, int y, int) {
        const Image& image = direct.atlases[static_cast<std::size_t>(atlas)].irradiance;
        ASSERT_EQ(image.at(x, y, 0), image.at(x, y, 1));
    });
}

TEST(LightmapIndirect, TheBakeIsTheSameOnAnyNumberOfThreads) {
    const Scene scene = builtinScene("cornell-box");
    BakeOptions options = indirectBake(8, 64, 2, 16);
    options.threads = 1;
    const BakeResult one = bake(scene, options);
    options.threads = 3;
    const BakeResult three = bake(scene, options);
    ASSERT_EQ(one.atlases.size(), three.atlases.size());
    EXPECT_EQ(one.atlases[0].irradiance.pixels, three.atlases[0].irradiance.pixels);
    options.seed = 2;
    EXPECT_NE(bake(scene, options).atlases[0].irradiance.pixels, one.atlases[0].irradiance.pixels)
        << "another seed draws other paths";
}

TEST(LightmapIndirect, NothingIsSampledWhereNothingWouldAdd) {
    // A floor under a point light, reflecting nothing, with no sky and no emitter: direct light only.
    const BakeResult result = bake(builtinScene("plane-point"), indirectBake(8, 64, 4, 1024));
    EXPECT_EQ(result.stats.pathRays, 0u);
    EXPECT_EQ(result.stats.noise, 0.0);
}

TEST(LightmapIndirect, BadBounceAndSampleCountsAreRefused) {
    const Scene scene = builtinScene("plane-point");
    EXPECT_THROW(bake(scene, indirectBake(8, 64, -1, 16)), Error);
    EXPECT_THROW(bake(scene, indirectBake(8, 64, 17, 16)), Error);
    EXPECT_THROW(bake(scene, indirectBake(8, 64, 1, 0)), Error);
}

} // namespace
} // namespace texgraph::lightmap
