// texgraph-bake's light maps on the model, end to end: the built-in room, BoxTextured and WaterBottle are
// baked, and texgraph-view reads the MOZ_lightmap materials the baker wrote. At every pixel of the lightmap
// debug view (the light map alone on a white surface, E / pi), pi times the value shown is the irradiance the
// baked EXR holds at that pixel's TEXCOORD_1 (read from the uv1 debug view of the same camera), lit and
// shadowed texels alike; the multi-texture, multi-pass and pre-lit forms show base colour x that light.
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979;

// The EXR bilinearly at (u, v), texel centres at (i + 1/2) / size, edges clamped: how the device samples the
// light map's PNG (LINEAR, no mips, CLAMP_TO_EDGE).
glm::dvec3 bilinear(const Image& image, double u, double v) {
    const double x = std::clamp(u * image.width - 0.5, 0.0, image.width - 1.0);
    const double y = std::clamp(v * image.height - 0.5, 0.0, image.height - 1.0);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
    const double fx = x - x0, fy = y - y0;
    glm::dvec3 result(0.0);
    for (int c = 0; c < 3; ++c)
        result[c] = (1 - fy) * ((1 - fx) * image.at(x0, y0, c) + fx * image.at(x1, y0, c)) +
                    fy * ((1 - fx) * image.at(x0, y1, c) + fx * image.at(x1, y1, c));
    return result;
}

struct Baked {
    fs::path gltf, exr;
};

Baked bake(const std::string& name, const std::vector<std::string>& input) {
    const fs::path dir = freshOutputDirectory("lightmap-view-" + name);
    std::vector<std::string> arguments = input;
    arguments.insert(arguments.end(), {"--out", (dir / "baked").string()});
    const auto run = runProgram("texgraph-bake", arguments);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    Baked baked;
    for (const auto& entry : fs::directory_iterator(dir / "baked")) {
        if (entry.path().extension() == ".gltf") baked.gltf = entry.path();
        if (entry.path().extension() == ".exr") baked.exr = entry.path();
    }
    return baked;
}

Image view(const Baked& baked, const std::string& name, const std::vector<std::string>& extra) {
    const fs::path out = baked.gltf.parent_path().parent_path() / (name + ".exr");
    std::vector<std::string> arguments{baked.gltf.string(), "--out",   out.string(), "--size",
                                       "256x192",           "--orbit", "30,25,0"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const auto run = runProgram("texgraph-view", arguments, {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output.find("Validation"), std::string::npos) << run.output;
    return run.exitCode == 0 ? readImage(out, ColorSpace::Linear) : Image();
}

// pi x the lightmap view against the EXR at each pixel's TEXCOORD_1, over the surface's pixels away from
// silhouettes and chart seams (where a pixel's neighbours read far-apart light-map texels). The PNG holds
// irradiance / intensity in 8-bit sRGB: half a code is at most 0.0057 of full scale once decoded.
// The pre-lit form bakes base colour x light at the light map's texels and filters that product, where the
// multi-texture form filters each and multiplies: the same where the base colour is uniform over a light-map
// texel (the room's white walls), apart where its texture has finer detail (BoxTextured's logo), by up to
// `prelitMean255` on average.
void expectViewShowsTheBakedLight(const std::string& name, const std::vector<std::string>& input,
                                  bool shadowsInView, double prelitMean255, bool brightestInView = true) {
    const Baked baked = bake(name, input);
    ASSERT_FALSE(baked.gltf.empty());
    ASSERT_FALSE(baked.exr.empty());
    // --explain says where the light map is and who applies it.
    const auto explained =
        runProgram("texgraph-view", {baked.gltf.string(), "--explain", "--form", "multitexture", "--out",
                                     (baked.gltf.parent_path() / "explain.png").string(), "--size", "32x32"});
    EXPECT_EQ(explained.exitCode, 0) << explained.output;
    for (const char* expected : {"light map (MOZ_lightmap) on TEXCOORD_1", "decoded once, as a light map",
                                 "base colour x E / pi in place of the environment's light"})
        EXPECT_NE(explained.output.find(expected), std::string::npos) << expected << "\n" << explained.output;
    const Image irradiance = readImage(baked.exr, ColorSpace::Linear);
    const Image light = view(baked, "lightmap", {"--debug-view", "lightmap"});
    const Image uv = view(baked, "uv1", {"--debug-view", "uv1"});
    ASSERT_FALSE(light.empty() || uv.empty());
    double largest = 0.0;
    for (int y = 0; y < irradiance.height; ++y)
        for (int x = 0; x < irradiance.width; ++x)
            for (int c = 0; c < 3; ++c)
                largest = std::max(largest, static_cast<double>(irradiance.at(x, y, c)));
    ASSERT_GT(largest, 0.0) << "the bake holds no light";
    const double bound = 0.006 * largest + 1e-4;
    const double texel = 1.0 / irradiance.width;
    int compared = 0, outside = 0, lit = 0, shadowed = 0;
    double worst = 0.0;
    for (int y = 1; y + 1 < uv.height; ++y)
        for (int x = 1; x + 1 < uv.width; ++x) {
            bool smooth = true; // a surface pixel (the uv1 view writes blue 0 there) amid surface pixels
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    smooth = smooth && uv.at(x + dx, y + dy, 2) < 0.01f &&
                             std::abs(uv.at(x + dx, y + dy, 0) - uv.at(x, y, 0)) < 3 * texel &&
                             std::abs(uv.at(x + dx, y + dy, 1) - uv.at(x, y, 1)) < 3 * texel;
            if (!smooth) continue;
            const glm::dvec3 expected = bilinear(irradiance, uv.at(x, y, 0), uv.at(x, y, 1));
            ++compared;
            const double luminance = expected.r + expected.g + expected.b;
            lit += luminance > 0.5 * 3 * largest;
            shadowed += luminance < 0.1 * 3 * largest;
            double error = 0.0;
            for (int c = 0; c < 3; ++c)
                error = std::max(error, std::abs(kPi * light.at(x, y, c) - expected[c]));
            worst = std::max(worst, error);
            outside += error > bound;
        }
    std::cout << name << ": " << compared << " pixels compared (" << lit << " lit above half the brightest, "
              << shadowed << " below a tenth), worst |pi x shown - baked| " << worst << " of " << largest
              << " (bound " << bound << "), " << outside << " above\n";
    EXPECT_GT(compared, 5000);
    if (brightestInView) EXPECT_GT(lit, 100) << "the view shows lit texels";
    EXPECT_LE(outside, compared / 200)
        << "at most 0.5 % of the pixels (a seam's dilated texels) above the bound";

    // The forms: on the room's white default material the light itself; multi-pass through 8 bits within a
    // step of the fused form.
    const Image fused = view(baked, "multitexture", {"--form", "multitexture"});
    const Image passes = view(baked, "multipass", {"--form", "multipass", "--intermediate", "rgba8"});
    ASSERT_FALSE(fused.empty() || passes.empty());
    double formsApart = 0.0;
    for (int y = 0; y < fused.height; ++y)
        for (int x = 0; x < fused.width; ++x)
            for (int c = 0; c < 3; ++c)
                formsApart = std::max(formsApart,
                                      static_cast<double>(std::abs(fused.at(x, y, c) - passes.at(x, y, c))));
    std::cout << name << ": multipass rgba8 vs multitexture max " << formsApart * 255.0 << "/255\n";
    EXPECT_LE(formsApart * 255.0, 2.5);
    const Image prelit = view(baked, "prelit", {"--lightmap", "prelit"});
    ASSERT_FALSE(prelit.empty());
    double prelitApart = 0.0, prelitSum = 0.0;
    int prelitCovered = 0;
    for (int y = 0; y < fused.height; ++y)
        for (int x = 0; x < fused.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double d = std::abs(fused.at(x, y, c) - prelit.at(x, y, c));
                prelitApart = std::max(prelitApart, d);
                prelitSum += d;
                prelitCovered += c == 0;
            }
    const double prelitMean = prelitSum / (3.0 * prelitCovered);
    std::cout << name << ": pre-lit vs multitexture mean " << prelitMean * 255.0 << "/255, max "
              << prelitApart * 255.0 << "/255\n";
    EXPECT_LE(prelitMean * 255.0, prelitMean255);
    EXPECT_GT(prelitApart, 0.0) << "the pre-lit form drew through its own texture";
    if (shadowsInView) EXPECT_GT(shadowed, 100) << "the view shows shadowed texels";
}

TEST(LightmapView, TheBuiltInRoomShowsItsBakedLightAndShadows) {
    expectViewShowsTheBakedLight("room", {"--builtin", "room"}, true, 0.05);
}

TEST(LightmapView, BoxTexturedShowsItsBakedLight) {
    const fs::path model = fs::path(TEXGRAPH_SHARED_DIR) / "assets/models/BoxTextured/glTF/BoxTextured.gltf";
    if (!fs::exists(model)) GTEST_SKIP() << model.string() << ": ../shared is absent";
    expectViewShowsTheBakedLight("box",
                                 {model.string(), "--lights",
                                  (fs::path(TEXGRAPH_SOURCE_DIR) / "samples/bake/box_lights.json").string(),
                                  "--texels-per-unit", "64"},
                                 false, 1.0); // one light and a sky over a lone box: no face is in shadow
}

// WaterBottle at texgraph-bake's defaults (82 charts at 746 texels per unit, none a sliver) under the
// sunset sky: the light of the sky and its bounce, in texgraph-view through the MOZ_lightmap material.
TEST(LightmapView, WaterBottleAtTheBakersDefaultsShowsItsSkyLight) {
    const fs::path shared = fs::path(TEXGRAPH_SHARED_DIR) / "assets";
    const fs::path model = shared / "models/WaterBottle/glTF/WaterBottle.gltf";
    const fs::path sky = shared / "envmaps/venice_sunset_1k/venice_sunset_1k.hdr";
    if (!fs::exists(model) || !fs::exists(sky)) GTEST_SKIP() << shared.string() << ": ../shared is absent";
    // The sun is low behind the bottle from this camera: the texels it lights directly (10 times the
    // sky's light) are out of view, and no pixel shows half the brightest.
    expectViewShowsTheBakedLight("bottle", {model.string(), "--env", sky.string()}, false, 1.0, false);
}

} // namespace
} // namespace texgraph::testing
