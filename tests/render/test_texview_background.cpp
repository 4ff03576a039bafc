// texgraph-view --background: the environment behind the scene, through the pass graph (an ENV_CUBE stage
// on a sphere around the eye). Against what it must show: an environment whose upper half is white and
// lower half black puts, for a camera looking along the horizon, white above the middle row and black
// below it (as wide a band between as the map's resolution gives); blurred, a wider band; a colour fills
// every pixel the scene leaves; a debug view keeps the clear colour.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texview_run.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kWidth = 96, kHeight = 64;

// A 2:1 equirectangular map: white above the horizon, black below (rows run from the zenith down).
fs::path writeHorizonSky(const fs::path& dir) {
    return writeSky(dir / "horizon.exr", 64, 32,
                    [](int, int y) { return y < 16 ? glm::vec4(1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); });
}

// A small quad far below the view's middle, so that nearly all the picture is background.
fs::path smallScene(const fs::path& dir) {
    QuadScene scene;
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.6, 0.2, 1}}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    // A camera 6 units in front of the quad's centre, level with it, looking along -z: the horizon is the
    // middle row.
    scene.extra = {
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.1}}}}}}};
    scene.extraNodes = {{{"camera", 0}, {"translation", {0, 0, 6}}}};
    return writeQuadScene(dir, scene);
}

Image render(const fs::path& scene, const fs::path& sky, const std::vector<std::string>& extra) {
    std::vector<std::string> arguments{"--size",     std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                       "--camera",   "0",
                                       "--env",      sky.string(),
                                       "--env-size", "32"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return texviewImage(scene, scene.parent_path() / ("view-" + std::to_string(extra.size()) + ".exr"),
                        arguments);
}

// How many pixels of column `x` from the top are white (> 0.99), black (< 0.01) and between.
struct Column {
    int white = 0, black = 0, between = 0;
};
Column column(const Image& image, int x) {
    Column c;
    for (int y = 0; y < image.height; ++y) {
        const float v = image.at(x, y, 0);
        (v > 0.99f ? c.white : v < 0.01f ? c.black : c.between) += 1;
    }
    return c;
}

TEST(TexviewBackground, TheEnvironmentShowsItsHorizonWhereTheCameraLooks) {
    const auto dir = freshOutputDirectory("texview-background");
    const fs::path sky = writeHorizonSky(dir);
    const fs::path scene = smallScene(dir);
    const Image sharp = render(scene, sky, {}); // --env given: the environment is the default background
    ASSERT_FALSE(sharp.empty());
    // Away from the quad (which covers the middle columns' centre), each column: as many white rows above the
    // middle as black below, with the band between no wider than the map's own filtering gives: the 64 x 32
    // source has 5.6 degrees per texel, bilinear spans two (11.25 degrees), and a row here is 51.6 / 64 =
    // 0.8 degrees, so at most 14 rows, plus a row for the cube it is resampled into.
    for (const int x : {2, 10, kWidth - 3}) {
        const Column c = column(sharp, x);
        std::cout << "column " << x << ": " << c.white << " white, " << c.between << " between, " << c.black
                  << " black\n";
        EXPECT_NEAR(c.white, c.black, 1) << "column " << x << ": the horizon is the middle row";
        EXPECT_LE(c.between, 15) << "column " << x;
        EXPECT_GT(sharp.at(x, 0, 0), 0.99f) << "the top row looks up, at the white half";
        EXPECT_LT(sharp.at(x, kHeight - 1, 0), 0.01f) << "the bottom row looks down, at the black half";
    }
    const Image blurred = render(scene, sky, {"--background", "blur"});
    ASSERT_FALSE(blurred.empty());
    const Column b = column(blurred, 2), s = column(sharp, 2);
    std::cout << "blurred column 2: " << b.white << " white, " << b.between << " between, " << b.black
              << " black\n";
    EXPECT_GT(b.between, s.between + 4) << "blurring widens the horizon's band";
    EXPECT_GT(blurred.at(2, 0, 0), 0.9f);
    EXPECT_LT(blurred.at(2, kHeight - 1, 0), 0.1f);
}

TEST(TexviewBackground, AColourOrADebugViewFillsWhatTheSceneLeaves) {
    const auto dir = freshOutputDirectory("texview-background-colour");
    const fs::path sky = writeHorizonSky(dir);
    const fs::path scene = smallScene(dir);
    const Image coloured = render(scene, sky, {"--background", "1,0.5,0"});
    ASSERT_FALSE(coloured.empty());
    for (const auto [x, y] :
         {std::pair{0, 0}, std::pair{kWidth - 1, kHeight - 1}, std::pair{3, kHeight / 2}}) {
        EXPECT_NEAR(coloured.at(x, y, 0), 1.0f, 1e-3) << x << ", " << y;
        EXPECT_NEAR(coloured.at(x, y, 1), 0.5f, 1e-3) << x << ", " << y;
        EXPECT_NEAR(coloured.at(x, y, 2), 0.0f, 1e-3) << x << ", " << y;
    }
    const Image debug = render(scene, sky, {"--debug-view", "base-color"});
    ASSERT_FALSE(debug.empty());
    EXPECT_NEAR(debug.at(0, 0, 0), 0.1f, 1e-3) << "a debug view shows its input over the clear colour";
    const auto bad = runProgram("texgraph-view", {scene.string(), "--background", "1,2,0"},
                                {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.output.find("expected env, blur or R,G,B with each in [0, 1]"), std::string::npos)
        << bad.output;
}

} // namespace
} // namespace texgraph::testing
