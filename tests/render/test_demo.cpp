// The built-in demo scene against its golden (exact tier on the recorded driver), and the pipeline cache
// surviving a restart.
#include "golden.hpp"
#include "gpu_test.hpp"
#include "texgraph/demo_scene.hpp"
#include "texgraph/pipeline.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

TEST_F(GpuTest, DemoSceneMatchesGolden) {
    const auto result = renderDemoScene(context(), shaders(), {});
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

TEST_F(GpuTest, PipelineCacheIsSavedAndReloaded) {
    const auto file = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "pipeline-cache-test.bin";
    std::filesystem::remove(file);
    {
        PipelineCache cache(context(), file);
        EXPECT_FALSE(cache.loadedFromDisk());
        renderDemoScene(context(), shaders(), {.width = 64, .height = 48}, &cache);
    } // saved here
    ASSERT_TRUE(std::filesystem::exists(file));
    // At least the header (length, version, vendor, device, cache UUID); lavapipe stores nothing more.
    EXPECT_GE(std::filesystem::file_size(file), 32u);
    PipelineCache reloaded(context(), file);
    EXPECT_TRUE(reloaded.loadedFromDisk());
}

} // namespace
} // namespace texgraph::testing
