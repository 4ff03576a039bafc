// Normals and texgen planes at the extremes, against the double-precision reference in every form:
//   - vertex normals of length 300 and 1e-4 (the fp16 cases). texgraph does no fp16 arithmetic: the
//     shaders normalize in 32-bit float, where both lengths are ordinary; its fp16 paths are storage (the
//     RGBA16F accumulation between passes, RG16F slope maps), which the multi-pass RGBA16F form puts the
//     lit and texgen results through. In fp16 itself 300^2 = 90000 overflows (the largest half is 65504)
//     and (1e-4)^2 underflows to 0, so a half-precision normalize would give 0 or NaN for both;
//   - zero normals: texgen and per-vertex lighting take a normal that faces the viewer (a vertex has no
//     face), per-pixel lighting the triangle's own normal;
//   - EYE_LINEAR planes given under a modelview scaled by 1e-6 (a condition number of 1e6), and under a
//     singular one, which is an error rather than planes of infinities.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "quad_render.hpp"
#include "technique_check.hpp"
#include "texgraph/error.hpp"
#include "texgraph/technique_names.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

const glm::vec4 kWarm{0.95f, 0.55f, 0.15f, 1.0f}, kCool{0.1f, 0.35f, 0.85f, 1.0f};

Stage checkerStage(TexCoordSource source, Evaluation evaluation) {
    Stage stage;
    stage.texture = checkerSource(32, 16, kWarm, kCool);
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    stage.mode = EnvMode::Modulate;
    stage.texCoord.source = source;
    stage.texCoord.evaluation = evaluation;
    // Reflection and normal vectors lie in [-1, 1]: map them onto the texture once.
    if (source == TexCoordSource::ReflectionMap || source == TexCoordSource::NormalMap)
        stage.textureMatrix = textureMatrixFrom({0.25f, 0.25f}, {0.5f, 0.5f}, 0.0f);
    return stage;
}

// A nearest checker differs from its neighbour texel by at most its contrast (0.85): texel edges within
// float rounding of a pixel centre may read the neighbour, nothing else.
FormBounds nearestBounds() {
    FormBounds bounds;
    bounds.fraction = 0.0025;
    bounds.hardFail = 255.0 * 0.85 + 0.05;
    return bounds;
}

const MeshView kSphereView{
    .camera = {.eye = {0.5f, -3.6f, 1.6f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 45.0f},
    .width = 64,
    .height = 64};

MeshData scaledNormals(MeshData mesh, float length) {
    for (auto& vertex : mesh.vertices)
        vertex.normal *= length;
    return mesh;
}

// The lit sphere with a sphere-mapped checker, its normals 300 and 1e-4 long: the same image as unit normals,
// which is what the reference (normalizing in double) draws.
TEST_F(GpuTest, NormalsOfAnyLengthShadeAsUnitNormals) {
    const MeshData sphere = makeUvSphere(1.0f, 32, 16);
    for (const Evaluation evaluation : {Evaluation::PerVertex, Evaluation::PerPixel}) {
        Technique technique{.name = "normal-length-" + std::string(evaluationName(evaluation))};
        technique.primary = evaluation == Evaluation::PerPixel ? PrimaryColor::LightingPerPixel
                                                               : PrimaryColor::LightingPerVertex;
        technique.stages = {checkerStage(TexCoordSource::SphereMap, evaluation)};
        for (const float length : {300.0f, 1e-4f}) {
            const MeshData mesh = scaledNormals(sphere, length);
            expectFormsMatchReference(engine(), technique.name + "-" + std::to_string(length), technique,
                                      mesh, kSphereView, nearestBounds(), 900);
            const Image image = renderTechniqueMesh(engine(), technique, Form::MultiPass,
                                                    IntermediatePrecision::Rgba16F, mesh, kSphereView);
            const Image unit = renderTechniqueMesh(engine(), technique, Form::MultiPass,
                                                   IntermediatePrecision::Rgba16F, sphere, kSphereView);
            EXPECT_EQ(countNonFinite(image), 0u);
            const ImageStats stats =
                compareImages(image, unit, {.maxDiff = 1.0, .fraction = 0.0025, .hardFail = 255});
            std::cout << technique.name << ", normals " << length
                      << " long, against unit normals through RGBA16F: " << stats.describe() << "\n";
            EXPECT_LE(stats.fractionAbove, 0.0025) << technique.name << " " << length;
        }
    }
}

// A plane with zero normals under a perspective camera. Every texgen mode that reads the normal takes the
// one facing the viewer (so R = -u: the reflection points back at the eye), per vertex and per pixel, in the
// shader and the reference alike, and lighting takes the face's normal; no pixel is NaN.
TEST_F(GpuTest, ZeroNormalsFaceTheViewer) {
    MeshData plane = makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f));
    for (auto& vertex : plane.vertices)
        vertex.normal = glm::vec3(0.0f);
    const MeshView view{
        .camera = {.eye = {0.3f, -0.6f, 2.2f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 60.0f},
        .width = 64,
        .height = 64};
    for (const TexCoordSource source :
         {TexCoordSource::SphereMap, TexCoordSource::ReflectionMap, TexCoordSource::NormalMap})
        for (const Evaluation evaluation : {Evaluation::PerVertex, Evaluation::PerPixel}) {
            Technique technique{.name = "zero-normals-" + std::string(texCoordSourceName(source)) + "-" +
                                        std::string(evaluationName(evaluation))};
            Stage stage = checkerStage(source, evaluation);
            stage.mode = EnvMode::Replace;
            // The normals all face one way per vertex, so magnify the small range they cover.
            stage.textureMatrix = stage.textureMatrix * textureMatrixFrom({0.0f, 0.0f}, {8.0f, 8.0f}, 0.0f);
            technique.stages = {stage};
            expectFormsMatchReference(engine(), technique.name, technique, plane, view, nearestBounds(),
                                      2000);
        }
    // Lit per vertex: each vertex's normal faces the viewer, as the reference draws it.
    const Technique litPerVertex{.name = "zero-normals-lit-per-vertex",
                                 .stages = {primaryColorStage()},
                                 .primary = PrimaryColor::LightingPerVertex};
    expectFormsMatchReference(engine(), litPerVertex.name, litPerVertex, plane, view, nearestBounds(), 2000);
    // Lit per pixel: the face's normal, (0, 0, 1), exactly as if the vertices had it.
    MeshData faced = plane;
    for (auto& vertex : faced.vertices)
        vertex.normal = glm::vec3(0.0f, 0.0f, 1.0f);
    const Technique lit{.name = "zero-normals-lit",
                        .stages = {primaryColorStage()},
                        .primary = PrimaryColor::LightingPerPixel};
    const Image zero =
        renderTechniqueMesh(engine(), lit, Form::MultiTexture, IntermediatePrecision::Rgba32F, plane, view);
    const Image withFace =
        renderTechniqueMesh(engine(), lit, Form::MultiTexture, IntermediatePrecision::Rgba32F, faced, view);
    saveForViewing(zero, "extremes", "zero-normals-lit");
    saveForViewing(withFace, "extremes", "face-normals-lit");
    EXPECT_EQ(countNonFinite(zero), 0u);
    EXPECT_LE(compareImages(zero, withFace, {}).max * 255.0, 0.01);
}

// EYE_LINEAR planes given under M = rotate(30 degrees) * scale(1, 1, 1e-6): the planes act as p * M^-1, whose
// entries reach 1e6. Inverted in double on the CPU, the planes the shader gets are those of the reference;
// the square shows the same texels.
TEST_F(GpuTest, EyeLinearUnderANearSingularModelview) {
    Stage stage;
    stage.texture = checkerSource(16, 4, kWarm, kCool);
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    stage.mode = EnvMode::Replace;
    stage.texCoord.source = TexCoordSource::EyeLinear;
    const glm::mat4 nearSingular = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), {0.0f, 0.0f, 1.0f}) *
                                   glm::scale(glm::mat4(1.0f), {1.0f, 1.0f, 1e-6f});
    stage.texCoord.eyePlaneModelView = nearSingular;
    // The z coefficients are what M^-1 multiplies by 1e6: 1e-6 of them is 1 in the planes used.
    stage.texCoord.planes = {glm::vec4(0.75f, 0.1f, 2e-7f, 0.5f), glm::vec4(-0.1f, 0.75f, -1e-7f, 0.5f),
                             glm::vec4(0.0f), glm::vec4(0.0f)};
    for (const Evaluation evaluation : {Evaluation::PerVertex, Evaluation::PerPixel}) {
        stage.texCoord.evaluation = evaluation;
        const Technique technique{
            .name = "eye-linear-near-singular-" + std::string(evaluationName(evaluation)), .stages = {stage}};
        FormBounds bounds;
        bounds.fraction = 0.02; // as the texgen tests: texel edges within float rounding of pixel centres
        bounds.hardFail = 255.0;
        expectFormsMatchReference(engine(), technique.name, technique, QuadView{.size = 32}, bounds);
    }

    stage.texCoord.eyePlaneModelView = glm::scale(glm::mat4(1.0f), {1.0f, 1.0f, 0.0f});
    const Technique singular{.name = "eye-linear-singular", .stages = {stage}};
    try {
        renderTechniqueQuad(engine(), singular, Form::MultiTexture, IntermediatePrecision::Rgba32F,
                            QuadView{.size = 8});
        ADD_FAILURE() << "a singular eye-plane modelview must be an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace texgraph::testing
