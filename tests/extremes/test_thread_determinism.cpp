// The same bytes whatever the rasterizer's thread count: the demo (every technique's tile and the scene)
// rendered with LP_NUM_THREADS 1, 2 and 8 (more threads than this machine's cores) writes identical PNG
// files, and the sheet matches its golden. A technique whose result depended on the order threads finish in
// (blending across tiles, a race in the accumulation) would differ here.
#include "golden.hpp"
#include "run_program.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/image_io.hpp"

#include <fstream>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

TEST(ThreadCounts, DemoRendersTheSameBytesWithOneTwoAndEightThreads) {
    const auto dir = freshOutputDirectory("thread-determinism");
    std::vector<std::string> bytes;
    for (const char* threads : {"1", "2", "8"}) {
        const auto out = dir / (std::string("demo-") + threads + ".png");
        const auto result =
            runProgram("texgraph-demo", {"--out", out.string()}, {{"LP_NUM_THREADS", threads}});
        ASSERT_EQ(result.exitCode, 0) << result.output;
        std::ifstream in(out, std::ios::binary);
        bytes.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
    ASSERT_GT(bytes[0].size(), 10000u);
    EXPECT_TRUE(bytes[0] == bytes[1]) << "LP_NUM_THREADS=1 and 2 rendered different bytes";
    EXPECT_TRUE(bytes[0] == bytes[2]) << "LP_NUM_THREADS=1 and 8 rendered different bytes";
    // The whole contact sheet (scene and technique tiles) against its golden.
    const Image sheet = readImage(dir / "demo-1.png", ColorSpace::Srgb);
    expectMatchesGolden("demo-sheet", sheet,
                        Context(ContextOptions{.validation = false}).capabilities().driverInfo);
}

} // namespace
} // namespace texgraph::testing
