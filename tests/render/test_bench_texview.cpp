// texgraph-bench-view on a scene written here: it runs clean with validation on and its ledger holds
// every measurement for the scene, each a positive time, with the scene's variant and image counts.
#include "quad_scene.hpp"
#include "run_program.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

TEST(BenchTexview, LedgerHasEveryMeasurementPerScene) {
    const auto dir = freshOutputDirectory("bench-texview-scene");
    writeSolidImage(dir / "base.png", {0.2f, 0.6f, 0.9f, 1.0f});
    QuadScene scene;
    scene.images = {{{"uri", "base.png"}}};
    scene.textures = {{{"source", 0}}};
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                       {{"alphaMode", "MASK"}}};
    scene.quads = {{0, {-1.5f, 0, 0}}, {1, {1.5f, 0, 0}}};
    const auto file = writeQuadScene(dir, scene);
    const auto ledger = runBenchmark("texgraph-bench-view", {file.string(), "--size", "128x128"});
    ASSERT_TRUE(ledger.contains("scenes")) << ledger.dump(1);
    ASSERT_EQ(ledger["scenes"].size(), 1u);
    const auto& entry = ledger["scenes"][0];
    EXPECT_EQ(entry["scene"], "scene");
    for (const char* key :
         {"load_ms", "upload_ms", "cold_compile_ms", "warm_compile_ms", "gpu_median_ms", "wall_median_ms"})
        EXPECT_GT(entry[key].get<double>(), 0.0) << key;
    EXPECT_EQ(entry["variants"], 2);
    EXPECT_EQ(entry["images_decoded"], 1);
    EXPECT_GT(ledger["prefilter_ms"].get<double>(), 0.0);
}

} // namespace
} // namespace texgraph::testing
