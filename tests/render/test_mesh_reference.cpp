// Techniques on meshes of known geometry, a UV sphere and a torus under a perspective camera, compared pixel
// by pixel with the double-precision mesh reference in both forms at every intermediate precision: texture
// coordinates, every texgen mode per vertex and per pixel, lighting per vertex and per pixel under a
// non-uniform scale, two stages, overlapping layers. Pixels whose centre lies on a silhouette, seam or depth
// order change are skipped (reference_raster.hpp); the rest must match.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "technique_check.hpp"
#include "texgraph/environment_technique.hpp"
#include "texgraph/technique_names.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

constexpr std::uint32_t kSize = 64;

MeshView sphereView(float turnDegrees = 30.0f) {
    return turnedSphereView(kSize, turnDegrees);
}

const MeshData& sphere() {
    static const MeshData mesh = makeUvSphere(1.0f, 32, 16);
    return mesh;
}

// About 1100 pixels of the 64 x 64 image show the sphere.
constexpr std::size_t kSphereMinimum = 900;

const glm::vec4 kWarm{0.95f, 0.55f, 0.15f, 1.0f}, kCool{0.1f, 0.35f, 0.85f, 1.0f};

// A nearest-sampled texel differs from its neighbour by at most the checker's contrast: an error larger
// than that is not a texel read across an edge but a wrong value.
double contrast255(glm::vec4 a, glm::vec4 b) {
    const glm::vec4 d = glm::abs(a - b);
    return 255.0 * std::max({d.r, d.g, d.b, d.a}) + 0.05;
}

Stage checkerStage(int cells, glm::vec4 a = kWarm, glm::vec4 b = kCool) {
    Stage stage;
    stage.texture = checkerSource(2 * cells, cells, a, b);
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    stage.mode = EnvMode::Replace;
    return stage;
}

Technique oneStage(const std::string& name, Stage stage) {
    Technique technique;
    technique.name = name;
    technique.stages = {stage};
    return technique;
}

// Nearest sampling reads the texel the reference reads except where a texel edge passes within the device's
// error of the pixel centre's coordinate. Vertex positions snapped to 1/256 pixel move the interpolated
// coordinate by at most 1/512 pixel's worth of its gradient, which with about one texel edge per pixel
// (near the silhouette) puts 0.4 % of the sphere's pixels, 0.1 % of the pixels compared, in reach of a
// neighbouring texel; float texgen adds about 1e-6 texel. 0.25 % of the compared pixels may read the
// neighbour, and no error may exceed the checker's contrast.
FormBounds nearestBounds() {
    FormBounds bounds;
    bounds.fraction = 0.0025;
    bounds.hardFail = contrast255(kWarm, kCool);
    return bounds;
}

// 16 cells of 2 texels: cells of 22.5 degrees on the sphere, 4 to 10 pixels wide in view.
constexpr int kCells = 16;

// The checker's cells are squeezed along u by the texture matrix, so that it is not symmetric in u and v
// and the comparison would see them swapped.
Stage uv0Stage() {
    Stage stage = checkerStage(kCells);
    stage.textureMatrix = textureMatrixFrom({0.0f, 0.0f}, {2.0f, 1.0f}, 0.0f);
    return stage;
}

TEST_F(GpuTest, SphereWithANearestCheckerOnUv0) {
    expectFormsMatchReference(engine(), "mesh-sphere-uv0", oneStage("sphere-uv0", uv0Stage()), sphere(),
                              sphereView(), nearestBounds(), kSphereMinimum);
}

// The comparison must see a geometric error: the sphere turned by one degree against its reference (one
// render, compared at the bounds above) fails.
TEST_F(GpuTest, SphereTurnedByOneDegreeDoesNotMatch) {
    const Technique technique = oneStage("sphere-uv0", uv0Stage());
    const MeshReference reference = referenceTechniqueMesh(technique, sphere(), sphereView(31.0f));
    const Image render = renderTechniqueMesh(engine(), technique, Form::MultiTexture,
                                             IntermediatePrecision::Rgba16F, sphere(), sphereView());
    const FormBounds bounds = nearestBounds();
    const Tolerance tolerance{
        .maxDiff = bounds.fused, .fraction = bounds.fraction, .hardFail = bounds.hardFail};
    const auto stats = compareImagesMasked(render, reference.image, reference.reliable, tolerance);
    std::cout << "sphere turned by one degree: " << stats.describe() << "\n";
    EXPECT_FALSE(judge(stats, tolerance).pass);
    EXPECT_GT(stats.fractionAbove, 4 * bounds.fraction); // by a wide margin
}

struct TexGenCase {
    TexCoordSource source;
    Evaluation evaluation;
};

class MeshTexGen : public GpuTest, public ::testing::WithParamInterface<TexGenCase> {};

TEST_P(MeshTexGen, SphereMatchesTheReference) {
    const auto [source, evaluation] = GetParam();
    Stage stage = checkerStage(kCells);
    stage.texCoord.source = source;
    stage.texCoord.evaluation = evaluation;
    // OBJECT_LINEAR: planes across the unit sphere's object space. EYE_LINEAR: the same planes given under
    // the camera's view matrix, so they measure world space, as a GL program sets them up.
    stage.texCoord.planes = {glm::vec4(0.4f, 0.1f, 0.0f, 0.5f), glm::vec4(0.0f, 0.3f, 0.4f, 0.5f),
                             glm::vec4(0.0f), glm::vec4(0.0f)};
    stage.texCoord.eyePlaneModelView = sphereView().camera.view();
    // Reflection and normal vectors lie in [-1, 1]: map them onto the texture once.
    if (source == TexCoordSource::ReflectionMap || source == TexCoordSource::NormalMap ||
        source == TexCoordSource::EnvironmentCube)
        stage.textureMatrix = textureMatrixFrom({0.25f, 0.25f}, {0.5f, 0.5f}, 0.0f);
    const std::string name =
        std::string(texCoordSourceName(source)) + "-" + std::string(evaluationName(evaluation));
    expectFormsMatchReference(engine(), "mesh-sphere-texgen-" + name, oneStage(name, stage), sphere(),
                              sphereView(), nearestBounds(), kSphereMinimum);
}

std::vector<TexGenCase> texGenCases() {
    std::vector<TexGenCase> cases;
    // The ENV_ sources: a reflective sphere's R covers every direction but a cone behind it, so each
    // environment map's indexing is compared with environment_map.hpp's across its whole image.
    for (auto source :
         {TexCoordSource::ObjectLinear, TexCoordSource::EyeLinear, TexCoordSource::SphereMap,
          TexCoordSource::ReflectionMap, TexCoordSource::NormalMap, TexCoordSource::EnvironmentCube,
          TexCoordSource::EnvironmentSphere, TexCoordSource::EnvironmentLatLong,
          TexCoordSource::EnvironmentParaboloidFront, TexCoordSource::EnvironmentParaboloidBack})
        for (auto evaluation : {Evaluation::PerVertex, Evaluation::PerPixel})
            cases.push_back({source, evaluation});
    return cases;
}

INSTANTIATE_TEST_SUITE_P(AllModes, MeshTexGen, ::testing::ValuesIn(texGenCases()), [](const auto& info) {
    return std::string(texCoordSourceName(info.param.source)) + "_" +
           std::string(evaluationName(info.param.evaluation));
});

// A partially reflective object (the lecture's "Partially Reflective Objects", reflectiveTechnique): the
// environment in the reflected direction and the surface's own colour, mixed by a reflectivity. One
// description: a multi-texture INTERPOLATE whose weight is the constant's alpha, which multi-pass lowers to a
// framebuffer blend (the surface pass writes 1 - reflectivity as its alpha and blends over the environment
// pass). The environment's sun is brighter than 1: texels enter the stages clamped, so both forms saturate
// alike.
class PartialReflection : public GpuTest, public ::testing::WithParamInterface<float> {};

TEST_P(PartialReflection, MixesColourAndEnvironmentByTheReflectivity) {
    const float reflectivity = GetParam();
    Technique technique =
        reflectiveTechnique("partial-reflection", {.map = EnvironmentMapKind::LatLong,
                                                   .size = 32,
                                                   .reflectivity = reflectivity,
                                                   .surface = checkerStage(kCells).texture});
    // Nearest lookups, which the reference reproduces exactly.
    for (Stage& stage : technique.stages) {
        const Wrap wrapU = stage.sampler.wrapU;
        stage.sampler = SamplerDesc::nearest(Wrap::ClampToEdge);
        stage.sampler.wrapU = wrapU;
    }
    ASSERT_EQ(technique.stages.size(), reflectivity < 1.0f ? 2u : 1u);
    const Plan multipass = compile(technique, {.form = Form::MultiPass}, context().capabilities());
    const bool blended =
        std::any_of(multipass.passes.begin(), multipass.passes.end(), [](const PlanPass& pass) {
            return pass.blend.enable && pass.blend.srcColor == BlendFactor::OneMinusSrcAlpha &&
                   pass.blend.dstColor == BlendFactor::SrcAlpha;
        });
    if (reflectivity < 1.0f)
        EXPECT_TRUE(blended) << "the environment stage is a blended pass:\n" << multipass.text();
    const std::string name = "partial-reflection-" + std::to_string(static_cast<int>(reflectivity * 100));
    FormBounds bounds = nearestBounds();
    bounds.hardFail = 255.0; // nearest lookups of the environment's texels flip at texel edges
    expectFormsMatchReference(engine(), name, technique, sphere(), sphereView(), bounds, kSphereMinimum);
}

INSTANTIATE_TEST_SUITE_P(Reflectivities, PartialReflection, ::testing::Values(0.0f, 0.3f, 0.7f, 1.0f),
                         [](const auto& info) { return std::to_string(static_cast<int>(info.param * 100)); });

// The lit material modulating a bilinear checker. Bilinear weights come in steps of 2^-subTexelPrecisionBits
// of a texel, so the filtered value may be off by the texel contrast times one step in each axis; the
// lighting adds float rounding only.
class MeshLighting : public GpuTest, public ::testing::WithParamInterface<PrimaryColor> {};

TEST_P(MeshLighting, ModulatesABilinearTextureOnTheSphere) {
    Stage stage = checkerStage(4, {1.0f, 0.9f, 0.6f, 1.0f}, {0.3f, 0.5f, 0.9f, 1.0f});
    stage.sampler = SamplerDesc::bilinear(Wrap::Repeat);
    stage.mode = EnvMode::Modulate;
    Technique technique =
        oneStage(GetParam() == PrimaryColor::LightingPerVertex ? "per-vertex" : "per-pixel", stage);
    technique.primary = GetParam();
    technique.material = {
        .diffuse = {0.9f, 0.85f, 0.8f, 1.0f}, .specular = {0.5f, 0.5f, 0.5f}, .shininess = 12.0f};
    const double step = std::ldexp(1.0, -static_cast<int>(context().capabilities().subTexelPrecisionBits));
    const double filtering = 255.0 * 0.7 * 2.0 * step; // contrast 0.7, one step in each axis
    FormBounds bounds;
    bounds.fused = filtering + 0.1;
    bounds.multipass32 = filtering + 0.1;
    bounds.multipass16 = filtering + 0.6;
    bounds.multipass8 = filtering + 1.01;
    expectFormsMatchReference(engine(), "mesh-sphere-lit-" + technique.name, technique, sphere(),
                              sphereView(), bounds, kSphereMinimum);
}

INSTANTIATE_TEST_SUITE_P(PerVertexAndPerPixel, MeshLighting,
                         ::testing::Values(PrimaryColor::LightingPerVertex, PrimaryColor::LightingPerPixel),
                         [](const auto& info) {
                             return info.param == PrimaryColor::LightingPerVertex ? std::string("PerVertex")
                                                                                  : std::string("PerPixel");
                         });

// Stage 0 modulates the per-pixel lit material by a checker on uv0; stage 1 decals a translucent sphere-map
// checker over it, so both the coordinates and the chain are per fragment.
TEST_F(GpuTest, SphereWithTwoStages) {
    Stage base = checkerStage(kCells);
    base.mode = EnvMode::Modulate;
    Stage decal = checkerStage(4, {1.0f, 1.0f, 1.0f, 0.6f}, {0.2f, 0.9f, 0.3f, 0.3f});
    decal.texCoord.source = TexCoordSource::SphereMap;
    decal.mode = EnvMode::Decal;
    Technique technique;
    technique.name = "two-stages";
    technique.stages = {base, decal};
    technique.primary = PrimaryColor::LightingPerPixel;
    technique.material.specular = {0.3f, 0.3f, 0.3f};
    FormBounds bounds = nearestBounds();
    // A texel read across an edge in either stage moves the result by at most both contrasts.
    bounds.hardFail = contrast255(kWarm, kCool) + contrast255({1, 1, 1, 0.6f}, {0.2f, 0.9f, 0.3f, 0.3f});
    expectFormsMatchReference(engine(), "mesh-sphere-two-stages", technique, sphere(), sphereView(), bounds,
                              kSphereMinimum);
}

// A torus seen from low down: above its near side the inside of its far side shows, and where the near
// side's contour passes in front of it two front-facing layers cover the pixel (about 150 pixels, most of
// them with the farther layer drawn last), so the depth test decides. About 1350 pixels show the torus.
TEST_F(GpuTest, TorusWithALitCheckerOnUv0) {
    Stage stage = checkerStage(kCells);
    stage.mode = EnvMode::Modulate;
    Technique technique = oneStage("torus", stage);
    technique.primary = PrimaryColor::LightingPerPixel;
    technique.material.specular = {0.4f, 0.4f, 0.4f};
    const MeshView view{
        .model = glm::rotate(glm::mat4(1.0f), glm::radians(15.0f), {0.0f, 0.0f, 1.0f}),
        .camera = {.eye = {0.375f, -3.75f, 1.0f}, .target = {0.0f, 0.0f, -0.1f}, .fovYDegrees = 45.0f},
        .width = kSize,
        .height = kSize};
    expectFormsMatchReference(engine(), "mesh-torus-lit-uv0", technique, makeTorus(1.0f, 0.4f, 48, 24), view,
                              nearestBounds(), 1000);
}

} // namespace
} // namespace texgraph::testing
