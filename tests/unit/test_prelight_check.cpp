// When pre-lighting is less appealing (the lecture's question), answered for a scene: a tiled colour texture
// or one shared between surfaces is reported with the reason; a technique of another shape is refused.
#include "texgraph/prelight.hpp"
#include "texgraph/technique_json.hpp"

#include <gtest/gtest.h>

namespace texgraph {
namespace {

Technique lightMapped() {
    return readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / "light_map_uv1.json");
}

TEST(PrelightCheck, AColourTextureUsedOnceIsAppealing) {
    const MeshData wall = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    const MeshData* surfaces[] = {&wall};
    const auto check = checkPrelighting(lightMapped(), surfaces, 4096);
    EXPECT_EQ(check.verdict, PrelightCheck::Verdict::Appealing) << check.reason;
    EXPECT_TRUE(check.reason.empty());
    EXPECT_EQ(check.sizeToKeepDetail, 256u); // the bricks' own size
}

TEST(PrelightCheck, ATiledColourTextureIsLessAppealingAndSaysHowMuchLarger) {
    const MeshData wall = makePlane(1.0f, {0.0f, 0.0f}, {4.0f, 2.0f});
    const MeshData* surfaces[] = {&wall};
    const auto check = checkPrelighting(lightMapped(), surfaces, 4096);
    EXPECT_EQ(check.verdict, PrelightCheck::Verdict::LessAppealing);
    EXPECT_NEAR(check.colorRepeats.x, 4.0, 1e-6);
    EXPECT_NEAR(check.colorRepeats.y, 2.0, 1e-6);
    EXPECT_EQ(check.sizeToKeepDetail, 1024u);
    EXPECT_NE(check.reason.find("repeats 4.00 x 2.00"), std::string::npos) << check.reason;
}

// In a light-map atlas a surface has only part of the UV1 square: the pre-lit texture must be larger by the
// inverse of that part's side to keep the colour's texels, in the direction where it is most squeezed.
TEST(PrelightCheck, ASurfaceInPartOfAnAtlasNeedsALargerTexture) {
    MeshData wall = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    for (auto& vertex : wall.vertices)
        vertex.uv1 = glm::vec2(0.5f, 0.75f) + vertex.uv1 * glm::vec2(0.25f, 0.125f); // 1/4 wide, 1/8 tall
    const MeshData* surfaces[] = {&wall};
    const auto check = checkPrelighting(lightMapped(), surfaces, 4096);
    EXPECT_EQ(check.verdict, PrelightCheck::Verdict::Appealing) << "the colour is still used once";
    EXPECT_EQ(check.sizeToKeepDetail, 2048u) << "256 texels over 1/8 of the square";
    const auto refused = checkPrelighting(lightMapped(), surfaces, 1024);
    EXPECT_EQ(refused.verdict, PrelightCheck::Verdict::Refused) << refused.reason;
}

TEST(PrelightCheck, ASharedColourTextureNeedsACopyPerSurface) {
    const MeshData a = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f}), b = a, c = a;
    const MeshData* surfaces[] = {&a, &b, &c};
    const auto check = checkPrelighting(lightMapped(), surfaces, 4096);
    EXPECT_EQ(check.verdict, PrelightCheck::Verdict::LessAppealing);
    EXPECT_NE(check.reason.find("3 surfaces share the colour texture"), std::string::npos) << check.reason;
}

TEST(PrelightCheck, RefusedWhenTheDetailNeedsMoreThanTheDeviceHasOrTheShapeIsWrong) {
    const MeshData huge = makePlane(1.0f, {0.0f, 0.0f}, {100.0f, 100.0f});
    const MeshData* surfaces[] = {&huge};
    auto check = checkPrelighting(lightMapped(), surfaces, 16384);
    EXPECT_EQ(check.verdict, PrelightCheck::Verdict::Refused);
    EXPECT_NE(check.reason.find("exceeds the device's 16384"), std::string::npos) << check.reason;

    Technique lit = lightMapped();
    lit.primary = PrimaryColor::LightingPerPixel;
    check = checkPrelighting(lit, surfaces, 16384);
    EXPECT_EQ(check.verdict, PrelightCheck::Verdict::Refused);
    EXPECT_NE(check.reason.find("lit primary colour"), std::string::npos) << check.reason;
}

} // namespace
} // namespace texgraph
