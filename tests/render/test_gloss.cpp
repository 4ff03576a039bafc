// Gloss mapping (the lecture: "control the specular component of the lighting equation"): the diffuse term
// times the tiles, plus the specular term scaled per texel by a gloss map, as one description whose
// MULTIPASS form adds the specular pass in the framebuffer (ONE, ONE). Both forms, every precision, on a
// floor seen in perspective with the highlight in view, against the double-precision mesh reference.
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/technique_json.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

Technique glossExample() {
    Technique technique =
        readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / "gloss_map.json");
    // Without mip maps, and with one filter either way, the level of detail does not matter: the reference's
    // per-pixel footprint and the device's 2x2 quads cannot disagree.
    for (auto* stages : {&technique.stages, &technique.passes[0].stages})
        for (auto& stage : *stages)
            if (stage.texture.kind != TextureSource::Kind::Pass) {
                stage.texture.mipmaps = false;
                stage.sampler = SamplerDesc::bilinear(Wrap::Repeat);
            }
    return technique;
}

// The mirror direction of the frame's light about the floor's normal passes through the floor's centre from
// this eye, so the highlight sits in the middle of the image.
MeshView floorView() {
    return {.model = glm::mat4(1.0f),
            .camera = {.eye = {-0.6f, 1.0f, 1.6f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 60.0f},
            .width = 64,
            .height = 64};
}

FormBounds bilinearBounds(const Context& context) {
    // Two bilinear textures: the tiles (contrast 0.35, under the diffuse term) and the gloss map (contrast up
    // to 1, under a specular term up to 0.9); each may be off by its contrast times one weight step per axis.
    const double step = std::ldexp(1.0, -static_cast<int>(context.capabilities().subTexelPrecisionBits));
    const double filtering = 255.0 * (0.35 + 0.9) * 2.0 * step + 0.1;
    FormBounds bounds;
    bounds.fused = filtering;
    bounds.multipass32 = filtering;
    bounds.multipass16 = filtering + 0.6;
    bounds.multipass8 = filtering + 2.01; // the specular pass and the accumulation each stored in 8 bits
    return bounds;
}

TEST_F(GpuTest, GlossMappedFloorMatchesTheReferenceInBothForms) {
    const MeshData floor = makePlane(1.0f, {0.0f, 0.0f}, {2.0f, 2.0f});
    expectFormsMatchReference(engine(), "gloss-floor", glossExample(), floor, floorView(),
                              bilinearBounds(context()), 2400); // the floor covers about 2600 pixels
}

// The gloss map matters: with it replaced by white (uniform gloss) the highlight changes by far more than
// the bounds, so the comparison above would see a gloss map that was ignored.
TEST_F(GpuTest, GlossMapChangesTheHighlight) {
    const MeshData floor = makePlane(1.0f, {0.0f, 0.0f}, {2.0f, 2.0f});
    const Technique glossy = glossExample();
    Technique uniform = glossy;
    uniform.passes[0].stages[0].texture.procedural = {.kind = ProceduralKind::Checker, .size = 4, .cells = 1};
    const MeshReference mapped = referenceTechniqueMesh(glossy, floor, floorView());
    const MeshReference plain = referenceTechniqueMesh(uniform, floor, floorView());
    double largest = 0.0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            largest = std::max(
                largest, static_cast<double>(std::abs(mapped.image.at(x, y, 1) - plain.image.at(x, y, 1))));
    EXPECT_GT(largest * 255.0, 40.0);
    const Image render = renderTechniqueMesh(engine(), glossy, Form::MultiPass,
                                             IntermediatePrecision::Rgba16F, floor, floorView());
    double fromPlain = 0.0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            fromPlain = std::max(fromPlain,
                                 static_cast<double>(std::abs(render.at(x, y, 1) - plain.image.at(x, y, 1))));
    EXPECT_GT(fromPlain * 255.0, 40.0);
    // The specular term changes colour only: the floor stays opaque (GL's ADD multiplies alphas).
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            ASSERT_EQ(render.at(x, y, 3), 1.0f) << x << ", " << y;
}

} // namespace
} // namespace texgraph::testing
