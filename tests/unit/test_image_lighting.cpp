// The image-based lighting tables against closed forms: irradiance of environments linear in the direction
// (which nine spherical harmonics represent exactly), prefiltering that keeps a uniform sky uniform at every
// roughness, and the BRDF's directional albedo at its limits.
#include "texgraph/image_lighting.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

constexpr double kPi = glm::pi<double>();

// L(w) = a + b w.z: irradiance E(n) = pi a + (2 pi / 3) b n.z (the cosine lobe of a linear function).
TEST(ImageLighting, IrradianceOfALinearSkyIsExact) {
    const double a = 0.6, b = 0.4;
    const auto map = makeEnvironmentImages(
        EnvironmentMapKind::Cube, 32,
        [&](const glm::dvec3& d) { return glm::dvec3(a + b * glm::normalize(d).z); }, 4);
    const auto coefficients = irradianceCoefficients(map);
    double worst = 0.0;
    for (const glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0),
                               glm::normalize(glm::dvec3(1, 2, 3)), glm::normalize(glm::dvec3(-2, 1, -1))}) {
        const double expected = kPi * a + 2.0 * kPi / 3.0 * b * n.z;
        const glm::dvec3 got = evaluateIrradiance(coefficients, n);
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(got[c] - expected) / expected);
    }
    std::cout << "worst relative irradiance error " << worst << "\n";
    EXPECT_LT(worst, 2e-3);
}

TEST(ImageLighting, PrefilteringKeepsAUniformSkyUniform) {
    const auto map = makeEnvironmentImages(
        EnvironmentMapKind::LatLong, 16, [](const glm::dvec3&) { return glm::dvec3(0.25, 0.5, 1.0); }, 1);
    const auto prefiltered = prefilterEnvironment(map, 16, 32);
    ASSERT_EQ(prefiltered.levelCount(), 5); // 16, 8, 4, 2, 1
    double worst = 0.0;
    for (const auto& face : prefiltered.faces)
        for (const auto& level : face)
            for (int y = 0; y < level.height; ++y)
                for (int x = 0; x < level.width; ++x)
                    worst = std::max({worst, std::abs(level.at(x, y, 0) - 0.25),
                                      std::abs(level.at(x, y, 1) - 0.5), std::abs(level.at(x, y, 2) - 1.0)});
    EXPECT_LT(worst, 1e-5);
    const glm::dvec3 e = evaluateIrradiance(prefiltered.irradiance, {0, 1, 0});
    EXPECT_NEAR(e.b, kPi, 2e-3 * kPi);
}

// A rough lobe averages a sky that is bright on one side and dark on the other; a mirror does not.
TEST(ImageLighting, RougherLevelsBlurMore) {
    const auto map = makeEnvironmentImages(
        EnvironmentMapKind::Cube, 32, [](const glm::dvec3& d) { return glm::dvec3(d.x > 0 ? 1.0 : 0.0); }, 2);
    const auto prefiltered = prefilterEnvironment(map, 32, 64);
    // +X face centre looks straight at the bright side: level 0 is 1, rougher levels see more of the dark.
    double previous = 2.0;
    for (int level = 0; level < prefiltered.levelCount(); ++level) {
        EnvironmentImages cube{.kind = EnvironmentMapKind::Cube, .layers = {}};
        for (const auto& face : prefiltered.faces)
            cube.layers.push_back(face[static_cast<std::size_t>(level)]);
        const double value = sampleEnvironment(cube, {1, 0, 0}).x; // the four texels about the face's centre
        EXPECT_LE(value, previous + 0.01) << "level " << level;    // up to filtered sampling's bias
        previous = value;
    }
    EXPECT_NEAR(prefiltered.faces[0][0].at(16, 16, 0), 1.0, 1e-6);
    std::cout << "roughness 1 at the bright side's centre: " << previous << "\n";
    EXPECT_LT(previous, 0.98); // the widest lobe reaches past the dark side's edge
    EXPECT_GT(previous, 0.5);  // but is still centred on the bright side
}

// Smooth and seen head-on, the lobe reflects all light (A + B = 1, B = 0 since F's Schlick term vanishes);
// it never reflects more than comes in, and grazing views push energy into B.
TEST(ImageLighting, DirectionalAlbedoLimits) {
    const glm::dvec2 smooth = directionalAlbedo(1.0, 0.02, 1024);
    EXPECT_NEAR(smooth.x + smooth.y, 1.0, 2e-3);
    EXPECT_NEAR(smooth.y, 0.0, 1e-6);
    for (double roughness : {0.1, 0.5, 1.0})
        for (double nDotV : {0.05, 0.3, 0.7, 1.0}) {
            const glm::dvec2 albedo = directionalAlbedo(nDotV, roughness, 512);
            EXPECT_LE(albedo.x + albedo.y, 1.0 + 1e-3); // up to the estimate's noise
            EXPECT_GE(albedo.x, 0.0);
            EXPECT_GE(albedo.y, 0.0);
        }
    EXPECT_GT(directionalAlbedo(0.1, 0.3, 512).y, directionalAlbedo(0.9, 0.3, 512).y);
    // Rough surfaces lose energy to the single-scattering model.
    EXPECT_LT(directionalAlbedo(1.0, 1.0, 512).x, directionalAlbedo(1.0, 0.2, 512).x);
}

// The lit colour's formula in double under a uniform sky of radiance L (irradiance pi L, every prefiltered
// level L), with the albedo integrated exactly at each n.v: a white surface reflects L at every roughness,
// metal or dielectric (the white furnace, before any texture or device is involved); a black dielectric
// keeps only its specular share, which grows towards grazing views.
TEST(ImageLighting, MetallicRoughnessRadianceConservesEnergy) {
    const double sky = 0.5;
    for (const double metallic : {0.0, 1.0})
        for (const double roughness : {0.0, 0.25, 0.5, 0.75, 1.0})
            for (const double nDotV : {0.1, 0.5, 1.0}) {
                const glm::dvec2 albedo = directionalAlbedo(nDotV, roughness, 4096);
                const glm::dvec3 white = metallicRoughnessRadiance(
                    glm::dvec3(1.0), metallic, glm::dvec3(kPi * sky), glm::dvec3(sky), albedo);
                EXPECT_NEAR(white.r, sky, 0.005 * sky)
                    << "metallic " << metallic << ", roughness " << roughness << ", n.v " << nDotV;
            }
    const glm::dvec3 black = metallicRoughnessRadiance(glm::dvec3(0.0), 0.0, glm::dvec3(kPi * sky),
                                                       glm::dvec3(sky), directionalAlbedo(1.0, 0.5, 4096));
    EXPECT_GT(black.r, 0.0);
    EXPECT_LT(black.r, 0.1 * sky); // about 4 % at normal incidence
}

TEST(ImageLighting, GgxDistributionIsNormalized) {
    // The integral of D(h) (n.h) over the hemisphere is 1, for every roughness.
    for (const double alpha : {0.05, 0.3, 1.0}) {
        double sum = 0.0;
        const int steps = 20000;
        for (int i = 0; i < steps; ++i) {
            const double theta = (i + 0.5) / steps * kPi / 2;
            sum += ggxDistribution(std::cos(theta), alpha) * std::cos(theta) * std::sin(theta) *
                   (kPi / 2 / steps) * 2 * kPi;
        }
        EXPECT_NEAR(sum, 1.0, 2e-3) << "alpha " << alpha;
    }
}

} // namespace
// KHR_materials_ior's F0, by 1 / ior: the default (0) and ior 1.5 give 0.04, ior 2 gives 1/9, ior 1 none; a
// black dielectric mirror at normal incidence (split-sum scale 1, bias 0) reflects the cube times F0.
TEST(ImageLighting, DielectricF0FollowsTheIndexOfRefraction) {
    EXPECT_EQ(dielectricF0(0.0), 0.04);
    EXPECT_NEAR(dielectricF0(1.0 / 1.5), 0.04, 1e-15);
    EXPECT_NEAR(dielectricF0(0.5), 1.0 / 9.0, 1e-15);
    EXPECT_EQ(dielectricF0(1.0), 0.0);
    for (const double inverseIor : {0.0, 0.5, 1.0}) {
        const glm::dvec3 reflected = metallicRoughnessRadiance(
            glm::dvec3(0.0), 0.0, glm::dvec3(0.0), glm::dvec3(0.5), glm::dvec2(1.0, 0.0), inverseIor);
        EXPECT_NEAR(reflected.g, 0.5 * dielectricF0(inverseIor), 1e-15) << inverseIor;
    }
}

} // namespace texgraph
