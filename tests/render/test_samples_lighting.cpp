// texgraph-gloss and texgraph-lightmap, validation-clean in every form they offer: texgraph-gloss's specular
// pass added in the framebuffer is the fused shader's sum; texgraph-lightmap's three forms agree where the
// bricks are used once, and its pre-lit form says why tiling makes pre-lighting less appealing.
#include "image_compare.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <set>

namespace texgraph::testing {
namespace {

TEST(SampleGloss, BothFormsDrawTheSameSheet) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "sample-gloss";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::map<std::string, std::string> validation{{"TEXGRAPH_VALIDATION", "1"}};
    std::vector<Image> images;
    for (const std::string form : {"multitexture", "multipass"}) {
        const auto out = dir / (form + ".png");
        const auto result = runProgram(
            "texgraph-gloss", {"--size", "256x64", "--form", form, "--out", out.string()}, validation);
        ASSERT_EQ(result.exitCode, 0) << result.output;
        EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
        images.push_back(readImage(out, ColorSpace::Srgb));
    }
    // RGBA16F accumulation, then 8-bit sRGB output: at most one step apart.
    const Tolerance tolerance{.maxDiff = 1.0, .fraction = 0.0, .hardFail = 1.0};
    const auto stats = compareImages(images[1], images[0], tolerance);
    std::cout << "texgraph-gloss multipass vs multitexture: " << stats.describe() << "\n";
    EXPECT_TRUE(judge(stats, tolerance).pass) << stats.describe();
    // Not a flat image: the tiles, the seams and the highlight make many values.
    std::set<float> values;
    for (int x = 0; x < images[0].width; ++x)
        values.insert(images[0].at(x, 32, 0));
    EXPECT_GT(values.size(), 20u);
}

TEST(SampleLightmap, ThreeFormsAgreeWhereTheColourIsUsedOnce) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "sample-lightmap";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::map<std::string, std::string> validation{{"TEXGRAPH_VALIDATION", "1"}};
    std::vector<Image> images;
    for (const std::string form : {"multitexture", "multipass", "prelit"}) {
        const auto out = dir / (form + ".png");
        const auto result = runProgram(
            "texgraph-lightmap", {"--size", "512x256", "--form", form, "--out", out.string()}, validation);
        ASSERT_EQ(result.exitCode, 0) << result.output;
        EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
        if (form == "prelit")
            EXPECT_NE(result.output.find(
                          "bricks tiled: pre-lighting is less appealing: the colour texture repeats"),
                      std::string::npos)
                << result.output;
        images.push_back(readImage(out, ColorSpace::Srgb));
    }
    // The left half (the bricks once, 256 x 256 on screen, a 256 x 256 pre-lit texture): the same image in
    // every form, up to 8-bit rounding of the output and the multi-pass accumulation.
    for (std::size_t i = 1; i < images.size(); ++i) {
        double largest = 0.0;
        for (int y = 0; y < 256; ++y)
            for (int x = 0; x < 256; ++x)
                for (int c = 0; c < 3; ++c)
                    largest = std::max(largest, std::abs(static_cast<double>(images[i].at(x, y, c) -
                                                                             images[0].at(x, y, c))));
        std::cout << "texgraph-lightmap form " << i << " vs multitexture, left half: max " << largest * 255.0
                  << "/255\n";
        EXPECT_LE(largest * 255.0, 2.01);
    }
    const auto badForm = runProgram("texgraph-lightmap", {"--form", "baked"}, validation);
    EXPECT_EQ(badForm.exitCode, 2) << badForm.output;
}

// --bake: the room baked by texgraph-bake's engine and drawn with its own light map. Multi-texture and
// multi-pass give the same picture; pre-lighting warns that one colour texture is shared by the room's
// surfaces, and its picture differs only where one pre-lit texel spans several bricks' texels.
TEST(SampleLightmap, BakedRoomInEveryForm) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "sample-lightmap-bake";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::map<std::string, std::string> validation{{"TEXGRAPH_VALIDATION", "1"}};
    std::vector<Image> images;
    for (const std::string form : {"multitexture", "multipass", "prelit"}) {
        const auto out = dir / (form + ".png");
        const auto result = runProgram(
            "texgraph-lightmap",
            {"--bake", "--texels-per-unit", "4", "--size", "192x128", "--form", form, "--out", out.string()},
            validation);
        ASSERT_EQ(result.exitCode, 0) << result.output;
        EXPECT_EQ(result.output.find("validation"), std::string::npos) << result.output;
        EXPECT_NE(result.output.find("baked the room at 4 texels/m"), std::string::npos) << result.output;
        EXPECT_TRUE(std::filesystem::exists(dir / (form + "-bake") / "room_lightmap_4.exr")) << result.output;
        if (form == "prelit")
            EXPECT_NE(result.output.find("pre-lighting is less appealing"), std::string::npos)
                << result.output;
        images.push_back(readImage(out, ColorSpace::Srgb));
    }
    // Lit and shadowed: the floor's values spread over much of the range.
    std::set<int> levels;
    for (int y = 0; y < images[0].height; ++y)
        for (int x = 0; x < images[0].width; ++x)
            levels.insert(static_cast<int>(images[0].at(x, y, 1) * 255.0f + 0.5f));
    EXPECT_GT(levels.size(), 60u);
    const Tolerance sameImage{.maxDiff = 2.0, .fraction = 0.0, .hardFail = 2.0};
    const auto multipass = compareImages(images[1], images[0], sameImage);
    std::cout << "texgraph-lightmap --bake multipass vs multitexture: " << multipass.describe() << "\n";
    EXPECT_TRUE(judge(multipass, sameImage).pass) << multipass.describe();
    const auto prelit = compareImages(images[2], images[0], sameImage);
    std::cout << "texgraph-lightmap --bake prelit vs multitexture: " << prelit.describe() << "\n";
    EXPECT_LT(prelit.rms, 12.0 / 255.0) << "the same room, with coarser bricks";
}

} // namespace
} // namespace texgraph::testing
