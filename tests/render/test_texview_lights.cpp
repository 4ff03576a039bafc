// KHR_lights_punctual through texgraph-view, against closed forms: a grey rough dielectric quad (base 0.5,
// roughness 1, metallic 0) under a black sky, seen straight on through an orthographic camera. Where the
// light, the normal and the eye all lie along +z, the glTF BRDF is ((1 - F0) c / pi + F0 D V) with F0 = 0.04,
// D = 1 / (pi alpha^2) = 1 / pi and V = 1/4: 0.49 / pi per unit of irradiance. A point light at distance 1
// gives its intensity as irradiance, a range window takes (1 - (d / range)^4), a spot light is dark outside
// its outer cone, a directional light gives its lux; elsewhere on the quad the picture is the
// double-precision twin (punctualLightRadiance) at the pixel's position. LightsPunctualLamp renders with its
// lights and without.
#include "gltf_builder.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/image_lighting.hpp"
#include "texview_run.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kSize = 64; // the camera shows x and y in [-1, 1]
constexpr double kPi = 3.14159265358979323846;

fs::path litQuad(const fs::path& dir, const json& light) {
    fs::create_directories(dir);
    Image black(8, 4, 4, ColorSpace::Linear, Precision::F32);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            black.at(x, y, 3) = 1.0f;
    writeImage(dir / "black.exr", black);
    GltfBuilder b;
    json& d = b.document();
    const int position = b.accessor<float>({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, 5126, "VEC3");
    const int normal = b.accessor<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, 5126, "VEC3");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, 5123, "SCALAR");
    d["materials"] = json::array(
        {{{"pbrMetallicRoughness",
           {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}}});
    d["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}},
                                       {"indices", indices},
                                       {"material", 0}}})}}});
    d["cameras"] =
        json::array({{{"type", "orthographic"},
                      {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}}});
    // The light's node at (0, 0, 1), shining down its -z onto the quad.
    d["nodes"] = json::array(
        {{{"mesh", 0}},
         {{"camera", 0}, {"translation", {0, 0, 5}}},
         {{"translation", {0, 0, 1}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}});
    d["scenes"] = json::array({{{"nodes", {0, 1, 2}}}});
    d["extensionsUsed"] = {"KHR_lights_punctual"};
    d["extensions"] = {{"KHR_lights_punctual", {{"lights", json::array({light})}}}};
    return b.write(dir);
}

Image render(const fs::path& scene, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> arguments{
        "--size", std::to_string(kSize) + "x" + std::to_string(kSize), "--camera",   "0",
        "--env",  (scene.parent_path() / "black.exr").string(),        "--env-size", "16"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return texviewImage(scene, scene.parent_path() / "view.exr", arguments);
}

// The mean red of the 2 x 2 pixels around the centre, which straddle (0, 0) by half a pixel each way.
double centre(const Image& image) {
    double sum = 0.0;
    for (int y = kSize / 2 - 1; y <= kSize / 2; ++y)
        for (int x = kSize / 2 - 1; x <= kSize / 2; ++x)
            sum += image.at(x, y, 0);
    return sum / 4.0;
}

// A pixel's centre on the quad, in world units.
glm::dvec3 worldAt(int x, int y) {
    return {-1.0 + (x + 0.5) * 2.0 / kSize, 1.0 - (y + 0.5) * 2.0 / kSize, 0.0};
}

const fs::path kOutput = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "texview-lights";

TEST(TexviewLights, APointLightAtUnitDistanceGivesItsIntensityAsIrradiance) {
    const fs::path file = litQuad(kOutput / "point", {{"type", "point"}, {"intensity", 2.0}});
    const Image image = render(file);
    ASSERT_FALSE(image.empty());
    // Half a pixel off the axis on each side: n.l and the distance differ from the axis by under 1e-3.
    const double expected = 0.49 / kPi * 2.0;
    std::cout << "point light: centre " << centre(image) << ", closed form " << expected << "\n";
    EXPECT_NEAR(centre(image), expected, 2e-3);
    // Off the axis, the double-precision twin at the pixel's own position and direction to the eye.
    PunctualLight light{.type = PunctualLight::Type::Point, .position = {0, 0, 1}, .intensity = 2.0f};
    for (const auto [x, y] : {std::pair{48, 40}, std::pair{10, 20}, std::pair{60, 60}}) {
        const glm::dvec3 p = worldAt(x, y);
        const glm::dvec3 twin = punctualLightRadiance(glm::dvec3(0.5), 0.0, 1.0, {0, 0, 1},
                                                      glm::normalize(glm::dvec3(0, 0, 5) - p), p, {light});
        EXPECT_NEAR(image.at(x, y, 0), twin.r, 2e-3) << "pixel " << x << ", " << y;
    }
    const Image off = render(file, {"--punctual-lights", "off"});
    ASSERT_FALSE(off.empty());
    EXPECT_LT(centre(off), 1e-4) << "--punctual-lights off: a black sky alone";
}

TEST(TexviewLights, ARangeWindowsTheFalloff) {
    const Image image =
        render(litQuad(kOutput / "range", {{"type", "point"}, {"intensity", 2.0}, {"range", 2.0}}));
    ASSERT_FALSE(image.empty());
    EXPECT_NEAR(centre(image), 0.49 / kPi * 2.0 * (1.0 - std::pow(0.5, 4.0)), 2e-3);
}

TEST(TexviewLights, ASpotLightsItsConeOnly) {
    const Image image =
        render(litQuad(kOutput / "spot", {{"type", "spot"},
                                          {"intensity", 2.0},
                                          {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.3}}}}));
    ASSERT_FALSE(image.empty());
    EXPECT_NEAR(centre(image), 0.49 / kPi * 2.0, 2e-3) << "inside the inner cone";
    // x = 0.6 is atan(0.6) = 0.54 rad off the axis, beyond the outer cone.
    const int outside = static_cast<int>((0.6 + 1.0) / 2.0 * kSize);
    EXPECT_LT(image.at(outside, kSize / 2, 0), 1e-4) << "outside the outer cone";
}

TEST(TexviewLights, ADirectionalLightGivesItsLux) {
    const Image image =
        render(litQuad(kOutput / "directional", {{"type", "directional"}, {"intensity", 1.5}}));
    ASSERT_FALSE(image.empty());
    // The same everywhere on the quad: the eye's direction varies, but at roughness 1 little.
    EXPECT_NEAR(centre(image), 0.49 / kPi * 1.5, 2e-3);
}

TEST(TexviewLights, LightsPunctualLampIsLitByItsLamps) {
    const fs::path model = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models" / "LightsPunctualLamp" /
                           "glTF" / "LightsPunctualLamp.gltf";
    if (!fs::exists(model)) GTEST_SKIP() << model.string() << ": ../shared is absent";
    fs::create_directories(kOutput / "lamp");
    std::vector<Image> images;
    for (const char* lights : {"on", "off"}) {
        const fs::path out = kOutput / "lamp" / (std::string(lights) + ".exr");
        const auto run = runProgram("texgraph-view",
                                    {model.string(), "--out", out.string(), "--size", "128x128", "--explain",
                                     "--punctual-lights", lights},
                                    {{"TEXGRAPH_VALIDATION", "1"}});
        ASSERT_EQ(run.exitCode, 0) << run.output;
        if (std::string(lights) == "on")
            EXPECT_NE(run.output.find("extension KHR_lights_punctual: point, spot and directional lights"),
                      std::string::npos)
                << run.output;
        images.push_back(readImage(out, ColorSpace::Linear));
    }
    // The lamps add light: no pixel darker with them, and a share of the picture brighter.
    int brighter = 0, darker = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const float on = images[0].at(x, y, 0) + images[0].at(x, y, 1) + images[0].at(x, y, 2);
            const float off = images[1].at(x, y, 0) + images[1].at(x, y, 1) + images[1].at(x, y, 2);
            brighter += on > off + 0.01f;
            darker += on < off - 1e-4f;
        }
    std::cout << "LightsPunctualLamp: " << brighter << " pixels brighter with the lamps, " << darker
              << " darker\n";
    EXPECT_GT(brighter, 128 * 128 / 100);
    EXPECT_EQ(darker, 0);
}

} // namespace
} // namespace texgraph::testing
