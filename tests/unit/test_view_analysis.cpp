// The scene analysis on scenes built as data: variants are material features intersected with mesh
// attributes, shared between primitives that need the same code, and only what they read is marked used.
#include "texgraph/view_analysis.hpp"

#include <gtest/gtest.h>

namespace texgraph {
namespace {

ViewPrimitive primitive(int material, int texCoordSets, bool tangents = false, bool colors = false) {
    ViewPrimitive p;
    p.name = "primitive with material " + std::to_string(material);
    p.material = material;
    p.hasNormals = true;
    p.texCoordSets = texCoordSets;
    p.hasTangents = tangents;
    p.hasColors = colors;
    return p;
}

MaterialTexture texture(int index, int texCoord = 0) {
    return {.texture = index, .texCoord = texCoord};
}

ViewScene sceneWithImages(int count) {
    ViewScene scene;
    for (int i = 0; i < count; ++i) {
        scene.images.push_back({.label = "image " + std::to_string(i), .pixels = {}});
        scene.textures.push_back({.image = i, .sampler = {}});
    }
    return scene;
}

void set(ViewMaterial& material, MaterialSlot slot, MaterialTexture value) {
    material.textures[static_cast<std::size_t>(slot)] = value;
}

TEST(ViewAnalysis, PrimitivesNeedingTheSameCodeShareAVariant) {
    ViewScene scene = sceneWithImages(2);
    ViewMaterial a, b;
    set(a, MaterialSlot::BaseColor, texture(0));
    set(b, MaterialSlot::BaseColor, texture(1)); // another texture, the same code
    b.baseColorFactor = {1, 0, 0, 1};
    scene.materials = {a, b};
    scene.primitives = {primitive(0, 1), primitive(1, 1), primitive(0, 1)};
    const auto analysis = analyseViewScene(scene, ViewShading::Pbr);
    ASSERT_EQ(analysis.variants.size(), 1u);
    EXPECT_EQ(analysis.variants[0].primitives.size(), 3u);
    EXPECT_EQ(viewVariantName(analysis.variants[0].key), "pbr baseColor");
    EXPECT_TRUE(analysis.imagesUsed[0] && analysis.imagesUsed[1]);
}

TEST(ViewAnalysis, FeaturesTheMeshCannotShowAreDroppedWithAReason) {
    ViewScene scene = sceneWithImages(3);
    ViewMaterial material;
    set(material, MaterialSlot::BaseColor, texture(0));
    set(material, MaterialSlot::Normal, texture(1));
    set(material, MaterialSlot::Emissive, texture(2, 1));
    scene.materials = {material};
    scene.primitives = {primitive(0, 0), primitive(0, 1), primitive(0, 2, true, true)};
    const auto analysis = analyseViewScene(scene, ViewShading::Pbr);
    ASSERT_EQ(analysis.variants.size(), 3u);
    EXPECT_EQ(viewVariantName(analysis.variants[0].key), "pbr untextured");
    EXPECT_EQ(viewVariantName(analysis.variants[1].key), "pbr baseColor+normal");
    EXPECT_EQ(viewVariantName(analysis.variants[2].key), "pbr baseColor+normal+emissive+uv1+vertexColor");
    ASSERT_EQ(analysis.notes[0].size(), 3u);
    EXPECT_EQ(analysis.notes[0][0],
              "baseColorTexture dropped: it reads TEXCOORD_0, which the mesh does not have");
    EXPECT_EQ(analysis.notes[1][0], "tangents generated from TEXCOORD_0: the mesh has none");
    EXPECT_EQ(analysis.notes[2].size(), 0u);
    EXPECT_TRUE(analysis.imagesAsColor[2]);
    EXPECT_TRUE(analysis.imagesAsData[1]);
    EXPECT_FALSE(analysis.imagesAsColor[1]);
}

TEST(ViewAnalysis, UnlitMaterialsReadOnlyTheirBaseColour) {
    ViewScene scene = sceneWithImages(2);
    ViewMaterial material;
    material.unlit = true;
    material.alphaMode = AlphaMode::Mask;
    set(material, MaterialSlot::BaseColor, texture(0));
    set(material, MaterialSlot::Occlusion, texture(1));
    scene.materials = {material};
    scene.primitives = {primitive(0, 1)};
    const auto analysis = analyseViewScene(scene, ViewShading::Classic);
    ASSERT_EQ(analysis.variants.size(), 1u);
    EXPECT_EQ(viewVariantName(analysis.variants[0].key), "classic baseColor+MASK+unlit");
    EXPECT_FALSE(analysis.imagesUsed[1]);
    EXPECT_FALSE(analysis.needsBlendPass);
}

} // namespace
} // namespace texgraph
