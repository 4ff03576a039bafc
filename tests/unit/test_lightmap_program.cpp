// texgraph-bake as a user runs it: a built-in scene and BoxTextured write their outputs and exit 0; usage
// errors exit 2; a missing, malformed or unreadable model exits 1 with a message naming the file and leaves
// no output behind.
#include "run_program.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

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
}

TEST_F(Texbake, BoxTexturedWritesItsOutputs) {
    const fs::path model = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models/BoxTextured/glTF/BoxTextured.gltf";
    if (!fs::exists(model)) GTEST_SKIP() << model.string() << ": ../shared is absent";
    const auto lights = fs::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / ".." / "bake" / "box_lights.json";
    const auto out = dir_ / "box";
    const auto result = runProgram("texgraph-bake", {model.string(), "--out", out.string(), "--lights",
                                                     lights.string(), "--atlas-size", "64"});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* file : {"BoxTextured_lightmap.exr", "BoxTextured_lightmap.png", "BoxTextured.gltf",
                             "BoxTextured.bin", "CesiumLogoFlat.png"})
        EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
}

TEST_F(Texbake, UsageErrorsExitTwo) {
    for (const std::vector<std::string>& arguments :
         {std::vector<std::string>{"--out", (dir_ / "x").string()},
          std::vector<std::string>{"model.gltf", "--builtin", "room", "--out", (dir_ / "x").string()},
          std::vector<std::string>{"--builtin", "room", "--out", (dir_ / "x").string(), "--angle", "95"}}) {
        const auto result = runProgram("texgraph-bake", arguments);
        EXPECT_EQ(result.exitCode, 2) << result.output;
        EXPECT_NE(result.output.find("Usage"), std::string::npos) << result.output;
    }
    EXPECT_EQ(filesIn(dir_), 0u);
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
