// texgraph-view --env-rotation and --env-intensity, against identities that hold whatever the map's own
// conventions: turning the environment by +90 degrees about the scene's up draws what turning the whole scene
// (the quad and the camera) by -90 degrees draws, lit and behind, for pbr and classic shading; under a
// uniform sky a white surface returns the sky (the white furnace) times the intensity, and the background is
// the sky times the exposure and the intensity.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texview_run.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kWidth = 96, kHeight = 72;

// An equirectangular sky whose colour changes with the direction everywhere: red with the column, green with
// the row, blue against the column.
fs::path writeVaryingSky(const fs::path& dir) {
    return writeSky(dir / "sky.exr", 64, 32, [](int x, int y) {
        return glm::vec4(static_cast<float>(x) / 63.0f, static_cast<float>(y) / 31.0f,
                         1.0f - static_cast<float>(x) / 63.0f, 1.0f);
    });
}

// A quad at the origin facing +z and a camera 4 units in front of it, both turned by `yawDegrees` about +y.
fs::path turnedScene(const fs::path& dir, double yawDegrees, double metallic) {
    QuadScene scene;
    scene.materials = {{{"pbrMetallicRoughness",
                         {{"baseColorFactor", {0.9, 0.8, 0.7, 1}},
                          {"metallicFactor", metallic},
                          {"roughnessFactor", 0.35}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const double a = yawDegrees * 3.14159265358979 / 180.0;
    const json turn = {0.0, std::sin(a / 2.0), 0.0, std::cos(a / 2.0)};
    scene.extra = {
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.1}}}}}}};
    // R_y(a) (0, 0, 4) = (4 sin a, 0, 4 cos a).
    scene.extraNodes = {
        {{"camera", 0}, {"translation", {4.0 * std::sin(a), 0.0, 4.0 * std::cos(a)}}, {"rotation", turn}}};
    const fs::path file = writeQuadScene(dir, scene);
    json document;
    std::ifstream(file) >> document;
    document["nodes"][0]["rotation"] = turn; // the quad's node
    std::ofstream(file) << document.dump();
    return file;
}

// The fraction of pixels whose channels all agree within 2/255, and the largest difference.
std::pair<double, double> agreement(const Image& a, const Image& b) {
    int agreeing = 0;
    double worst = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            double pixel = 0.0;
            for (int c = 0; c < 3; ++c)
                pixel = std::max(pixel, static_cast<double>(std::abs(a.at(x, y, c) - b.at(x, y, c))));
            agreeing += pixel <= 2.0 / 255;
            worst = std::max(worst, pixel);
        }
    return {static_cast<double>(agreeing) / (a.width * a.height), worst};
}

TEST(TexviewEnvironmentControls, TurningTheEnvironmentIsTurningTheSceneTheOtherWay) {
    const fs::path dir = freshOutputDirectory("texview-environment-turn");
    const fs::path sky = writeVaryingSky(dir);
    for (const auto& [shading, metallic] : {std::pair{"pbr", 0.6}, std::pair{"classic", 1.0}}) {
        SCOPED_TRACE(shading);
        const fs::path still = turnedScene(dir / (std::string(shading) + "-still"), 0.0, metallic);
        const fs::path turned = turnedScene(dir / (std::string(shading) + "-turned"), -90.0, metallic);
        const auto render = [&](const fs::path& scene, const std::string& rotation) {
            return texviewImage(scene, scene.parent_path() / ("view" + rotation + ".exr"),
                                {"--size", std::to_string(kWidth) + "x" + std::to_string(kHeight), "--camera",
                                 "0", "--env", sky.string(), "--env-size", "32", "--tonemap", "none",
                                 "--shading", shading, "--env-rotation", rotation});
        };
        const Image environmentTurned = render(still, "90"), sceneTurned = render(turned, "0");
        const Image unturned = render(still, "0");
        ASSERT_FALSE(environmentTurned.empty() || sceneTurned.empty() || unturned.empty());
        const auto [same, worst] = agreement(environmentTurned, sceneTurned);
        const auto [before, unused] = agreement(environmentTurned, unturned);
        std::cout << "[" << shading << "] environment +90 against scene -90: " << 100.0 * same
                  << " % of pixels within 2/255 (worst " << worst * 255.0 << "/255); against no turn "
                  << 100.0 * before << " %\n";
        EXPECT_GT(same, 0.99);
        EXPECT_LT(before, 0.5) << "the turn changes the picture";
    }
}

TEST(TexviewEnvironmentControls, IntensityScalesTheSkysLightAndTheBackground) {
    const fs::path dir = freshOutputDirectory("texview-environment-intensity");
    const fs::path sky = writeUniformSky(dir, 0.5f);
    QuadScene scene;
    scene.materials = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    const fs::path file = writeQuadScene(dir, scene);
    for (const auto& [exposure, intensity] :
         {std::pair{1.0, 1.5}, std::pair{2.0, 0.5}, std::pair{1.0, 1.0}}) {
        const Image image = texviewImage(
            file, dir / ("view-" + std::to_string(exposure) + "-" + std::to_string(intensity) + ".exr"),
            {"--size", "64x64", "--env", sky.string(), "--env-size", "32", "--tonemap", "none", "--exposure",
             std::to_string(exposure), "--env-intensity", std::to_string(intensity)});
        ASSERT_FALSE(image.empty());
        const double expected = 0.5 * exposure * intensity;
        std::cout << "exposure " << exposure << ", intensity " << intensity << ": centre "
                  << image.at(32, 32, 1) << ", corner " << image.at(0, 0, 1) << ", expected " << expected
                  << "\n";
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(image.at(32, 32, c), expected, 0.01) << "the white furnace, channel " << c;
            EXPECT_NEAR(image.at(0, 0, c), expected, 0.004) << "the background, channel " << c;
        }
    }
}

} // namespace
} // namespace texgraph::testing
