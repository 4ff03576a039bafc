// The Khronos test models of the material extensions, against their own pass patterns (each model's README
// says what the right picture shows), in linear light (no tone curve) under the shared Venice sunset:
//   SpecularTest      each row of spheres grows brighter with specularFactor or specularColorFactor from a
//                     black first sphere, and a row driven by a texture matches the row driven by the same
//                     factors; the colour factor above 1 reaches a mirror;
//   ClearCoatTest     each "Coated" tile is its "Base layer" tile under a coat whose reflection the "Coating
//                     Only" tile shows: coated = base x (1 - F_c) + coat, below base + coating and above
//                     either (the partial coating's coating tile reads a blended texture, so its row is
//                     left out);
//   TransmissionTest  the transmissive spheres change, and nothing else does, when the file's transmission is
//                     taken out (a copy the test writes).
// Skipped without ../shared.
#include "run_program.hpp"
#include "texgraph/image_io.hpp"
#include "texview_run.hpp"

#include <array>
#include <fstream>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kShared = fs::path(TEXGRAPH_SHARED_DIR) / "assets";
constexpr int kWidth = 768, kHeight = 576;

// The model drawn in linear light over black; empty (and a failure) where the run fails or warns (of
// anything but the metadata extension KHR_xmp, which TransmissionTest lists and the viewer ignores).
Image linearRender(const fs::path& model, const fs::path& out) {
    const auto run = runProgram("texgraph-view",
                                {model.string(), "--out", out.string(), "--size",
                                 std::to_string(kWidth) + "x" + std::to_string(kHeight), "--env",
                                 (kShared / "envmaps" / "venice_sunset_1k" / "venice_sunset_1k.hdr").string(),
                                 "--tonemap", "none", "--background", "0,0,0"},
                                {{"TEXGRAPH_VALIDATION", "1"}});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    expectCleanTexviewOutput(run.output, "KHR_xmp is not implemented");
    return run.exitCode == 0 ? readImage(out, ColorSpace::Linear) : Image{};
}

// The mean linear colour of the (2r+1)^2 window at (x, y).
glm::dvec3 mean(const Image& image, int x, int y, int r) {
    glm::dvec3 sum(0.0);
    for (int j = y - r; j <= y + r; ++j)
        for (int i = x - r; i <= x + r; ++i)
            sum += glm::dvec3(image.at(i, j, 0), image.at(i, j, 1), image.at(i, j, 2));
    return sum / static_cast<double>((2 * r + 1) * (2 * r + 1));
}

double luminance(const glm::dvec3& c) {
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

class TexviewLayerModels : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(kShared / "models")) GTEST_SKIP() << kShared.string() << ": ../shared is absent";
    }
};

TEST_F(TexviewLayerModels, SpecularTestRowsFollowTheirFactors) {
    const fs::path dir = freshOutputDirectory("texview-layer-specular");
    const Image image = linearRender(kShared / "models" / "SpecularTest" / "glTF" / "SpecularTest.gltf",
                                     dir / "SpecularTest.exr");
    ASSERT_FALSE(image.empty());
    // Sphere centres at 768 x 576: five columns, seven rows (specular factor, specular texture, white colour
    // factor, white colour texture, yellow colour factor, yellow colour texture, colour factor above 1).
    const int columns[] = {429, 497, 565, 633, 701}, rows[] = {82, 150, 218, 288, 356, 424, 492};
    std::array<std::array<glm::dvec3, 5>, 7> spheres{};
    for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 5; ++c)
            spheres[r][c] = mean(image, columns[c], rows[r], 12);
    for (int r = 0; r < 7; ++r) {
        std::cout << "row " << r << ":";
        for (int c = 0; c < 5; ++c)
            std::cout << " " << luminance(spheres[r][c]);
        std::cout << "\n";
    }
    for (int r = 0; r < 7; ++r) {
        SCOPED_TRACE("row " + std::to_string(r));
        EXPECT_LT(luminance(spheres[r][0]), 1e-3) << "the first sphere has no specular reflection";
        for (int c = 1; c < 5; ++c)
            EXPECT_GT(luminance(spheres[r][c]), luminance(spheres[r][c - 1]));
    }
    // A texture row shows what the factor row above it shows (the model's textures hold those factors). The
    // rows sit at different heights, so their view angles (and Fresnel) differ: each row is compared as a
    // fraction of its last sphere (factor 1).
    for (const int factorRow : {0, 2, 4})
        for (int c = 1; c < 4; ++c) {
            const double factor = luminance(spheres[factorRow][c]) / luminance(spheres[factorRow][4]);
            const double texture =
                luminance(spheres[factorRow + 1][c]) / luminance(spheres[factorRow + 1][4]);
            EXPECT_NEAR(texture, factor, 0.05 * factor) << "rows " << factorRow << " and " << factorRow + 1;
        }
    // Yellow F0 has no blue; a colour factor of 25 makes F0 1, a mirror many times brighter.
    for (int c = 2; c < 5; ++c)
        EXPECT_GT(spheres[4][c].g, 3.0 * spheres[4][c].b);
    EXPECT_GT(luminance(spheres[6][4]), 10.0 * luminance(spheres[0][4]));
}

TEST_F(TexviewLayerModels, ClearCoatTestCoatedIsBaseUnderTheCoating) {
    const fs::path dir = freshOutputDirectory("texview-layer-clearcoat");
    const Image image = linearRender(kShared / "models" / "ClearCoatTest" / "glTF" / "ClearCoatTest.gltf",
                                     dir / "ClearCoatTest.exr");
    ASSERT_FALSE(image.empty());
    // Tile centres at 768 x 576: columns base layer, coated, coating only; rows simple coating, roughness
    // variations, base normal map, shared normal map, coat normal map.
    const int columns[] = {385, 467, 549};
    for (const auto& [row, y] : {std::pair{"simple coating", 94}, std::pair{"roughness variations", 258},
                                 std::pair{"base normal map", 341}, std::pair{"shared normal map", 423},
                                 std::pair{"coat normal map", 505}}) {
        const double base = luminance(mean(image, columns[0], y, 30));
        const double coated = luminance(mean(image, columns[1], y, 30));
        const double coating = luminance(mean(image, columns[2], y, 30));
        std::cout << row << ": base " << base << ", coated " << coated << ", coating " << coating << "\n";
        // The coat adds its reflection and takes F_c of the base's light: less than the sum, more than
        // either alone.
        EXPECT_LT(coated, base + coating) << row;
        EXPECT_GT(coated, std::max(base, coating)) << row;
    }
}

TEST_F(TexviewLayerModels, TransmissionTestChangesOnlyTheTransmissiveSpheres) {
    const fs::path dir = freshOutputDirectory("texview-layer-transmission");
    const fs::path source = kShared / "models" / "TransmissionTest" / "glTF";
    const Image transmissive = linearRender(source / "TransmissionTest.gltf", dir / "transmissive.exr");
    // The same file without KHR_materials_transmission, next to a copy of its buffers and images.
    fs::copy(source, dir / "opaque", fs::copy_options::recursive);
    nlohmann::json document = nlohmann::json::parse(std::ifstream(source / "TransmissionTest.gltf"));
    for (auto& material : document["materials"])
        if (material.contains("extensions")) material["extensions"].erase("KHR_materials_transmission");
    std::ofstream(dir / "opaque" / "opaque.gltf") << document.dump();
    const Image opaque = linearRender(dir / "opaque" / "opaque.gltf", dir / "opaque.exr");
    ASSERT_FALSE(transmissive.empty() || opaque.empty());
    // Sphere centres at 768 x 576 (four columns, three rows), and the backdrop between them.
    const int columns[] = {319, 372, 424, 477}, rows[] = {262, 314, 365};
    for (const int y : rows)
        for (const int x : columns) {
            const double a = luminance(mean(transmissive, x, y, 8)), b = luminance(mean(opaque, x, y, 8));
            EXPECT_GT(std::abs(a - b), 0.05 * std::max(a, b)) << "sphere at " << x << ", " << y;
        }
    for (const auto& [x, y] : {std::pair{260, 420}, std::pair{560, 230}, std::pair{400, 460}}) {
        const glm::dvec3 a = mean(transmissive, x, y, 4), b = mean(opaque, x, y, 4);
        EXPECT_NEAR(luminance(a), luminance(b), 1e-6) << "backdrop at " << x << ", " << y;
    }
}

} // namespace
} // namespace texgraph::testing
