// The double-precision forms of the material extensions' BRDFs (image_lighting.hpp) against closed forms
// and properties that do not come from their own formulas: the general surface at weight 1 and F0 from the
// ior is the metallic-roughness BRDF bit for bit; specular weight 0 leaves a Lambertian surface; a white
// transmissive surface in a uniform sky passes on exactly the sky (the transmission furnace); the Charlie
// sheen distribution is normalized (the integral of D (n.h) over the hemisphere is 1); three.js's fits at
// points written down from its source's constants.
#include "texgraph/image_lighting.hpp"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

constexpr double kPi = glm::pi<double>();

TEST(MaterialLayerBrdfs, SurfaceAtUnitWeightIsTheMetallicRoughnessBrdf) {
    for (const double metallic : {0.0, 0.3, 1.0})
        for (const double inverseIor : {0.0, 0.5, 1.0 / 1.5}) {
            const glm::dvec3 base(0.8, 0.4, 0.1), irradiance(1.3, 0.9, 0.4), prefiltered(0.7, 0.2, 0.5);
            const glm::dvec2 albedo(0.6, 0.15);
            const glm::dvec3 expected =
                metallicRoughnessRadiance(base, metallic, irradiance, prefiltered, albedo, inverseIor);
            const glm::dvec3 general =
                surfaceRadiance(base, metallic, glm::dvec3(dielectricF0(inverseIor)), 1.0, irradiance,
                                irradiance / kPi, prefiltered, albedo);
            EXPECT_EQ(general, expected) << "metallic " << metallic << ", 1/ior " << inverseIor;
        }
}

// KHR_materials_specular's weight 0 removes the dielectric's specular lobe: what is left is the Lambertian
// base colour x E / pi; a metal keeps its F0 = base colour whatever the weight.
TEST(MaterialLayerBrdfs, SpecularWeightZeroLeavesTheDiffuseLobe) {
    const glm::dvec3 base(0.8, 0.4, 0.1), irradiance(2.0), prefiltered(0.9);
    const glm::dvec2 albedo = directionalAlbedo(0.7, 0.4, 1024);
    const glm::dvec3 matte =
        surfaceRadiance(base, 0.0, glm::dvec3(0.04), 0.0, irradiance, irradiance / kPi, prefiltered, albedo);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(matte[c], base[c] * 2.0 / kPi, 1e-15);
    const glm::dvec3 metal =
        surfaceRadiance(base, 1.0, glm::dvec3(0.04), 0.0, irradiance, irradiance / kPi, prefiltered, albedo);
    EXPECT_EQ(metal, metallicRoughnessRadiance(base, 1.0, irradiance, prefiltered, albedo));
    // A coloured F0: at normal incidence on a mirror (scale 1, bias 0) the black dielectric reflects F0 w.
    const glm::dvec3 mirror = surfaceRadiance(glm::dvec3(0.0), 0.0, glm::dvec3(0.08, 0.04, 0.0), 0.5,
                                              glm::dvec3(kPi), glm::dvec3(1.0), glm::dvec3(1.0), {1.0, 0.0});
    EXPECT_NEAR(mirror.r, 0.04, 1e-15);
    EXPECT_NEAR(mirror.g, 0.02, 1e-15);
    EXPECT_NEAR(mirror.b, 0.0, 1e-15);
}

// A white dielectric whose diffuse lobe is lit through it by a uniform sky L (transmitted = L) sends on L:
// what its specular lobe does not reflect it passes on, at every roughness and angle.
TEST(MaterialLayerBrdfs, WhiteTransmissiveSurfaceInAUniformSkyPassesTheSkyOn) {
    const double sky = 0.5;
    for (const double roughness : {0.0, 0.5, 1.0})
        for (const double nDotV : {0.1, 0.5, 1.0}) {
            const glm::dvec2 albedo = directionalAlbedo(nDotV, roughness, 4096);
            const glm::dvec3 radiance =
                surfaceRadiance(glm::dvec3(1.0), 0.0, glm::dvec3(0.04), 1.0, glm::dvec3(kPi * sky),
                                glm::dvec3(sky), glm::dvec3(sky), albedo);
            EXPECT_NEAR(radiance.r, sky, 0.005 * sky) << "roughness " << roughness << ", n.v " << nDotV;
        }
}

TEST(MaterialLayerBrdfs, CharlieSheenDistributionIsNormalized) {
    for (const double roughness : {0.3, 0.5, 1.0}) {
        double sum = 0.0;
        const int steps = 20000;
        for (int i = 0; i < steps; ++i) {
            const double theta = (i + 0.5) / steps * kPi / 2;
            sum += charlieDistribution(std::cos(theta), roughness) * std::cos(theta) * std::sin(theta) *
                   (kPi / 2 / steps) * 2 * kPi;
        }
        // sin^2 is floored at 2^-7 near the pole (three.js's half-float guard), which adds a little.
        EXPECT_NEAR(sum, 1.0, 0.01) << "roughness " << roughness;
    }
}

// three.js's IBLSheenBRDF at roughness 0.5 straight on: a = -8.48 r^2 + 14.3 r - 9.95 = -4.92, b = 1.97 r^2
// - 3.27 r + 0.72 = -0.4225, DG = e^(a + b) + 0.1 (r - 0.25) = 0.029785, / pi; at grazing views it grows
// (the sheen is a rim). Roughness is floored at 0.07, the coat's at 0.0525; the layer below keeps
// 1 - 0.157 max(colour).
TEST(MaterialLayerBrdfs, SheenAndClearcoatFollowThreeJs) {
    EXPECT_NEAR(sheenEnvironmentBrdf(1.0, 0.5), (std::exp(-5.3425) + 0.025) / kPi, 1e-12);
    EXPECT_GT(sheenEnvironmentBrdf(0.1, 0.5), 5.0 * sheenEnvironmentBrdf(1.0, 0.5));
    EXPECT_EQ(sheenEnvironmentBrdf(0.5, 0.0), sheenEnvironmentBrdf(0.5, 0.07));
    EXPECT_NEAR(sheenAlbedoScaling(glm::dvec3(1.0, 0.5, 0.0)), 0.843, 1e-15);
    EXPECT_EQ(sheenAlbedoScaling(glm::dvec3(0.0)), 1.0);
    EXPECT_EQ(clearcoatRoughness(0.0), 0.0525);
    EXPECT_EQ(clearcoatRoughness(0.5), 0.5);
    EXPECT_NEAR(neubeltVisibility(1.0, 1.0), 0.25, 1e-15);
}

// A sheen lit by one light straight above, seen from above: colour x D_Charlie(1) x V_Neubelt(1, 1) x E,
// with D_Charlie(n.h = 1) = (2 + 1/a) (2^-7)^(1/(2a)) / (2 pi) at a = roughness^2.
TEST(MaterialLayerBrdfs, PunctualSheenIsCharlieTimesNeubelt) {
    PunctualLight light{.type = PunctualLight::Type::Directional, .direction = {0.0f, 0.0f, -1.0f}};
    light.intensity = 2.0f;
    const glm::dvec3 n(0, 0, 1);
    const glm::dvec3 radiance =
        punctualSheenRadiance(glm::dvec3(1.0, 0.5, 0.0), 0.5, n, n, glm::dvec3(0.0), {light});
    const double a = 0.25;
    const double d = (2.0 + 1.0 / a) * std::pow(0.0078125, 0.5 / a) / (2.0 * kPi);
    EXPECT_NEAR(radiance.r, d * 0.25 * 2.0, 1e-12);
    EXPECT_NEAR(radiance.g, 0.5 * d * 0.25 * 2.0, 1e-12);
    EXPECT_EQ(radiance.b, 0.0);
    // The lights' metallic-roughness term with the transmission's diffuse weight 0 keeps the highlight only.
    const glm::dvec3 lit = punctualLightRadiance(glm::dvec3(1.0), 0.0, 0.5, n, n, glm::dvec3(0.0), {light},
                                                 glm::dvec3(0.04), 1.0, 1.0);
    const glm::dvec3 passedThrough = punctualLightRadiance(glm::dvec3(1.0), 0.0, 0.5, n, n, glm::dvec3(0.0),
                                                           {light}, glm::dvec3(0.04), 1.0, 0.0);
    EXPECT_NEAR(lit.r - passedThrough.r, (1.0 - 0.04) / kPi * 2.0, 1e-12);
}

} // namespace
} // namespace texgraph
