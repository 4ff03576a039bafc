// texgraph-view --time on files written here, rendered through an orthographic camera of the file so that
// where a posed surface lands is a closed form: a node translation, a skin whose upper joint moves, and a
// morph target, each keyed over two seconds; and the shared animated models render cleanly at a time.
#include "gltf_builder.hpp"
#include "image_compare.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texview_run.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kFloat = 5126, kUByte = 5121, kUShort = 5123;
constexpr int kSize = 64; // pixels; the camera shows x and y in [-2, 2], so a pixel is 1/16 unit

// A green quad (x and y in [-1, 1]) on node 0, and an orthographic camera on node 1 looking down -z.
json greenQuadDocument(GltfBuilder& b, const json& extraAttributes = json::object()) {
    json& d = b.document();
    const int position = b.accessor<float>({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, kFloat, "VEC3");
    const int normal = b.accessor<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, kUShort, "SCALAR");
    json attributes = {{"POSITION", position}, {"NORMAL", normal}};
    attributes.update(extraAttributes);
    json primitive = {{"attributes", attributes}, {"indices", indices}, {"material", 0}};
    d["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {0.0, 1.0, 0.0, 1.0}}}}}});
    d["cameras"] =
        json::array({{{"type", "orthographic"},
                      {"orthographic", {{"xmag", 2.0}, {"ymag", 2.0}, {"znear", 0.1}, {"zfar", 10.0}}}}});
    d["nodes"] = json::array({{{"mesh", 0}}, {{"camera", 0}, {"translation", {0, 0, 5}}}});
    d["scenes"] = json::array({{{"nodes", {0, 1}}}});
    return primitive;
}

void addAnimation(GltfBuilder& b, int node, const char* path, const std::vector<float>& values,
                  const char* type) {
    const int times = b.accessor<float>({0, 2}, kFloat, "SCALAR");
    const int output = b.accessor<float>(values, kFloat, type);
    b.document()["animations"] =
        json::array({{{"samplers", {{{"input", times}, {"output", output}}}},
                      {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}}}}});
}

// The green pixels' x extent in a row, in scene units (the left edge of the first, the right of the last).
std::pair<double, double> greenSpan(const Image& image, int row) {
    int first = -1, last = -1;
    for (int x = 0; x < image.width; ++x)
        if (image.at(x, row, 1) > 0.99f && image.at(x, row, 0) < 0.01f) {
            if (first < 0) first = x;
            last = x;
        }
    const double unitsPerPixel = 4.0 / image.width;
    if (first < 0) return {0.0, 0.0};
    return {-2.0 + first * unitsPerPixel, -2.0 + (last + 1) * unitsPerPixel};
}

Image render(const fs::path& scene, const std::vector<std::string>& extra) {
    std::vector<std::string> arguments{"--size", "64x64", "--camera", "0", "--debug-view", "base-color"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return texviewImage(scene, scene.parent_path() / ("view" + std::to_string(extra.size()) + ".exr"),
                        arguments);
}

void expectSpan(const Image& image, int row, double left, double right, const std::string& what) {
    ASSERT_FALSE(image.empty()) << what;
    const auto [l, r] = greenSpan(image, row);
    const double pixel = 4.0 / kSize;
    EXPECT_NEAR(l, left, pixel) << what << ", row " << row;
    EXPECT_NEAR(r, right, pixel) << what << ", row " << row;
}

TEST(TexviewAnimation, ANodeTranslationMovesTheQuadByItsKeys) {
    const auto dir = freshOutputDirectory("texview-animation-translation");
    GltfBuilder b;
    b.document()["meshes"] = json::array({{{"primitives", json::array({greenQuadDocument(b)})}}});
    addAnimation(b, 0, "translation", {0, 0, 0, 2, 0, 0}, "VEC3");
    const fs::path file = b.write(dir);
    expectSpan(render(file, {}), kSize / 2, -1.0, 1.0, "the rest pose");
    expectSpan(render(file, {"--time", "0.5"}), kSize / 2, -0.5, 1.5, "0.5 s: moved 0.5");
    expectSpan(render(file, {"--time", "9", "--animation", "0"}), kSize / 2, 1.0, 2.0,
               "past the last key: held there (the right edge leaves the view)");
    expectSpan(render(file, {"--time", "1", "--animation", "none"}), kSize / 2, -1.0, 1.0, "no animation");
}

TEST(TexviewAnimation, ASkinsUpperJointCarriesTheTopEdge) {
    const auto dir = freshOutputDirectory("texview-animation-skin");
    GltfBuilder b;
    // Bottom vertices on joint 0 (the root), top ones on joint 1, both at the origin (identity inverse bind).
    const int joints =
        b.accessor<std::uint8_t>({0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, kUByte, "VEC4");
    const int weights = b.accessor<float>({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, kFloat, "VEC4");
    json primitive = greenQuadDocument(b, {{"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
    json& d = b.document();
    d["meshes"] = json::array({{{"primitives", json::array({primitive})}}});
    d["nodes"][0]["skin"] = 0;
    d["nodes"].push_back({{"children", {3}}});
    d["nodes"].push_back(json::object());
    d["scenes"][0]["nodes"].push_back(2);
    d["skins"] = json::array({{{"joints", {2, 3}}}});
    addAnimation(b, 3, "translation", {0, 0, 0, 1, 0, 0}, "VEC3"); // joint 1 slides 1 unit in 2 s
    const Image sheared = render(b.write(dir), {"--time", "2"});
    // Each row of the parallelogram from (-1..1 at y = -1) to (0..2 at y = 1), at the pixel row's centre.
    for (const int row : {4, 20, 32, 44, 60}) {
        const double y = 2.0 - (row + 0.5) * 4.0 / kSize;
        if (std::abs(y) > 1.0) continue;
        const double shift = 0.5 * (y + 1.0);
        expectSpan(sheared, row, -1.0 + shift, 1.0 + shift, "skinned at 2 s");
    }
}

TEST(TexviewAnimation, AMorphTargetWidensTheQuadByItsWeight) {
    const auto dir = freshOutputDirectory("texview-animation-morph");
    GltfBuilder b;
    json primitive = greenQuadDocument(b);
    const int displacement = b.accessor<float>({0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0}, kFloat, "VEC3");
    primitive["targets"] = json::array({{{"POSITION", displacement}}});
    b.document()["meshes"] = json::array({{{"primitives", json::array({primitive})}, {"weights", {0.0}}}});
    addAnimation(b, 0, "weights", {0, 1}, "SCALAR");
    const fs::path file = b.write(dir);
    expectSpan(render(file, {}), kSize / 2, -1.0, 1.0, "rest weight 0");
    expectSpan(render(file, {"--time", "1.5"}), kSize / 2, -1.0, 1.75, "weight 0.75");
}

TEST(TexviewAnimation, SharedAnimatedModelsRenderCleanlyAtATime) {
    const fs::path models = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "models";
    if (!fs::exists(models)) GTEST_SKIP() << models.string() << ": ../shared is absent";
    for (const char* name : {"BoxAnimated", "RiggedSimple", "CesiumMan", "AnimatedMorphCube"}) {
        const auto dir = freshOutputDirectory(std::string("texview-animation-") + name);
        const fs::path file = models / name / "glTF" / (std::string(name) + ".gltf");
        std::vector<Image> images;
        for (const char* time : {"", "0.7"}) {
            const fs::path out = dir / (std::string("t") + time + ".exr");
            std::vector<std::string> arguments{file.string(), "--out",   out.string(), "--size",
                                               "96x96",       "--orbit", "30,20,0"};
            if (*time) arguments.insert(arguments.end(), {"--time", time});
            const auto run = runProgram("texgraph-view", arguments, {{"TEXGRAPH_VALIDATION", "1"}});
            ASSERT_EQ(run.exitCode, 0) << name << ": " << run.output;
            EXPECT_EQ(run.output.find("warning:"), std::string::npos) << name << ": " << run.output;
            images.push_back(readImage(out, ColorSpace::Linear));
            EXPECT_EQ(countNonFinite(images.back()), 0u) << name;
        }
        // The pose at 0.7 s is not the rest pose: the picture changes.
        const auto difference =
            compareImages(images[1], images[0], {.maxDiff = 2, .fraction = 0, .hardFail = 255});
        std::cout << name << ": rest vs 0.7 s: " << difference.describe() << ", "
                  << difference.fractionAbove * 100 << "% of pixels beyond 2/255\n";
        EXPECT_GT(difference.fractionAbove, 0.005) << name;
    }
}

} // namespace
} // namespace texgraph::testing
