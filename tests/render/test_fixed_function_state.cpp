// The fixed-function state a technique sets like OpenGL does, rendered in both forms at every intermediate
// precision and compared with the double-precision reference: face culling (NONE, BACK, FRONT) with
// two-sided lighting on an alpha-tested closed mesh, a technique's own light (coloured, directional or a
// point), COLOR_MATERIAL, texgen set per coordinate, and FRAMEBUFFER passes with their own alpha test and
// blend factors, folded into the fused shader or drawn as passes of their own.
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <map>

namespace texgraph::testing {
namespace {

constexpr std::uint32_t kSize = 64;

// The sphere seen from above and to the side, close enough that its far inside shows through its holes.
MeshView sphereView() {
    return {.model = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), {0.0f, 0.0f, 1.0f}),
            .camera = {.eye = {0.5f, -3.2f, 1.6f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 45.0f},
            .width = kSize,
            .height = kSize};
}

MeshData coloredSphere() {
    MeshData mesh = makeUvSphere(1.0f, 32, 16);
    // Vertex colours that vary smoothly over the surface, for COLOR_MATERIAL.
    for (auto& vertex : mesh.vertices)
        vertex.color = glm::vec4(0.5f + 0.45f * vertex.position.x, 0.5f + 0.45f * vertex.position.y,
                                 0.5f + 0.45f * vertex.position.z, 0.9f);
    return mesh;
}

const glm::vec4 kOpaque{0.95f, 0.6f, 0.2f, 1.0f}, kHole{0.2f, 0.4f, 0.9f, 0.0f};

// 16 x 8 cells over the sphere; the transparent ones are holes the alpha test cuts.
Stage holesStage() {
    Stage stage;
    stage.texture = checkerSource(16, 8, kOpaque, kHole);
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    stage.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {2.0f, 1.0f}, 0.0f);
    stage.mode = EnvMode::Modulate;
    return stage;
}

FormBounds nearestBounds() {
    FormBounds bounds;
    bounds.fraction = 0.003; // pixels whose nearest texel lies across a cell edge from the reference's
    bounds.hardFail = 255.0;
    return bounds;
}

struct CullCase {
    CullMode cull;
    bool twoSide;
    PrimaryColor primary;
};

class CullAndTwoSidedLighting : public GpuTest, public ::testing::WithParamInterface<CullCase> {};

// Through the holes of the near side, the far side's inside shows where culling lets it: its back faces
// are lit with the normal turned around only with two-sided lighting.
TEST_P(CullAndTwoSidedLighting, MatchTheReferenceOnAClosedMeshWithHoles) {
    const auto [cull, twoSide, primary] = GetParam();
    Technique technique;
    technique.name = "cull-" + std::string(cullModeName(cull)) + (twoSide ? "-two-side-" : "-one-side-") +
                     std::string(primaryColorName(primary));
    technique.cull = cull;
    technique.lightModel.twoSide = twoSide;
    technique.primary = primary;
    technique.material = {
        .diffuse = {0.9f, 0.85f, 0.8f, 1.0f}, .specular = {0.4f, 0.4f, 0.4f}, .shininess = 16};
    technique.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
    technique.stages = {holesStage()};
    expectFormsMatchReference(engine(), technique.name, technique, makeUvSphere(1.0f, 32, 16), sphereView(),
                              nearestBounds(), 400);
}

INSTANTIATE_TEST_SUITE_P(Faces, CullAndTwoSidedLighting,
                         ::testing::Values(CullCase{CullMode::None, false, PrimaryColor::LightingPerPixel},
                                           CullCase{CullMode::None, true, PrimaryColor::LightingPerPixel},
                                           CullCase{CullMode::None, true, PrimaryColor::LightingPerVertex},
                                           CullCase{CullMode::Front, true, PrimaryColor::LightingPerPixel},
                                           CullCase{CullMode::Back, true, PrimaryColor::LightingPerVertex}),
                         [](const auto& info) {
                             return std::string(cullModeName(info.param.cull)) +
                                    (info.param.twoSide ? "_TwoSide_" : "_OneSide_") +
                                    (primaryColorInfo(info.param.primary).perVertex ? "PerVertex"
                                                                                    : "PerPixel");
                         });

// Culling NONE shows more of the sphere than BACK (the inside through the holes), FRONT shows the inside
// only: the three coverages differ as the faces drawn say.
TEST_F(GpuTest, CullModesDrawTheFacesTheySay) {
    Technique technique;
    technique.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
    technique.stages = {holesStage()};
    std::map<CullMode, std::size_t> covered;
    for (CullMode cull : {CullMode::None, CullMode::Back, CullMode::Front}) {
        technique.cull = cull;
        const Image image =
            renderTechniqueMesh(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba16F,
                                makeUvSphere(1.0f, 32, 16), sphereView());
        std::size_t count = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                count +=
                    image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2) > 0.02f; // not the black clear
        covered[cull] = count;
    }
    EXPECT_GT(covered[CullMode::None], covered[CullMode::Back] + 50);
    EXPECT_GT(covered[CullMode::None], covered[CullMode::Front] + 50);
    EXPECT_GT(covered[CullMode::Front], 100u);
}

// A technique's own light: coloured diffuse and specular, a small ambient, directional or a point light
// just above the sphere; and COLOR_MATERIAL taking the diffuse colour from the vertices.
struct LightCase {
    const char* name;
    Light light;
    bool colorMaterial;
    PrimaryColor primary;
};

class TechniqueLight : public GpuTest, public ::testing::WithParamInterface<LightCase> {};

TEST_P(TechniqueLight, MatchesTheReference) {
    const LightCase& given = GetParam();
    Technique technique;
    technique.name = std::string("light-") + given.name;
    technique.light = given.light;
    technique.material = {.diffuse = {0.7f, 0.75f, 0.8f, 1.0f},
                          .specular = {0.6f, 0.6f, 0.6f},
                          .shininess = 20,
                          .colorMaterial = given.colorMaterial};
    technique.primary = given.primary;
    technique.stages = {primaryColorStage()};
    FormBounds bounds;
    bounds.fused = 0.1;
    bounds.multipass32 = 0.1;
    bounds.fraction = 0.0;
    expectFormsMatchReference(engine(), technique.name, technique, coloredSphere(), sphereView(), bounds,
                              900);
}

INSTANTIATE_TEST_SUITE_P(
    Lights, TechniqueLight,
    ::testing::Values(
        LightCase{"directional-coloured",
                  {.position = {-0.4f, -0.6f, 0.7f, 0.0f},
                   .diffuse = {1.0f, 0.7f, 0.4f},
                   .specular = {0.3f, 0.6f, 1.0f},
                   .ambient = {0.05f, 0.1f, 0.2f}},
                  false,
                  PrimaryColor::LightingPerPixel},
        LightCase{"point", {.position = {0.3f, -1.4f, 1.2f, 1.0f}}, false, PrimaryColor::LightingPerPixel},
        LightCase{"point-per-vertex",
                  {.position = {0.3f, -1.4f, 1.2f, 1.0f}},
                  false,
                  PrimaryColor::LightingPerVertex},
        LightCase{"color-material", {}, true, PrimaryColor::LightingPerPixel},
        LightCase{"color-material-per-vertex", {}, true, PrimaryColor::DiffusePerVertex}),
    [](const auto& info) {
        std::string name = info.param.name;
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

// Texgen set per coordinate: s from an object plane, t from UV0, and q from an eye plane, which makes the
// lookup projective.
TEST_F(GpuTest, TexgenPerCoordinateMatchesTheReference) {
    for (Evaluation evaluation : {Evaluation::PerVertex, Evaluation::PerPixel}) {
        Stage stage;
        stage.texture = checkerSource(16, 8, kOpaque, {0.2f, 0.4f, 0.9f, 1.0f});
        stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
        stage.mode = EnvMode::Replace;
        stage.texCoord.source = TexCoordSource::Uv0;
        stage.texCoord.evaluation = evaluation;
        stage.texCoord.perCoordinate = {TexGenMode::ObjectLinear, TexGenMode::Off, TexGenMode::Off,
                                        TexGenMode::EyeLinear};
        stage.texCoord.planes = {glm::vec4(0.35f, 0.2f, 0.0f, 0.5f), glm::vec4(0.0f), glm::vec4(0.0f),
                                 glm::vec4(0.0f, 0.0f, -0.08f, 0.6f)};
        Technique technique;
        technique.name = "texgen-per-coordinate-" + std::string(evaluationName(evaluation));
        technique.stages = {stage};
        expectFormsMatchReference(engine(), technique.name, technique, makeUvSphere(1.0f, 32, 16),
                                  sphereView(), nearestBounds(), 900);
    }
}

// More than two coordinate sets: four units on UV0 .. UV3 (glMultiTexCoord for units 2 and 3), each set laid
// out differently over the plane, so that a unit reading the wrong set shows.
MeshData planeWithFourUvSets() {
    MeshData plane = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    for (Vertex& v : plane.vertices) {
        v.uv2 = {2.0f * v.uv0.y, 1.5f * v.uv0.x}; // swapped and stretched
        v.uv3 = {0.25f + 3.0f * v.uv0.x, 0.5f - v.uv0.y};
    }
    return plane;
}

Technique fourUvSetTechnique() {
    Technique technique;
    technique.name = "four-uv-sets";
    const glm::vec4 colours[4][2] = {{{0.9f, 0.9f, 0.6f, 1}, {0.5f, 0.7f, 0.9f, 1}},
                                     {{1, 0.8f, 0.8f, 1}, {0.6f, 0.9f, 0.6f, 1}},
                                     {{1, 1, 1, 1}, {0.5f, 0.5f, 0.9f, 1}},
                                     {{1, 1, 1, 1}, {0.8f, 0.6f, 0.4f, 1}}};
    for (int set = 0; set < kUvSets; ++set) {
        Stage stage;
        stage.texture = checkerSource(8, 2 + 2 * set, colours[set][0], colours[set][1]);
        stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
        stage.texCoord.source = set == 0   ? TexCoordSource::Uv0
                                : set == 1 ? TexCoordSource::Uv1
                                : set == 2 ? TexCoordSource::Uv2
                                           : TexCoordSource::Uv3;
        technique.stages.push_back(stage);
    }
    return technique;
}

TEST_F(GpuTest, FourUvSetsMatchTheReference) {
    expectFormsMatchReference(engine(), "four-uv-sets", fourUvSetTechnique(), planeWithFourUvSets(),
                              quadMeshView({.size = 48}), nearestBounds(), 2000);
}

// Through the tessellator too: a displaced plane whose stage reads UV2 (a copy of UV0) draws what the same
// stage on UV0 draws.
TEST_F(GpuTest, UvSetsTwoAndThreePassThroughTheTessellator) {
    MeshData plane = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    computeSurfaceDerivatives(plane);
    for (Vertex& v : plane.vertices)
        v.uv2 = v.uv0;
    Technique technique;
    technique.displacement = {
        .tessellationLevel = 4,
        .height = {.procedural = {.kind = ProceduralKind::SineBumps, .size = 32, .cells = 1},
                   .colorSpace = ColorSpace::Linear,
                   .mipmaps = false},
        .scale = 0.1f};
    Stage stage;
    stage.texture = checkerSource(8, 4, kOpaque, {0.2f, 0.4f, 0.9f, 1.0f});
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    technique.stages = {stage};
    const MeshView view{
        .camera = {.eye = {0.3f, -2.4f, 1.8f}, .target = {0.0f, 0.0f, 0.0f}}, .width = 48, .height = 48};
    const Image onUv0 = renderTechniqueMesh(engine(), technique, Form::MultiTexture,
                                            IntermediatePrecision::Rgba16F, plane, view);
    technique.stages[0].texCoord.source = TexCoordSource::Uv2;
    const Image onUv2 = renderTechniqueMesh(engine(), technique, Form::MultiTexture,
                                            IntermediatePrecision::Rgba16F, plane, view);
    EXPECT_EQ(onUv0.pixels, onUv2.pixels);
    std::size_t lit = 0;
    for (int y = 0; y < onUv0.height; ++y)
        for (int x = 0; x < onUv0.width; ++x)
            lit += onUv0.at(x, y, 2) > 0.3f;
    EXPECT_GT(lit, 100u) << "the checker's blue squares show";
}

// FRAMEBUFFER passes: a light map multiplied in (DST_COLOR, ZERO), then an alpha-tested decal laid over
// it (SRC_ALPHA, ONE_MINUS_SRC_ALPHA): folded into the fused shader, and drawn as passes of their own in
// the multi-pass form and where the technique's depth state keeps them apart.
Technique framebufferPassTechnique() {
    Technique technique;
    technique.name = "framebuffer-passes";
    technique.material.diffuse = {0.9f, 0.8f, 0.7f, 1.0f};
    Stage base;
    base.texture = checkerSource(16, 8, {0.9f, 0.9f, 0.6f, 1.0f}, {0.5f, 0.7f, 0.9f, 1.0f});
    base.sampler = SamplerDesc::nearest(Wrap::Repeat);
    technique.stages = {base};
    Stage lightMap;
    lightMap.texture = checkerSource(8, 2, {1.0f, 0.8f, 0.6f, 1.0f}, {0.4f, 0.5f, 0.6f, 1.0f});
    lightMap.sampler = SamplerDesc::nearest(Wrap::Repeat);
    lightMap.mode = EnvMode::Replace;
    Stage decal;
    decal.texture = checkerSource(8, 4, {0.1f, 0.9f, 0.2f, 0.75f}, {0.9f, 0.1f, 0.1f, 0.25f});
    decal.sampler = SamplerDesc::nearest(Wrap::Repeat);
    decal.mode = EnvMode::Replace;
    technique.passes = {
        ExtraPass{
            .name = "light_map",
            .stages = {lightMap},
            .target = PassTarget::Framebuffer,
            .blending = {.enable = true, .source = BlendFactor::DstColor, .destination = BlendFactor::Zero}},
        ExtraPass{.name = "decal",
                  .stages = {decal},
                  .target = PassTarget::Framebuffer,
                  .alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f},
                  .blending = {.enable = true}}};
    return technique;
}

TEST_F(GpuTest, FramebufferPassesFoldedOrApartMatchTheReference) {
    Technique technique = framebufferPassTechnique();
    const Plan folded = compile(technique, {.form = Form::MultiTexture}, context().capabilities());
    ASSERT_EQ(folded.passes.size(), 1u) << folded.text();
    EXPECT_EQ(folded.passes[0].program.framebufferPasses, (std::vector<std::string>{"light_map", "decal"}));
    const Plan multipass = compile(technique, {.form = Form::MultiPass}, context().capabilities());
    EXPECT_EQ(multipass.passes.back().name, "framebuffer decal") << multipass.text();
    EXPECT_EQ(multipass.passes.back().depth.function, CompareFunction::Equal);
    expectFormsMatchReference(engine(), technique.name, technique, QuadView{.size = 32});
    // LEQUAL without depth writes keeps them apart in the fused form too: still the same image.
    technique.name = "framebuffer-passes-apart";
    technique.depth.write = false;
    const Plan apart = compile(technique, {.form = Form::MultiTexture}, context().capabilities());
    ASSERT_EQ(apart.passes.size(), 3u) << apart.text();
    EXPECT_NE(apart.text().find("passes of their own"), std::string::npos) << apart.text();
}

// The fused shader blends a FRAMEBUFFER pass with the constant colour of the pass's own blending.
TEST_F(GpuTest, FramebufferPassBlendConstantIsThePasses) {
    Technique technique = framebufferPassTechnique();
    technique.passes.pop_back();
    technique.passes[0].blending = {.enable = true,
                                    .source = BlendFactor::ConstantColor,
                                    .destination = BlendFactor::OneMinusConstantColor,
                                    .constant = {0.25f, 0.5f, 0.75f, 0.5f}};
    technique.name = "framebuffer-pass-constant";
    expectFormsMatchReference(engine(), technique.name, technique, QuadView{.size = 32});
}

} // namespace
} // namespace texgraph::testing
