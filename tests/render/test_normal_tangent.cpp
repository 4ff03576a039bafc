// glTF's NormalTangentTest: pairs of cells, real bumps and bowls on the left, a flat quad with a normal map
// of the same shapes on the right, and no TANGENT in the file. Drawn head-on as SURFACE_NORMAL with the
// supplied normal map and the tangent frame the loader derives from uv0 (computeSurfaceDerivatives), every
// normal-mapped cell must show the normals its geometric twin has. The same map with its green channel
// flipped (the common mistake the model exists to catch) must not.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "texgraph/gltf_mesh_io.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/technique_names.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kModel =
    fs::path(TEXGRAPH_SHARED_DIR) / "assets/models/NormalTangentTest/glTF/NormalTangentTest.gltf";

// SURFACE_NORMAL, bumped by `normalMap` where one is given.
Technique normals(const fs::path& normalMap) {
    Stage stage;
    stage.mode = EnvMode::Combine;
    stage.combine.rgb = {.function = CombineFunction::Replace, .sources = {{{SourceKind::PrimaryColor}}}};
    stage.combine.alpha = {.function = CombineFunction::Replace, .sources = {{{SourceKind::PrimaryColor}}}};
    Technique technique{
        .name = "normal tangent test", .stages = {stage}, .primary = PrimaryColor::SurfaceNormal};
    if (!normalMap.empty()) {
        technique.bump.variant = BumpVariant::SuppliedNormalMap;
        technique.bump.normalMap = {
            .kind = TextureSource::Kind::File, .path = normalMap.string(), .colorSpace = ColorSpace::Linear};
        technique.bump.sampler = SamplerDesc::trilinear();
    }
    return technique;
}

// The renders clear to black with alpha 1; a drawn normal's colour 0.5 n + 0.5 is never black.
bool covered(const Image& image, int x, int y) {
    return image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2) > 0.1f;
}

glm::dvec3 decoded(const Image& image, int x, int y) {
    return 2.0 * glm::dvec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)) - 1.0;
}

double degreesBetween(glm::dvec3 a, glm::dvec3 b) {
    const double la = glm::length(a), lb = glm::length(b);
    if (!(la > 0.5 && lb > 0.5)) return 180.0;
    return glm::degrees(std::acos(glm::clamp(glm::dot(a / la, b / lb), -1.0, 1.0)));
}

struct PairMatch {
    int offset = 0;           // pixels from a geometric cell to its normal-mapped twin
    double meanDegrees = 0.0; // over the geometric cells' curved pixels, at that offset
    std::size_t pixels = 0;
};

// For every pixel where the unbumped render shows curved geometry (normal 10 degrees or more off the
// view axis), the angle to the bumped render `offset` pixels to the right; the offset that fits best.
PairMatch bestPairing(const Image& geometry, const Image& bumped) {
    PairMatch best{.meanDegrees = 1e9};
    for (int offset = 20; offset < geometry.width / 3; ++offset) {
        double sum = 0.0;
        std::size_t count = 0;
        for (int y = 0; y < geometry.height; ++y)
            for (int x = 0; x + offset < geometry.width; ++x) {
                if (!covered(geometry, x, y) || !covered(bumped, x + offset, y)) continue;
                const glm::dvec3 n = decoded(geometry, x, y);
                if (degreesBetween(n, {0, 0, 1}) < 10.0) continue;
                sum += degreesBetween(n, decoded(bumped, x + offset, y));
                ++count;
            }
        if (count > 0 && sum / static_cast<double>(count) < best.meanDegrees)
            best = {.offset = offset, .meanDegrees = sum / static_cast<double>(count), .pixels = count};
    }
    return best;
}

TEST_F(GpuTest, NormalTangentTestMatchesItsGeometryAndCatchesAFlippedGreenChannel) {
    if (!fs::exists(kModel)) GTEST_SKIP() << kModel.string() << ": ../shared is absent";
    const GltfDocument document = GltfDocument::load(kModel);
    const auto meshes = document.sceneMeshes();
    ASSERT_EQ(meshes.size(), 1u);
    const lightmap::SceneMesh& model = meshes.front();
    ASSERT_FALSE(model.normalTexture.empty()) << "the material's normalTexture";
    EXPECT_EQ(model.normalTexture.filename(), "NormalTangentTest_Normal.png");

    const MeshView view{.camera = {.eye = {0.0f, -0.125f, 5.0f},
                                   .target = {0.0f, -0.125f, 0.0f},
                                   .up = {0.0f, 1.0f, 0.0f},
                                   .orthographicHalfHeight = 1.15f},
                        .width = 384,
                        .height = 384};
    auto render = [&](const fs::path& normalMap) {
        return renderTechniqueMesh(engine(), normals(normalMap), Form::MultiTexture,
                                   IntermediatePrecision::Rgba32F, model.geometry, view);
    };
    const Image geometry = render({});
    const Image bumped = render(model.normalTexture);

    // The common mistake: the green channel flipped (a left-handed, "DirectX" normal map).
    Image flippedMap = readImage(model.normalTexture, ColorSpace::Linear);
    for (int y = 0; y < flippedMap.height; ++y)
        for (int x = 0; x < flippedMap.width; ++x)
            flippedMap.at(x, y, 1) = 1.0f - flippedMap.at(x, y, 1);
    const fs::path dir = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "normal-tangent";
    fs::create_directories(dir);
    writeImage((dir / "flipped-green.png").string(), flippedMap);
    const Image flipped = render(dir / "flipped-green.png");
    saveForViewing(geometry, "normal-tangent", "geometry");
    saveForViewing(bumped, "normal-tangent", "normal-mapped");
    saveForViewing(flipped, "normal-tangent", "flipped");

    const PairMatch right = bestPairing(geometry, bumped);
    const PairMatch wrong = bestPairing(geometry, flipped);
    std::cout << "normal-mapped cells against their geometry: mean " << right.meanDegrees
              << " degrees at offset " << right.offset << " px over " << right.pixels
              << " pixels; green flipped: mean " << wrong.meanDegrees << " degrees at offset " << wrong.offset
              << " px\n";
    EXPECT_GT(right.pixels, 5000u);
    EXPECT_LT(right.meanDegrees, 6.0);
    EXPECT_GT(wrong.meanDegrees, 3.0 * right.meanDegrees);
}

} // namespace
} // namespace texgraph::testing
