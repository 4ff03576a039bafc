// The lights file: every light type and the ambient-occlusion settings read back as written, and every
// mistake names the file and the JSON path of the culprit.
#include "texgraph/error.hpp"
#include "texgraph/lightmap_lights.hpp"

#include <filesystem>
#include <gtest/gtest.h>

namespace texgraph::lightmap {
namespace {

std::string errorOf(std::string_view json) {
    try {
        parseLights(json, "lights.json");
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

TEST(LightmapLightsJson, ReadsEveryLightType) {
    const LightSet set = parseLights(R"({
        "lights": [
            {"type": "point", "position": [1, 2, 3], "color": [1, 0.5, 0.25], "intensity": 10},
            {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "innerConeDegrees": 10,
             "outerConeDegrees": 20, "intensity": 30},
            {"type": "directional", "direction": [0.3, -1, 0.2], "color": [1, 1, 0.9], "irradiance": 0.8}
        ],
        "ambientOcclusion": {"samples": 32, "maxDistance": 2.5, "irradiance": 0.1, "seed": 9}
    })",
                                     "lights.json");
    ASSERT_EQ(set.lights.size(), 3u);
    const auto& point = std::get<PointLight>(set.lights[0]);
    EXPECT_EQ(point.position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(point.color, glm::dvec3(1, 0.5, 0.25));
    EXPECT_EQ(point.intensity, 10.0);
    const auto& spot = std::get<SpotLight>(set.lights[1]);
    EXPECT_EQ(spot.innerConeDegrees, 10.0);
    EXPECT_EQ(spot.outerConeDegrees, 20.0);
    EXPECT_EQ(spot.color, glm::dvec3(1.0)) << "colour defaults to white";
    const auto& sun = std::get<DirectionalLight>(set.lights[2]);
    EXPECT_NEAR(sun.irradiance, 0.8, 1e-7);
    EXPECT_EQ(set.ambientOcclusion.samples, 32);
    EXPECT_NEAR(set.ambientOcclusion.maxDistance, 2.5, 1e-7);
    EXPECT_EQ(set.ambientOcclusion.seed, 9u);
}

TEST(LightmapLightsJson, ErrorsNameThePath) {
    EXPECT_EQ(errorOf(R"({"lights": [{"type": "point", "position": [0, 1, 0], "intensity": 1},
                                     {"type": "point", "position": [0, 1, 0], "intensity": "bright"}]})"),
              "lights.json: lights[1].intensity: expected a number, got a string");
    EXPECT_EQ(errorOf(R"({"lights": [{"type": "point", "position": [0, 1], "intensity": 1}]})"),
              "lights.json: lights[0].position: expected an array of 3 numbers, got 2 elements");
    EXPECT_EQ(errorOf(R"({"lights": [{"type": "point", "intensity": 1}]})"),
              "lights.json: lights[0]: missing \"position\"");
    EXPECT_EQ(errorOf(R"({"lights": [{"type": "area", "intensity": 1}]})"),
              "lights.json: lights[0].type: unknown light type \"area\" (expected one of point, spot, "
              "directional)");
    EXPECT_EQ(
        errorOf(
            R"({"lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": 1, "intensity": 2}]})"),
        "lights.json: lights[0]: unknown key \"intensity\"");
    EXPECT_EQ(errorOf(R"({"lights": [{"type": "directional", "direction": [0, 0, 0], "irradiance": 1}]})"),
              "lights.json: lights[0].direction: must not be the zero vector");
    EXPECT_EQ(errorOf(R"({"lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                      "innerConeDegrees": 30, "outerConeDegrees": 20, "intensity": 1}]})"),
              "lights.json: lights[0].innerConeDegrees: must not exceed outerConeDegrees");
    EXPECT_EQ(
        errorOf(
            R"({"lights": [{"type": "point", "position": [0, 1, 0], "color": [1, -1, 1], "intensity": 1}]})"),
        "lights.json: lights[0].color: colour components must not be negative");
    EXPECT_EQ(errorOf(R"({"lights": [], "ambientOcclusion": {"samples": 2.5}})"),
              "lights.json: ambientOcclusion.samples: expected an integer, got 2.5");
    EXPECT_EQ(errorOf(R"({"light": []})"), "lights.json: unknown key \"light\"");
    EXPECT_EQ(errorOf(R"({})"), "lights.json: missing \"lights\"");
    EXPECT_EQ(errorOf(R"([1, 2])"), "lights.json: expected an object, got an array");
    const std::string syntax = errorOf(R"({"lights": [}")");
    EXPECT_EQ(syntax.rfind("lights.json: invalid JSON: ", 0), 0u) << syntax;
}

TEST(LightmapLightsJson, AMissingFileIsNamed) {
    try {
        readLightsFile("no/such/lights.json");
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(), "no/such/lights.json: cannot read the lights file");
    }
}

TEST(LightmapLightsJson, TheSampleLightsFileParses) {
    const auto sample =
        std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / ".." / "bake" / "box_lights.json";
    const LightSet set = readLightsFile(sample);
    EXPECT_FALSE(set.lights.empty());
}

TEST(LightmapLightsJson, SpotAttenuationFollowsKhrLightsPunctual) {
    const SpotLight spot{.innerConeDegrees = 20, .outerConeDegrees = 40};
    EXPECT_EQ(spotAttenuation(spot, std::cos(glm::radians(10.0))), 1.0);
    EXPECT_EQ(spotAttenuation(spot, std::cos(glm::radians(50.0))), 0.0);
    const double middle = 0.5 * (std::cos(glm::radians(20.0)) + std::cos(glm::radians(40.0)));
    EXPECT_NEAR(spotAttenuation(spot, middle), 0.25, 1e-12) << "the square of a ramp linear in cos";
    const SpotLight hard{.innerConeDegrees = 30, .outerConeDegrees = 30};
    EXPECT_EQ(spotAttenuation(hard, std::cos(glm::radians(29.9))), 1.0);
    EXPECT_EQ(spotAttenuation(hard, std::cos(glm::radians(30.1))), 0.0);
}

} // namespace
} // namespace texgraph::lightmap
