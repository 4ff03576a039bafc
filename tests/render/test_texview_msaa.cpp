// texgraph-view --msaa: a white unlit quad, rolled so that its edges run diagonally, on black. With one
// sample a pixel is either covered or not (0 or 1); with four, an edge pixel is covered by 1, 2 or 3 of its
// samples, so it resolves to exactly a quarter, a half or three quarters, and the picture's mean (the
// covered area) stays what one sample gives within the edge's share. The multi-pass form, whose accumulation
// has one sample per pixel, is refused with why; AUTO keeps the multi-texture form.
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texview_run.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

fs::path rolledWhiteQuad(const fs::path& dir) {
    QuadScene scene;
    scene.materials = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}}},
                        {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}}};
    scene.quads = {{0, {0, 0, 0}}};
    scene.extra = {
        {"extensionsUsed", {"KHR_materials_unlit"}},
        {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.1}}}}}}};
    // 4 units in front of the quad, rolled 20 degrees about the view axis.
    const double half = 0.5 * 20.0 * 3.14159265358979 / 180.0;
    scene.extraNodes = {{{"camera", 0},
                         {"translation", {0, 0, 4}},
                         {"rotation", {0.0, 0.0, std::sin(half), std::cos(half)}}}};
    return writeQuadScene(dir, scene);
}

struct Coverage {
    int covered = 0, empty = 0, quarters[3] = {0, 0, 0}, other = 0;
    double mean = 0.0;
};

Coverage coverageOf(const Image& image) {
    Coverage c;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float v = image.at(x, y, 0);
            c.mean += v;
            if (std::abs(v) < 1e-4f)
                ++c.empty;
            else if (std::abs(v - 1.0f) < 1e-4f)
                ++c.covered;
            else if (const float k = v * 4.0f; std::abs(k - std::round(k)) < 4e-3f && k > 0.5f && k < 3.5f)
                ++c.quarters[static_cast<int>(std::lround(k)) - 1];
            else
                ++c.other;
        }
    c.mean /= image.width * image.height;
    return c;
}

TEST(TexviewMsaa, FourSamplesResolveEdgesToQuartersAndKeepTheArea) {
    const fs::path dir = freshOutputDirectory("texview-msaa");
    const fs::path scene = rolledWhiteQuad(dir);
    const auto render = [&](const std::string& samples, const std::string& form) {
        return texviewImage(scene, dir / ("msaa" + samples + "-" + form + ".exr"),
                            {"--size", "96x72", "--camera", "0", "--background", "0,0,0", "--tonemap", "none",
                             "--msaa", samples, "--form", form});
    };
    const Image single = render("1", "multitexture"), four = render("4", "multitexture");
    ASSERT_FALSE(single.empty());
    ASSERT_FALSE(four.empty());
    const Coverage one = coverageOf(single), many = coverageOf(four);
    std::cout << "1 sample: " << one.covered << " covered, " << one.empty << " empty, " << one.other
              << " other; 4 samples: " << many.covered << " covered, " << many.quarters[0] << " / "
              << many.quarters[1] << " / " << many.quarters[2] << " at 1/4, 1/2, 3/4, " << many.other
              << " other; mean " << one.mean << " and " << many.mean << "\n";
    EXPECT_EQ(one.other + one.quarters[0] + one.quarters[1] + one.quarters[2], 0) << "one sample: 0 or 1";
    EXPECT_GT(one.covered, 96 * 72 / 10) << "the quad covers a good part of the picture";
    EXPECT_EQ(many.other, 0) << "four samples resolve to quarters";
    const int edge = many.quarters[0] + many.quarters[1] + many.quarters[2];
    // The quad's outline, four diagonal edges of about 2 * sqrt(covered) pixels each, crosses at least
    // that many pixels.
    EXPECT_GT(edge, static_cast<int>(2.0 * std::sqrt(static_cast<double>(one.covered))))
        << "edges are blended";
    EXPECT_NEAR(many.mean, one.mean, 0.5 * edge / (96.0 * 72.0)) << "the area is kept";

    // The multi-pass form's accumulation has one sample per pixel: asked for, it is refused with why; AUTO
    // keeps the multi-texture form, which then draws the same picture.
    const auto refused =
        runProgram("texgraph-view", {scene.string(), "--size", "96x72", "--camera", "0", "--msaa", "4",
                                     "--form", "multipass", "--out", (dir / "refused.exr").string()});
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("one sample per pixel"), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(dir / "refused.exr")) << "no partial output";
    const Image automatic = render("4", "auto");
    ASSERT_FALSE(automatic.empty());
    EXPECT_EQ(coverageOf(automatic).mean, many.mean) << "AUTO draws the multi-texture form multisampled";
}

TEST(TexviewMsaa, OtherSampleCountsAreUsageErrors) {
    const fs::path dir = freshOutputDirectory("texview-msaa-usage");
    const auto run = runProgram("texgraph-view", {(dir / "none.gltf").string(), "--msaa", "2"});
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("--msaa"), std::string::npos) << run.output;
}

} // namespace
} // namespace texgraph::testing
