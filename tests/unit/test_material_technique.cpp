// A glTF material lowered to techniques for each look, on scenes built as data: classic shading is the
// lecture's techniques (diffuse x base colour, a reflection INTERPOLATEd in by metalness, the gloss map's
// highlight ADDed), each debug view the one input it shows, and an image's single channel is named apart from
// the whole image.
#include "texgraph/error.hpp"
#include "texgraph/material_technique.hpp"

#include <algorithm>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

// One primitive on a material with a base colour and a metallic-roughness texture (images 0 and 1).
ViewScene texturedScene(float metallic, float roughness) {
    ViewScene scene;
    for (int i = 0; i < 2; ++i) {
        scene.images.push_back({.label = "image " + std::to_string(i), .pixels = {}});
        scene.textures.push_back({.image = i, .sampler = {}});
    }
    ViewMaterial material;
    material.name = "painted";
    material.metallicFactor = metallic;
    material.roughnessFactor = roughness;
    material.textures[static_cast<std::size_t>(MaterialSlot::BaseColor)] = {.texture = 0};
    material.textures[static_cast<std::size_t>(MaterialSlot::MetallicRoughness)] = {.texture = 1};
    scene.materials = {material};
    ViewPrimitive primitive;
    primitive.name = "quad";
    primitive.material = 0;
    primitive.hasNormals = true;
    primitive.texCoordSets = 1;
    scene.primitives = {primitive};
    return scene;
}

Technique lowered(const ViewScene& scene, const MaterialTechniqueOptions& options) {
    return materialTechnique(scene, analyseViewScene(scene, options.look.shading), 0, options).technique;
}

const ExtraPass* passNamed(const Technique& technique, const std::string& name) {
    const auto found = std::find_if(technique.passes.begin(), technique.passes.end(),
                                    [&](const ExtraPass& pass) { return pass.name == name; });
    return found == technique.passes.end() ? nullptr : &*found;
}

TextureSource environment() {
    return {.kind = TextureSource::Kind::Environment, .environment = {.from = EnvironmentOrigin::Procedural}};
}

TEST(MaterialTechnique, SuppliedImageNamesCarryTheChannel) {
    EXPECT_EQ(suppliedImageName({.image = 3}), "image 3");
    EXPECT_EQ(suppliedImageName({.image = 3, .channel = 2}), "image 3 channel 2");
    EXPECT_EQ(suppliedImageOf("image 3"), (SuppliedImage{.image = 3}));
    EXPECT_EQ(suppliedImageOf("image 12 channel 1"), (SuppliedImage{.image = 12, .channel = 1}));
    for (const char* bad : {"image", "image x", "image 3 channel", "image 3 channel 4", "picture 3"})
        EXPECT_THROW((void)suppliedImageOf(bad), Error) << bad;
}

TEST(MaterialTechnique, ClassicShadingIsDiffuseReflectionAndAGlossMap) {
    const ViewScene scene = texturedScene(0.8f, 0.5f);
    const Technique t =
        lowered(scene, {.look = {.shading = ViewShading::Classic}, .reflection = environment()});
    EXPECT_EQ(t.primary, PrimaryColor::DiffusePerPixel);
    // Blinn-Phong's exponent for alpha = 0.25: 2 / 0.0625 - 2.
    EXPECT_FLOAT_EQ(t.material.shininess, 30.0f);
    const ExtraPass* reflection = passNamed(t, "reflection");
    ASSERT_NE(reflection, nullptr);
    EXPECT_EQ(reflection->stages.front().texCoord.source, TexCoordSource::EnvironmentCube);
    // Metalness is the factor times the texture's blue channel, in the pass's alpha.
    EXPECT_EQ(reflection->stages.front().constant.a, 0.8f);
    const auto metalness =
        std::find_if(reflection->stages.begin(), reflection->stages.end(), [](const Stage& s) {
            return s.texture.kind == TextureSource::Kind::Supplied && s.texture.path == "image 1 channel 2";
        });
    ASSERT_NE(metalness, reflection->stages.end());
    EXPECT_EQ(metalness->texture.baseFormat, BaseFormat::Intensity);
    const ExtraPass* gloss = passNamed(t, "gloss");
    ASSERT_NE(gloss, nullptr);
    EXPECT_EQ(gloss->primary, PrimaryColor::SpecularPerPixel);
    EXPECT_EQ(gloss->stages.front().texture.path, "image 1 channel 1"); // roughness, G
    EXPECT_EQ(gloss->stages.back().combine.rgb.operands[0], Operand::OneMinusSrcColor);
    // The main chain reads both: INTERPOLATE by the reflection's alpha, then ADD the highlight.
    std::vector<CombineFunction> reads;
    for (const Stage& stage : t.stages)
        if (stage.texture.kind == TextureSource::Kind::Pass) reads.push_back(stage.combine.rgb.function);
    EXPECT_EQ(reads, (std::vector{CombineFunction::Interpolate, CombineFunction::Add}));
}

TEST(MaterialTechnique, ClassicMetalsWithoutAnEnvironmentSaySo) {
    const ViewScene scene = texturedScene(1.0f, 1.0f);
    const MaterialTechnique t = materialTechnique(scene, analyseViewScene(scene, ViewShading::Classic), 0,
                                                  {.look = {.shading = ViewShading::Classic}});
    EXPECT_EQ(passNamed(t.technique, "reflection"), nullptr);
    ASSERT_FALSE(t.notes.empty());
    EXPECT_NE(t.notes.front().find("no environment"), std::string::npos) << t.notes.front();
}

TEST(MaterialTechnique, EachDebugViewShowsItsInput) {
    const ViewScene scene = texturedScene(0.6f, 0.3f);
    const auto debug = [&](ViewDebug view) { return lowered(scene, {.look = {.debug = view}}); };
    const Technique metallic = debug(ViewDebug::Metallic);
    EXPECT_EQ(metallic.primary, PrimaryColor::Material);
    EXPECT_EQ(metallic.material.diffuse, glm::vec4(glm::vec3(0.6f), 1.0f));
    ASSERT_EQ(metallic.stages.size(), 1u);
    EXPECT_EQ(metallic.stages[0].texture.path, "image 1 channel 2");
    EXPECT_EQ(metallic.stages[0].texture.baseFormat, BaseFormat::Luminance);
    const Technique roughness = debug(ViewDebug::Roughness);
    EXPECT_EQ(roughness.material.diffuse, glm::vec4(glm::vec3(0.3f), 1.0f));
    EXPECT_EQ(roughness.stages[0].texture.path, "image 1 channel 1");
    EXPECT_EQ(debug(ViewDebug::Normal).primary, PrimaryColor::SurfaceNormal);
    EXPECT_EQ(debug(ViewDebug::TexCoord0).primary, PrimaryColor::SurfaceTexCoord0);
    EXPECT_EQ(debug(ViewDebug::TexCoord1).primary, PrimaryColor::SurfaceTexCoord1);
    for (const ViewDebug view : kViewDebugViews) {
        if (view == ViewDebug::None) continue; // the shaded colour
        const Technique t = debug(view);
        EXPECT_FALSE(t.stages.empty()) << viewDebugName(view);
        EXPECT_FALSE(t.blending.enable) << viewDebugName(view);
        for (const Stage& stage : t.stages)
            EXPECT_NE(stage.combine.rgb.function, CombineFunction::MetallicRoughness) << viewDebugName(view);
    }
}

} // namespace
} // namespace texgraph
