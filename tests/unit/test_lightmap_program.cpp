// texgraph-bake as a user runs it: a built-in scene and BoxTextured write their outputs and exit 0; usage
// errors exit 2; a missing, malformed or unreadable model exits 1 with a message naming the file and leaves
// no output behind.
#include "gltf_builder.hpp"
#include "run_program.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <regex>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

class Texbake : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) /
               ("texbake-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    std::size_t filesIn(const fs::path& folder) const {
        if (!fs::exists(folder)) return 0;
        return static_cast<std::size_t>(std::distance(fs::recursive_directory_iterator(folder), {}));
    }
    fs::path dir_;
};

TEST_F(Texbake, BuiltinRoomWritesItsOutputs) {
    const auto out = dir_ / "room";
    const auto result =
        runProgram("texgraph-bake", {"--builtin", "room", "--out", out.string(), "--texels-per-unit", "8",
                                     "--atlas-size", "256", "--ao", "4"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* file : {"room_lightmap.exr", "room_lightmap.png", "room.gltf", "room.bin"})
        EXPECT_TRUE(fs::is_regular_file(out / file)) << file << "\n" << result.output;
    EXPECT_NE(result.output.find("baking 100%"), std::string::npos) << "progress, as lines in a log\n"
                                                                    << result.output;
    // Each stage's last line says how long it took: "texgraph-bake: baking 100% in 0.4 s".
    const std::regex took("texgraph-bake: (charting|baking|dilating) 100% in [0-9.]+ (s|min)\n");
    EXPECT_EQ(std::distance(std::sregex_iterator(result.output.begin(), result.output.end(), took),
                            std::sregex_iterator()),
              3)
        << result.output;
    // A line before the end gives the time left, once there is a rate to go on.
    const std::regex early("texgraph-bake: [a-z]+ +(0|50)%[^\n]*\n");
    const std::regex left("texgraph-bake: [a-z]+ +[0-9]+%(, about [0-9.]+ (s|min) left)?\n");
    for (auto line = std::sregex_iterator(result.output.begin(), result.output.end(), early);
         line != std::sregex_iterator(); ++line)
        EXPECT_TRUE(std::regex_match(line->str(), left)) << line->str();
}

// A chart that gets fewer than 4 x 4 texels is reported with its mesh and the density that would give it
// 4 x 4: WaterBottle at 16 texels per unit (the whole bottle about 5 texels tall) is 35 charts, each too
// small; the built-in room's charts are all large enough, and nothing is said.
TEST_F(Texbake, ChartsWithTooFewTexelsAreReported) {
    const auto room = runProgram("texgraph-bake", {"--builtin", "room", "--out", (dir_ / "room").string()});
    ASSERT_EQ(room.exitCode, 0) << room.output;
    EXPECT_EQ(room.output.find("texels (the thinnest"), std::string::npos) << room.output;
    const fs::path model = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models/WaterBottle/glTF/WaterBottle.gltf";
    if (!fs::exists(model)) GTEST_SKIP() << model.string() << ": ../shared is absent";
    const auto bottle = runProgram(
        "texgraph-bake", {model.string(), "--out", (dir_ / "bottle").string(), "--texels-per-unit", "16"});
    ASSERT_EQ(bottle.exitCode, 0) << bottle.output;
    const std::regex warning(
        "texgraph-bake: warning: [^\n]*mesh 0 \"WaterBottle\"[^\n]*: ([0-9]+) of \\1 charts get "
        "fewer than 4 x 4 texels \\(the thinnest is [0-9.e-]+ units across\\); "
        "--texels-per-unit [0-9]+ would give each 4 x 4\n");
    EXPECT_TRUE(std::regex_search(bottle.output, warning)) << bottle.output;
}

// The chart report: two triangles folded by 8 degrees along their shared edge are one chart (within the
// 30-degree crease angle), projected onto the plane of their mean normal, halfway between them: each
// one's map compresses by cos 4 = 0.997564 across the fold, so the smallest singular value, the 1 %
// percentile and the area-weighted mean are all that.
TEST_F(Texbake, ChartReportGivesTheProjectionsStretch) {
    const double tilt = glm::radians(8.0);
    texgraph::testing::GltfBuilder b;
    auto& d = b.document();
    const float s = static_cast<float>(std::sin(tilt)), c = static_cast<float>(std::cos(tilt));
    const int position = b.accessor<float>({0, 0, 0, 1, 0, 0, 0, 0, -1, 0, s, c}, 5126, "VEC3");
    d["accessors"][position]["min"] = {0, 0, -1};
    d["accessors"][position]["max"] = {1, s, c};
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 3, 1}, 5123, "SCALAR");
    d["meshes"] = nlohmann::json::array(
        {{{"primitives",
           nlohmann::json::array({{{"attributes", {{"POSITION", position}}}, {"indices", indices}}})}}});
    d["nodes"] = nlohmann::json::array({{{"mesh", 0}}});
    d["scenes"] = nlohmann::json::array({{{"nodes", {0}}}});
    const fs::path model = b.write(dir_ / "fold");
    const auto result = runProgram(
        "texgraph-bake", {model.string(), "--out", (dir_ / "fold-out").string(), "--texels-per-unit", "16"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    const std::regex report(
        "texgraph-bake: 1 chart; stretch: smallest singular value ([0-9.]+) \\(99 % of the area at least "
        "([0-9.]+), area-weighted mean ([0-9.]+)\\); 16 texels per unit in the charts' planes, at least "
        "([0-9.]+) on 99 % of the surface\n");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(result.output, match, report)) << result.output;
    const double halfTilt = std::cos(tilt / 2.0);
    EXPECT_NEAR(std::stod(match[1]), halfTilt, 1e-5);
    EXPECT_NEAR(std::stod(match[2]), halfTilt, 1e-5);
    EXPECT_NEAR(std::stod(match[3]), halfTilt, 1e-5);
    EXPECT_NEAR(std::stod(match[4]), 16.0 * halfTilt, 1e-3);
}

// Without --texels-per-unit the density gives the scene's surface about 65536 texels, and without
// --atlas-size the atlas is the smallest multiple of 16 that holds every chart unsplit: the built-in room
// at 20.9 texels per unit fills 69 % of 320 x 320, BoxTextured's six faces 63 % of 336 x 336 (two rows of
// three squares), WaterBottle's 82 charts 88 % of 368 x 368 at 746 texels per unit.
TEST_F(Texbake, WithoutAnAtlasSizeTheSmallestThatHoldsTheChartsIsChosen) {
    const auto atlasLine = [&](const std::vector<std::string>& arguments) {
        const auto result = runProgram("texgraph-bake", arguments);
        EXPECT_EQ(result.exitCode, 0) << result.output;
        std::smatch match;
        const std::regex line(
            "charts \\(0 split\\) in 1 ([0-9]+x[0-9]+) atlas\\(es\\), ([0-9]+)% used "
            "\\([0-9]+% in the charts' bilinear footprints, [0-9]+% under triangles\\) at ([0-9.]+) "
            "texels per unit");
        return std::regex_search(result.output, match, line)
                   ? match[1].str() + " " + match[2].str() + "% " + match[3].str()
                   : result.output;
    };
    EXPECT_EQ(atlasLine({"--builtin", "room", "--out", (dir_ / "room").string()}), "320x320 69% 20.9");
    const fs::path models = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models";
    if (!fs::exists(models)) GTEST_SKIP() << models.string() << ": ../shared is absent";
    const auto lights = fs::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / ".." / "bake" / "box_lights.json";
    EXPECT_EQ(atlasLine({(models / "BoxTextured/glTF/BoxTextured.gltf").string(), "--lights", lights.string(),
                         "--out", (dir_ / "box").string()}),
              "336x336 63% 105");
    EXPECT_EQ(atlasLine({(models / "WaterBottle/glTF/WaterBottle.gltf").string(), "--out",
                         (dir_ / "bottle").string()}),
              "368x368 88% 746");
}

// The figures docs/texbake.md gives for the shared models at texgraph-bake's defaults: the chart count may
// not grow and the atlas use may not fall below them (and never below 60 %); a change to charting or
// packing that moves them updates them here and there.
TEST_F(Texbake, ChartCountsAndAtlasUseOnTheSharedModelsHoldTheirFigures) {
    const fs::path models = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models";
    if (!fs::exists(models)) GTEST_SKIP() << models.string() << ": ../shared is absent";
    struct Figure {
        const char* model;
        int charts, usedPercent;
    };
    for (const Figure& figure :
         {Figure{"WaterBottle", 82, 88}, Figure{"BoxTextured", 6, 63}, Figure{"CesiumMan", 59, 86},
          Figure{"ClearCoatTest", 361, 94}, Figure{"MaterialsVariantsShoe", 255, 91},
          Figure{"LightsPunctualLamp", 183, 91}, Figure{"SpecularTest", 400, 90},
          Figure{"TransmissionTest", 180, 90}, Figure{"TextureSettingsTest", 36, 65},
          Figure{"NormalTangentTest", 110, 90}}) {
        const fs::path model = models / figure.model / "glTF" / (std::string(figure.model) + ".gltf");
        const auto result =
            runProgram("texgraph-bake", {model.string(), "--out", (dir_ / figure.model).string()});
        ASSERT_EQ(result.exitCode, 0) << result.output;
        std::smatch match;
        const std::regex line(
            ": [0-9]+ meshes, ([0-9]+) charts \\(0 split\\) in 1 [0-9x]+ atlas\\(es\\), ([0-9]+)% used");
        ASSERT_TRUE(std::regex_search(result.output, match, line)) << result.output;
        const int charts = std::stoi(match[1]), used = std::stoi(match[2]);
        std::cout << figure.model << ": " << charts << " charts, " << used << " % of the atlas used\n";
        EXPECT_LE(charts, figure.charts) << figure.model;
        EXPECT_GE(used, std::max(60, figure.usedPercent - 1)) << figure.model;
    }
}

// WaterBottle at the defaults: every chart holds texel centres of its own (none is baked at a sliver's
// centroid), and the few charts under 4 x 4 texels are at least a texel across: no chart is a sliver.
TEST_F(Texbake, WaterBottleAtTheDefaultsHasNoSliverCharts) {
    const fs::path model = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models/WaterBottle/glTF/WaterBottle.gltf";
    if (!fs::exists(model)) GTEST_SKIP() << model.string() << ": ../shared is absent";
    const auto result = runProgram("texgraph-bake", {model.string(), "--out", (dir_ / "bottle").string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    EXPECT_NE(result.output.find(" texels baked (0 at sliver centroids)"), std::string::npos)
        << result.output;
    std::smatch match;
    const std::regex density("at ([0-9.]+) texels per unit");
    ASSERT_TRUE(std::regex_search(result.output, match, density)) << result.output;
    const double texelsPerUnit = std::stod(match[1]);
    const std::regex thinnest("the thinnest is ([0-9.e-]+) units across");
    if (std::regex_search(result.output, match, thinnest))
        EXPECT_GE(std::stod(match[1]) * texelsPerUnit, 1.0) << result.output;
}

TEST_F(Texbake, BoxTexturedWritesItsOutputs) {
    const fs::path model = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models/BoxTextured/glTF/BoxTextured.gltf";
    if (!fs::exists(model)) GTEST_SKIP() << model.string() << ": ../shared is absent";
    const auto lights = fs::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / ".." / "bake" / "box_lights.json";
    const auto out = dir_ / "box";
    const auto result =
        runProgram("texgraph-bake", {model.string(), "--out", out.string(), "--lights", lights.string(),
                                     "--atlas-size", "64", "--texels-per-unit", "16"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* file : {"BoxTextured_lightmap.exr", "BoxTextured_lightmap.png", "BoxTextured.gltf",
                             "BoxTextured.bin", "CesiumLogoFlat.png"})
        EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
}

TEST_F(Texbake, UsageErrorsExitTwo) {
    for (const std::vector<std::string>& arguments :
         {std::vector<std::string>{"--out", (dir_ / "x").string()},
          std::vector<std::string>{"model.gltf", "--builtin", "room", "--out", (dir_ / "x").string()},
          std::vector<std::string>{"--builtin", "room", "--out", (dir_ / "x").string(), "--angle", "95"},
          std::vector<std::string>{"--builtin", "room", "--out", (dir_ / "x").string(), "--bounces", "17"},
          std::vector<std::string>{"--builtin", "room", "--out", (dir_ / "x").string(), "--samples", "0"},
          std::vector<std::string>{"--builtin", "room", "--out", (dir_ / "x").string(), "--plane-angle",
                                   "-1"}}) {
        const auto result = runProgram("texgraph-bake", arguments);
        EXPECT_EQ(result.exitCode, 2) << result.output;
        EXPECT_NE(result.output.find("(see texgraph-bake --help)"), std::string::npos) << result.output;
    }
    EXPECT_EQ(filesIn(dir_), 0u);
}

TEST_F(Texbake, AMissingSkyExitsOneNamingItAndWritesNothing) {
    const auto missing = (dir_ / "no-sky.hdr").string();
    const auto result = runProgram("texgraph-bake",
                                   {"--builtin", "room", "--out", (dir_ / "out").string(), "--env", missing});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find("no-sky.hdr"), std::string::npos) << result.output;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Texbake, AMissingModelExitsOneAndWritesNothing) {
    const auto missing = (dir_ / "missing.gltf").string();
    const auto out = dir_ / "out";
    const auto result = runProgram("texgraph-bake", {missing, "--out", out.string()});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(missing + ": no such file"), std::string::npos) << result.output;
    EXPECT_EQ(filesIn(out), 0u);
}

TEST_F(Texbake, ABadLightsFileExitsOneNamingThePath) {
    const auto lights = dir_ / "lights.json";
    std::ofstream(lights)
        << R"({"lights": [{"type": "point", "position": [0, 1, 0], "intensity": "bright"}]})";
    const auto out = dir_ / "out";
    const auto result = runProgram(
        "texgraph-bake", {"--builtin", "plane-point", "--out", out.string(), "--lights", lights.string()});
    EXPECT_EQ(result.exitCode, 1) << result.output;
    EXPECT_NE(result.output.find(lights.string() + ": lights[0].intensity: expected a number, got a string"),
              std::string::npos)
        << result.output;
    EXPECT_EQ(filesIn(out), 0u);
}

} // namespace
} // namespace texgraph::testing
