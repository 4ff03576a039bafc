// Texture coordinates far from the origin, under REPEAT and MIRRORED_REPEAT: a 256-texel checker of 8-texel
// squares magnified 4x on a square whose UVs (or whose texture matrix's offset) start at 0, 1, 256, 4096 and
// 1e5 (UVs that a float holds exactly there: the loss under test is the device's, not the data's). The
// render must equal the one at the same offset modulo 2 (MIRRORED_REPEAT's period), with no NaN or infinite
// pixel. Without rebasing, float coordinates lose the fraction as the offset grows (lavapipe: garbage at
// 65536); rebased in double on the CPU (coordinate_rebase.hpp) the square at 1e5 matches within 1/255.
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "texgraph/coordinate_rebase.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

enum class OffsetIn { MeshUvs, TextureMatrix };

Technique checkerTechnique(Wrap wrap, double matrixOffset) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Procedural,
                     .procedural = {.kind = ProceduralKind::Checker, .size = 256, .cells = 32},
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = false};
    stage.sampler = SamplerDesc::bilinear(wrap);
    stage.mode = EnvMode::Replace;
    stage.textureMatrix[3] =
        glm::vec4(static_cast<float>(matrixOffset), static_cast<float>(matrixOffset), 0, 1);
    return {.name = "offset checker", .stages = {stage}};
}

// A quarter of the texture across a 256-pixel square: each texel covers 4 x 4 pixels.
Image renderAt(Engine& engine, Wrap wrap, OffsetIn where, double offset, bool rebase) {
    const float start = where == OffsetIn::MeshUvs ? static_cast<float>(offset) : 0.0f;
    MeshData square = makePlane(1.0f, {start + 0.25f, start + 0.25f}, {start + 0.5f, start + 0.5f});
    Technique technique = checkerTechnique(wrap, where == OffsetIn::TextureMatrix ? offset : 0.0);
    if (rebase) {
        RebasedDraw rebased = rebaseCoordinates(technique, square);
        technique = std::move(rebased.technique);
        square = std::move(rebased.mesh);
    }
    return renderTechniqueMesh(engine, technique, Form::MultiTexture, IntermediatePrecision::Rgba32F, square,
                               glm::mat4(1.0f), Camera::orthographicOverSquare(), 256, 256);
}

TEST_F(GpuTest, LargeCoordinatesRenderAsSmallOnesOnceRebased) {
    for (const Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat})
        for (const OffsetIn where : {OffsetIn::MeshUvs, OffsetIn::TextureMatrix}) {
            const Image atZero = renderAt(engine(), wrap, where, 0.0, false);
            const Image atOne = renderAt(engine(), wrap, where, 1.0, false);
            for (const double offset : {0.0, 1.0, 256.0, 4096.0, 1e5}) {
                const Image& expected = std::fmod(offset, 2.0) == 0.0 ? atZero : atOne;
                const std::string name = std::string(wrap == Wrap::Repeat ? "REPEAT" : "MIRRORED_REPEAT") +
                                         (where == OffsetIn::MeshUvs ? " uv" : " matrix") + " offset " +
                                         std::to_string(static_cast<long>(offset));
                double errors[2] = {0.0, 0.0};
                for (const bool rebase : {false, true}) {
                    const Image image = renderAt(engine(), wrap, where, offset, rebase);
                    EXPECT_EQ(countNonFinite(image), 0u) << name;
                    errors[rebase] = compareImages(image, expected, {}).max * 255.0;
                }
                std::cout << name << ": max error " << errors[0] << "/255 plain, " << errors[1]
                          << "/255 rebased\n";
                EXPECT_LE(errors[1], 1.0) << name << ", rebased";
                if (offset >= 1e5) EXPECT_GT(errors[0], 20.0) << name << ": the test must see the loss";
            }
        }
}

// Rebasing leaves alone what a shift would change: a clamped stage keeps its coordinates exactly (its
// matrix takes the whole shift back), and a bump map that clamps keeps UV0 in place.
TEST(CoordinateRebase, OnlyWrappingCoordinatesMove) {
    const MeshData square = makePlane(1.0f, {1e5f, 3.0f}, {1e5f + 1.0f, 4.0f});
    Technique clamped = checkerTechnique(Wrap::ClampToEdge, 0.0);
    const RebasedDraw moved = rebaseCoordinates(clamped, square);
    EXPECT_EQ(moved.rebase.uvShift[0], glm::dvec2(1e5, 4.0));
    EXPECT_EQ(moved.rebase.translationDropped[0], glm::dvec2(0.0));
    for (std::size_t i = 0; i < square.vertices.size(); ++i) {
        const glm::dvec4 before = glm::dmat4(clamped.stages[0].textureMatrix) *
                                  glm::dvec4(glm::dvec2(square.vertices[i].uv0), 0, 1);
        const glm::dvec4 after = glm::dmat4(moved.technique.stages[0].textureMatrix) *
                                 glm::dvec4(glm::dvec2(moved.mesh.vertices[i].uv0), 0, 1);
        EXPECT_EQ(before, after) << "vertex " << i;
    }
    Technique bumped = checkerTechnique(Wrap::Repeat, 0.0);
    bumped.bump.variant = BumpVariant::CentralDifference;
    bumped.bump.sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
    const RebasedDraw kept = rebaseCoordinates(bumped, square);
    EXPECT_EQ(kept.rebase.uvShift[0], glm::dvec2(0.0));
    EXPECT_FALSE(kept.rebase.changesAnything()) << "the stage's coordinates stay with the mesh's";
    EXPECT_FALSE(kept.rebase.notes.empty()) << "and the plan says why";
    const MeshData near = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    EXPECT_FALSE(rebaseCoordinates(checkerTechnique(Wrap::Repeat, 0.0), near).rebase.changesAnything());
}

} // namespace
} // namespace texgraph::testing
