// METALLIC_ROUGHNESS, the glTF material's lit colour as a combine function of the technique model: on a
// sphere under a smooth environment it matches the double-precision reference in every form (the multi-pass
// forms read the base colour back from an intermediate), and under a uniform sky a white surface reflects the
// sky at every roughness and metalness (the white furnace), through the technique renderer, which is what
// texgraph-view draws with.
#include "gpu_test.hpp"
#include "mesh_render.hpp"
#include "technique_check.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/image_lighting.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_lighting.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

constexpr std::uint32_t kSize = 64;
constexpr int kPrefilteredSize = 32;

// A smooth sky of at most unit radiance (so the lit colour stays in [0, 1], where the plan's error bound
// for a stored base colour holds): brighter and bluer towards +z, warmer towards +x, a dim ground.
glm::dvec3 smoothSky(const glm::dvec3& d) {
    const double up = std::max(d.z, 0.0), down = std::max(-d.z, 0.0);
    return glm::dvec3(0.35 + 0.3 * up + 0.25 * std::max(d.x, 0.0), 0.3 + 0.4 * up, 0.25 + 0.6 * up) *
           (1.0 - 0.6 * down);
}

struct Lighting {
    PrefilteredEnvironment environment;
    Image albedoTable = directionalAlbedoTable(kAlbedoTableSize, kAlbedoTableSamples);
    GpuImageLighting device;
    MeshImageLighting mesh;
    Lighting(const Context& context, const Radiance& radiance)
        : environment(prefilterEnvironment(
              makeEnvironmentImages(EnvironmentMapKind::Cube, kPrefilteredSize, radiance), kPrefilteredSize)),
          device(context, environment) {
        mesh = {.device = &device, .reference = {.environment = &environment, .albedoTable = &albedoTable}};
    }
};

// Stage 1 of the test techniques: the lit colour of PREVIOUS (the base colour) with the stage's texture as
// the material values (G roughness, B metallic) and the constant as their factors.
Stage metallicRoughnessStage(TextureSource values, glm::vec4 factors) {
    Stage stage;
    stage.texture = std::move(values);
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    stage.mode = EnvMode::Combine;
    stage.combine.rgb = {.function = CombineFunction::MetallicRoughness,
                         .sources = {{{SourceKind::Previous}, {SourceKind::Texture}, {SourceKind::Constant}}},
                         .operands = {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
    stage.combine.alpha = {
        .function = CombineFunction::Replace,
        .sources = {{{SourceKind::Previous}, {SourceKind::Texture}, {SourceKind::Constant}}},
        .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
    stage.constant = factors;
    return stage;
}

MeshView sphereView() {
    return turnedSphereView(kSize);
}

const MeshData& sphere() {
    static const MeshData mesh = makeUvSphere(1.0f, 32, 16);
    return mesh;
}

class ImageLighting : public GpuTest {};

// Base colours from a checker, roughness 0.2 or 0.8 and metallic 0.9 or 0.1 from another (different cell
// counts, so every combination shows), factors (_, 1, 1): dielectric and metal, smooth and rough, on one
// sphere. The default bounds: float arithmetic against double, and the usual storage of each intermediate.
TEST_F(ImageLighting, MetallicRoughnessMatchesTheReferenceInEveryForm) {
    const Lighting lighting(context(), smoothSky);
    Technique technique;
    technique.name = "metallic-roughness";
    Stage base;
    base.texture = checkerSource(8, 4, {0.9f, 0.6f, 0.2f, 1.0f}, {0.2f, 0.5f, 0.8f, 1.0f});
    base.sampler = SamplerDesc::nearest(Wrap::Repeat);
    base.mode = EnvMode::Replace;
    technique.stages = {base,
                        metallicRoughnessStage(checkerSource(6, 3, {0, 0.2f, 0.9f, 1}, {0, 0.8f, 0.1f, 1}),
                                               {0.0f, 1.0f, 1.0f, 1.0f})};
    FormBounds bounds;
    bounds.fraction = 0.0025; // nearest texel edges within the device's error of a pixel centre
    bounds.hardFail = 60.0;   // such a pixel reads the neighbouring cell: at most the cells' contrast
    expectFormsMatchReference(engine(), "metallic-roughness-sphere", technique, sphere(), sphereView(),
                              bounds, 900, &lighting.mesh);
}

// The white furnace: a white sphere under a sky of uniform radiance 0.5 renders 0.5 (within 1 %) wherever it
// faces the eye by more than about 45 degrees, at metallic 0 and 1 and roughness 0 to 1. Before the
// multiple-scattering term a rough metal lost up to two thirds of it.
TEST_F(ImageLighting, WhiteFurnaceReflectsTheSkyAtEveryRoughness) {
    const Lighting lighting(context(), [](const glm::dvec3&) { return glm::dvec3(0.5); });
    const MeshView view{
        .camera = {.eye = {0.0f, -4.0f, 0.0f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 40.0f},
        .width = kSize,
        .height = kSize};
    for (const float metallic : {0.0f, 1.0f})
        for (const float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            Technique technique;
            technique.name = "furnace";
            technique.stages = {metallicRoughnessStage(checkerSource(2, 1, glm::vec4(1.0f), glm::vec4(1.0f)),
                                                       {0.0f, roughness, metallic, 1.0f})};
            const Image image =
                renderTechniqueMesh(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba16F,
                                    sphere(), view, &lighting.mesh);
            // The sphere is centred; its apparent radius from the pixels it covers.
            int covered = 0;
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x)
                    covered += image.at(x, y, 0) > 0.05f ? 1 : 0;
            const double radius = std::sqrt(covered / 3.14159265358979);
            ASSERT_GT(radius, 10.0) << "the sphere is not in view";
            float low = 1.0f, high = 0.0f;
            int compared = 0;
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x) {
                    const double dx = x + 0.5 - kSize / 2.0, dy = y + 0.5 - kSize / 2.0;
                    if (std::sqrt(dx * dx + dy * dy) > 0.7 * radius) continue;
                    ++compared;
                    for (int c = 0; c < 3; ++c) {
                        low = std::min(low, image.at(x, y, c));
                        high = std::max(high, image.at(x, y, c));
                    }
                }
            std::cout << "white furnace, metallic " << metallic << ", roughness " << roughness << ": " << low
                      << " .. " << high << " over " << compared << " pixels (sky 0.5)\n";
            EXPECT_GT(compared, 300);
            EXPECT_GE(low, 0.495f) << "metallic " << metallic << ", roughness " << roughness;
            EXPECT_LE(high, 0.505f) << "metallic " << metallic << ", roughness " << roughness;
        }
}

// A technique that lights a stage by the frame's image lighting cannot be drawn by a frame without it: an
// error naming the technique, before anything is recorded.
TEST_F(ImageLighting, AFrameWithoutImageLightingIsRefused) {
    Technique technique;
    technique.name = "needs-lighting";
    technique.stages = {metallicRoughnessStage(checkerSource(2, 1, glm::vec4(1.0f), glm::vec4(1.0f)),
                                               {0.0f, 0.5f, 0.0f, 1.0f})};
    try {
        renderTechniqueMesh(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba16F, sphere(),
                            sphereView());
        FAIL() << "rendered without image lighting";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("needs-lighting"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("image lighting"), std::string::npos) << error.what();
    }
}

} // namespace
} // namespace texgraph::testing
