// The reference's fixed-function state worked out by hand: face culling and facing in the rasterizer,
// two-sided lighting, a technique's own light (coloured, a point), COLOR_MATERIAL, texgen per coordinate,
// DOT3_RGBA's ALPHA_SCALE and FRAMEBUFFER passes with their own alpha test and blending.
#include "reference/reference_technique.hpp"
#include "texgraph/reference_mesh.hpp"
#include "texgraph/reference_quad.hpp"
#include "texgraph/reference_raster.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

using glm::dvec3;
using glm::dvec4;

MeshData oneTriangle(bool clockwise) {
    MeshData mesh;
    for (const glm::vec3 p : {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(-1, 1, 0)}) {
        Vertex vertex;
        vertex.position = p;
        mesh.vertices.push_back(vertex);
    }
    mesh.indices = clockwise ? std::vector<std::uint32_t>{0, 2, 1} : std::vector<std::uint32_t>{0, 1, 2};
    return mesh;
}

TEST(ReferenceCulling, EachModeDrawsTheFacesItSays) {
    const MeshView view = quadMeshView({.size = 16});
    struct Case {
        CullMode cull;
        bool clockwise;
        std::size_t fragments;
    };
    // The triangle covers the 120 centres below its diagonal (x < y of 16 x 16).
    for (const auto& [cull, clockwise, fragments] :
         {Case{CullMode::Back, false, 120}, Case{CullMode::Back, true, 0}, Case{CullMode::None, false, 120},
          Case{CullMode::None, true, 120}, Case{CullMode::Front, false, 0},
          Case{CullMode::Front, true, 120}}) {
        SCOPED_TRACE(std::string(clockwise ? "clockwise" : "counter-clockwise") + " culled " +
                     std::to_string(static_cast<int>(cull)));
        const auto coverage = rasterizeReference(oneTriangle(clockwise), view, cull);
        ASSERT_EQ(coverage.fragments.size(), fragments);
        for (const auto& fragment : coverage.fragments) {
            EXPECT_EQ(fragment.frontFacing, !clockwise);
            EXPECT_NEAR(fragment.barycentric.x + fragment.barycentric.y + fragment.barycentric.z, 1.0, 1e-12);
            EXPECT_GE(std::min({fragment.barycentric.x, fragment.barycentric.y, fragment.barycentric.z}),
                      0.0);
        }
    }
}

// The plane turned away from the camera (its normal -z in the world, seen from +z): with culling off, one
// side lights it with the normal facing away (ambient only), two-sided lighting with the normal turned
// towards the light (Lambert 1 for a light straight above).
TEST(ReferenceTwoSidedLighting, BackFacesAreLitWithTheNormalTurnedAround) {
    Technique technique;
    technique.cull = CullMode::None;
    technique.primary = PrimaryColor::DiffusePerPixel;
    technique.material.diffuse = {0.8f, 0.6f, 0.4f, 1.0f};
    technique.light = Light{.position = {0, 0, 1, 0}, .diffuse = {1, 1, 1}, .ambient = {0.25f, 0.25f, 0.25f}};
    technique.stages.resize(1);
    technique.stages[0].mode = EnvMode::Combine;
    technique.stages[0].combine.rgb.function = CombineFunction::Replace;
    technique.stages[0].combine.rgb.sources[0] = {SourceKind::PrimaryColor};
    technique.stages[0].combine.alpha.function = CombineFunction::Replace;
    technique.stages[0].combine.alpha.sources[0] = {SourceKind::PrimaryColor};
    MeshView view = quadMeshView({.size = 8});
    view.model = glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(0, 1, 0));
    const MeshData plane = makePlane(1.0f, {0, 0}, {1, 1});
    const MeshReference oneSide = referenceTechniqueMesh(technique, plane, view);
    technique.lightModel.twoSide = true;
    const MeshReference twoSide = referenceTechniqueMesh(technique, plane, view);
    ASSERT_EQ(oneSide.coveredCount(), 64u);
    EXPECT_NEAR(oneSide.image.at(3, 3, 0), 0.8 * 0.25, 1e-6);
    EXPECT_NEAR(twoSide.image.at(3, 3, 0), 0.8 * 1.25 > 1.0 ? 1.0 : 0.8 * 1.25, 1e-6);
    EXPECT_NEAR(twoSide.image.at(3, 3, 2), 0.4 * 1.25, 1e-6);
    // Culled BACK, the turned plane draws nothing.
    technique.cull = CullMode::Back;
    EXPECT_EQ(referenceTechniqueMesh(technique, plane, view).coveredCount(), 0u);
}

// A point light one unit above the quad's centre: at a point p of the quad, Lambert is the cosine to
// (0, 0, 1) - p; specular and diffuse take the light's own colours.
TEST(ReferenceLight, PointLightAndColoursWrittenOut) {
    const Material material{.diffuse = {0.5f, 0.5f, 0.5f, 1.0f}, .specular = {1, 1, 1}, .shininess = 1};
    const Light light{.position = {0, 0, 1, 1},
                      .diffuse = {1.0f, 0.5f, 0.25f},
                      .specular = {0.0f, 0.0f, 0.5f},
                      .ambient = {0.125f, 0.125f, 0.125f}};
    const dvec3 p{0.75, 0.0, 0.0};
    const double lambert = 1.0 / std::sqrt(1.0 + 0.75 * 0.75);
    const PrimaryColorInfo diffuseOnly = primaryColorInfo(PrimaryColor::DiffusePerPixel);
    const dvec4 lit =
        referenceLitColor(material, light, {0, 0, 5}, p, {0, 0, 1}, diffuseOnly, dvec4(material.diffuse));
    EXPECT_NEAR(lit.r, 0.5 * (0.125 + 1.0 * lambert), 1e-12);
    EXPECT_NEAR(lit.g, 0.5 * (0.125 + 0.5 * lambert), 1e-12);
    EXPECT_NEAR(lit.b, 0.5 * (0.125 + 0.25 * lambert), 1e-12);
    // Straight under the light with the eye above it too: the highlight is 1, in the specular colour only.
    const PrimaryColorInfo specularOnly = primaryColorInfo(PrimaryColor::SpecularPerPixel);
    const dvec4 highlight = referenceLitColor(material, light, {0, 0, 5}, {0, 0, 0}, {0, 0, 1}, specularOnly,
                                              dvec4(material.diffuse));
    EXPECT_NEAR(highlight.r, 0.0, 1e-12);
    EXPECT_NEAR(highlight.b, 0.5, 1e-12);
    EXPECT_NEAR(highlight.a, 1.0, 1e-12);
}

// COLOR_MATERIAL: the lit colour reflects the vertex colour (alpha included) instead of the material's.
TEST(ReferenceLight, ColorMaterialTakesTheVertexColour) {
    Technique technique;
    technique.primary = PrimaryColor::DiffusePerVertex;
    technique.material = {.diffuse = {1, 1, 1, 1}, .colorMaterial = true};
    technique.light =
        Light{.position = {0, 0, 1, 0}, .diffuse = {0.5f, 0.5f, 0.5f}, .ambient = {0.25f, 0.25f, 0.25f}};
    technique.stages.resize(1);
    technique.stages[0].mode = EnvMode::Combine;
    technique.stages[0].combine.rgb = {.function = CombineFunction::Replace,
                                       .sources = {CombineSource{SourceKind::PrimaryColor}}};
    technique.stages[0].combine.alpha = {
        .function = CombineFunction::Replace,
        .sources = {CombineSource{SourceKind::PrimaryColor}},
        .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
    MeshData plane = makePlane(1.0f, {0, 0}, {1, 1});
    for (auto& vertex : plane.vertices)
        vertex.color = {0.2f, 0.4f, 0.8f, 0.5f};
    const MeshReference reference = referenceTechniqueMesh(technique, plane, quadMeshView({.size = 4}));
    // Normal and light along +z: ambient 0.25 + 0.5.
    EXPECT_NEAR(reference.image.at(1, 2, 0), 0.2 * 0.75, 1e-6);
    EXPECT_NEAR(reference.image.at(1, 2, 1), 0.4 * 0.75, 1e-6);
    EXPECT_NEAR(reference.image.at(1, 2, 2), 0.8 * 0.75, 1e-6);
    EXPECT_NEAR(reference.image.at(1, 2, 3), 0.5, 1e-6);
}

// Texgen per coordinate: s from the object plane, t from UV0, r from REFLECTION_MAP, q from UV0's 1.
TEST(ReferenceTexgen, PerCoordinateTakesEachFromItsMode) {
    TexCoordDesc texCoord;
    texCoord.source = TexCoordSource::Uv0;
    texCoord.perCoordinate = {TexGenMode::ObjectLinear, TexGenMode::Off, TexGenMode::ReflectionMap,
                              TexGenMode::Off};
    texCoord.planes[0] = glm::vec4(2.0f, 0.0f, 0.0f, 0.5f);
    ReferenceVertex vertex;
    vertex.objectPosition = {0.25, 0.5, 0.0, 1.0};
    vertex.eyePosition = {0.0, 0.0, -2.0, 1.0};
    vertex.eyeNormal = {0.0, 0.0, 1.0};
    vertex.uv0 = {0.125, 0.375};
    const dvec4 c = referenceTexCoord(texCoord, vertex);
    EXPECT_DOUBLE_EQ(c.x, 2.0 * 0.25 + 0.5);
    EXPECT_DOUBLE_EQ(c.y, 0.375);
    EXPECT_DOUBLE_EQ(c.z, 1.0); // the view ray (0, 0, -1) reflected off +z
    EXPECT_DOUBLE_EQ(c.w, 1.0);
    EXPECT_TRUE(generatesCoordinates(texCoord));
    EXPECT_FALSE(generatesCoordinates(TexCoordDesc{}));
}

// FRAMEBUFFER passes over the quad: the material colour, a checker multiplied in (DST_COLOR, ZERO), then
// where a second checker's alpha passes GREATER 0.5 its colour replaces the result.
TEST(ReferenceFramebufferPasses, BlendAndAlphaTestPerPass) {
    Technique technique;
    technique.material.diffuse = {0.8f, 0.6f, 0.4f, 1.0f};
    technique.stages.resize(1);
    technique.stages[0].texture.procedural = {.kind = ProceduralKind::Checker,
                                              .size = 2,
                                              .cells = 1,
                                              .colorA = {1, 1, 1, 1},
                                              .colorB = {1, 1, 1, 1}};
    technique.stages[0].texture.colorSpace = ColorSpace::Linear;
    technique.stages[0].texture.mipmaps = false;
    technique.stages[0].sampler = SamplerDesc::nearest();
    Stage checker = technique.stages[0];
    checker.mode = EnvMode::Replace;
    checker.texture.procedural = {.kind = ProceduralKind::Checker,
                                  .size = 2,
                                  .cells = 2,
                                  .colorA = {0.5f, 0.5f, 0.5f, 0.9f},
                                  .colorB = {0.25f, 1.0f, 0.0f, 0.1f}};
    technique.passes = {
        ExtraPass{
            .name = "multiply",
            .stages = {checker},
            .target = PassTarget::Framebuffer,
            .blending = {.enable = true, .source = BlendFactor::DstColor, .destination = BlendFactor::Zero}},
        ExtraPass{.name = "cut",
                  .stages = {checker},
                  .target = PassTarget::Framebuffer,
                  .alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f}}};
    const Image image = referenceTechniqueQuad(technique, {.size = 4});
    // The procedural texels are stored in 8 bits.
    const auto stored = [](double value) { return std::round(value * 255.0) / 255.0; };
    // Top-left cell: colour A (alpha 0.9) multiplied in, then A replaces it (its alpha passes).
    EXPECT_NEAR(image.at(0, 0, 0), stored(0.5), 1e-6);
    EXPECT_NEAR(image.at(0, 0, 3), stored(0.9), 1e-6);
    // Top-right cell: colour B multiplied in (0.8 x 0.25, 0.6 x 1, 0.4 x 0); B's alpha 0.1 fails the cut.
    EXPECT_NEAR(image.at(3, 0, 0), 0.8 * stored(0.25), 1e-6);
    EXPECT_NEAR(image.at(3, 0, 1), 0.6, 1e-6);
    EXPECT_NEAR(image.at(3, 0, 2), 0.0, 1e-6);
    EXPECT_NEAR(image.at(3, 0, 3), stored(0.1), 1e-6);
}

} // namespace
} // namespace texgraph
