// Every program that reads a file takes it by a bare name in the current folder ("scene.gltf", not
// "./scene.gltf"): a bare name has an empty parent path, which std::filesystem::absolute refuses.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image.hpp"
#include "texgraph/image_io.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

void expectRunsInFolder(const fs::path& folder, const std::string& program,
                        const std::vector<std::string>& arguments, const fs::path& output) {
    fs::remove_all(folder / output);
    const auto result = runProgram(program, arguments, {{"TEXGRAPH_VALIDATION", "1"}}, folder);
    EXPECT_EQ(result.exitCode, 0) << program << " in " << folder << ":\n" << result.output;
    EXPECT_TRUE(fs::exists(folder / output)) << program << " wrote no " << output << "\n" << result.output;
}

TEST(BareFileNames, EveryProgramReadsAFileNamedWithoutAFolder) {
    const auto dir = freshOutputDirectory("bare-file-names");
    const QuadScene scene = texturedQuadScene(dir);
    ASSERT_EQ(writeQuadScene(dir, scene).filename(), "scene.gltf");
    Image sky(16, 8, 4, ColorSpace::Linear, Precision::F32);
    for (float& v : sky.pixels)
        v = 0.5f;
    writeImage(dir / "sky.exr", sky);
    std::ofstream(dir / "lights.json")
        << R"({"lights": [{"type": "directional", "name": "sun", "direction": [0, -1, -1], "color": [1, 1, 1], "irradiance": 1.0}]})";
    std::ofstream(dir / "technique.json")
        << R"({"name": "bare", "stages": [{"texture": {"file": "base.png"}, "mode": "REPLACE"}]})";

    expectRunsInFolder(dir, "texgraph-view", {"scene.gltf", "--out", "view.png", "--size", "32x32"},
                       "view.png");
    expectRunsInFolder(
        dir, "texgraph-view",
        {"scene.gltf", "--env", "sky.exr", "--env-size", "8", "--out", "lit.png", "--size", "32x32"},
        "lit.png");
    expectRunsInFolder(dir, "texgraph-bake", {"scene.gltf", "--lights", "lights.json", "--out", "baked"},
                       "baked/scene.gltf");
    expectRunsInFolder(dir, "texgraph-multitexture", {"--graph", "technique.json", "--out", "technique.png"},
                       "technique.png");
}

} // namespace
} // namespace texgraph::testing
