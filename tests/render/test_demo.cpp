// The built-in demo scene against its golden (exact tier on the recorded driver), and the pipeline cache
// surviving a restart.
#include "golden.hpp"
#include "gpu_test.hpp"
#include "texgraph/gpu/demo_scene.hpp"
#include "texgraph/gpu/engine.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <vector>

namespace texgraph::testing {
namespace {

TEST_F(GpuTest, DemoSceneMatchesGolden) {
    const auto result = renderDemoScene(engine());
    ASSERT_EQ(result.image.width, 1024);
    ASSERT_EQ(result.image.height, 768);
    // Not a blank or single-colour frame: the scene has sky, bricks, two spheres and a wall.
    float lowest = 1.0f, highest = 0.0f;
    for (float v : result.image.pixels) {
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
    }
    EXPECT_LT(lowest, 0.15f);
    EXPECT_GT(highest, 0.85f);
    expectMatchesGolden("demo", result.image, context().capabilities().driverInfo);
}

// Through the Engine, as a program keeps it: its pipeline cache file in the cache folder it was given.
TEST_F(GpuTest, PipelineCacheIsSavedAndReloaded) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "pipeline-cache-test";
    std::filesystem::remove_all(dir);
    const EngineOptions options{.context = {.validation = true}, .cacheDir = dir};
    // These engines have their own instances, which the fixture's check does not see: each is checked here.
    auto expectNoValidationMessage = [](Engine& engine) {
        engine.destroyDevice(); // saves the pipeline cache, then reports any object left alive
        const auto messages = engine.context().validation()->messagesSince({});
        EXPECT_TRUE(messages.empty())
            << messages.size() << " validation message(s), the first: " << messages.front();
    };
    {
        Engine first(options);
        EXPECT_FALSE(first.pipelineCache().loadedFromDisk());
        renderDemoScene(first, {.width = 64, .height = 48});
        expectNoValidationMessage(first); // saved here
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().filename().string().starts_with("pipelines-")) files.push_back(entry.path());
    ASSERT_EQ(files.size(), 1u);
    // At least the header (length, version, vendor, device, cache UUID); lavapipe stores nothing more.
    EXPECT_GE(std::filesystem::file_size(files[0]), 32u);
    Engine reloaded(options);
    EXPECT_TRUE(reloaded.pipelineCache().loadedFromDisk());
    expectNoValidationMessage(reloaded);
}

} // namespace
} // namespace texgraph::testing
