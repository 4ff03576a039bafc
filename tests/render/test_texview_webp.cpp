// EXT_texture_webp through texgraph-view: a texture whose extension names a WebP image (red, written here
// by OpenImageIO) and whose fallback `source` is a PNG (green). The WebP image is shown and the fallback is
// never decoded; a WebP source that does not exist is an error naming the extension's JSON path.
#include "gltf_builder.hpp"
#include "quad_scene.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <OpenImageIO/imageio.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// An 8 x 8 red WebP, written by OpenImageIO itself (the engine writes only PNG and EXR).
void writeRedWebp(const fs::path& file) {
    const std::vector<unsigned char> pixels(8 * 8 * 3, 0);
    std::vector<unsigned char> red = pixels;
    for (std::size_t i = 0; i < red.size(); i += 3)
        red[i] = 255;
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out) << "OpenImageIO cannot write WebP here";
    ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(8, 8, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, red.data()));
    out->close();
}

fs::path webpQuad(const fs::path& dir, int webpImage) {
    fs::create_directories(dir);
    writeSolidImage(dir / "fallback.png", {0, 1, 0, 1});
    writeRedWebp(dir / "red.webp");
    GltfBuilder b;
    json& d = b.document();
    const int position = b.accessor<float>({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, 5126, "VEC3");
    const int uv = b.accessor<float>({0, 1, 1, 1, 1, 0, 0, 0}, 5126, "VEC2");
    const int indices = b.accessor<std::uint16_t>({0, 1, 2, 0, 2, 3}, 5123, "SCALAR");
    d["images"] = json::array({{{"uri", "fallback.png"}}, {{"uri", "red.webp"}}});
    d["textures"] =
        json::array({{{"source", 0}, {"extensions", {{"EXT_texture_webp", {{"source", webpImage}}}}}}});
    d["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    d["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", {{"POSITION", position}, {"TEXCOORD_0", uv}}},
                                       {"indices", indices},
                                       {"material", 0}}})}}});
    d["nodes"] = json::array({{{"mesh", 0}}});
    d["scenes"] = json::array({{{"nodes", {0}}}});
    d["extensionsUsed"] = {"EXT_texture_webp"};
    return b.write(dir);
}

TEST(TexviewWebp, TheWebpImageIsShownAndTheFallbackNeverDecoded) {
    const auto dir = freshOutputDirectory("texview-webp");
    const fs::path file = webpQuad(dir, 1);
    const fs::path out = dir / "view.exr";
    const auto run = runProgram(
        "texgraph-view",
        {file.string(), "--out", out.string(), "--size", "32x32", "--debug-view", "base-color", "--explain"},
        {{"TEXGRAPH_VALIDATION", "1"}});
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output.find("warning:"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("extension EXT_texture_webp: WebP images decoded by OpenImageIO"),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("1 image of 2 decoded"), std::string::npos) << run.output;
    const Image image = readImage(out, ColorSpace::Linear);
    EXPECT_NEAR(image.at(16, 16, 0), 1.0f, 0.02f) << "red: the WebP image";
    EXPECT_NEAR(image.at(16, 16, 1), 0.0f, 0.02f) << "not the green fallback";

    const auto missing =
        runProgram("texgraph-view",
                   {webpQuad(dir / "missing", 7).string(), "--out", (dir / "missing" / "view.png").string()},
                   {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("textures[0].extensions.EXT_texture_webp.source: image 7 does not exist"),
              std::string::npos)
        << missing.output;
}

} // namespace
} // namespace texgraph::testing
