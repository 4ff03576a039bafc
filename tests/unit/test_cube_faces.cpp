// The cube-face table and the seamless cube-sampling reference: face selection round trips, the face
// matrices put each box point on the pixel its face coordinate names, and filtering is continuous across
// every edge.
#include "reference/reference_cube_sampling.hpp"
#include "texgraph/cube_faces.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

TEST(CubeFaces, EveryFaceCoordinateSelectsItsFaceAndComesBack) {
    for (int face = 0; face < 6; ++face)
        for (double s : {0.01, 0.3, 0.5, 0.77, 0.99})
            for (double t : {0.02, 0.4, 0.5, 0.81, 0.98}) {
                const auto found = cubeFaceCoordinate(cubeFacePoint(face, s, t) * 3.5);
                EXPECT_EQ(found.face, face) << s << " " << t;
                EXPECT_NEAR(found.s, s, 1e-12);
                EXPECT_NEAR(found.t, t, 1e-12);
            }
}

TEST(CubeFaces, FacesAreTheVulkanTable) {
    // +X: sc = -rz, tc = -ry; +Y: sc = +rx, tc = +rz (the specification's table, spot-checked).
    auto c = cubeFaceCoordinate({1.0, 0.5, 0.25});
    EXPECT_EQ(c.face, 0);
    EXPECT_DOUBLE_EQ(c.s, (-0.25 + 1.0) / 2.0);
    EXPECT_DOUBLE_EQ(c.t, (-0.5 + 1.0) / 2.0);
    c = cubeFaceCoordinate({0.5, 2.0, -1.0});
    EXPECT_EQ(c.face, 2);
    EXPECT_DOUBLE_EQ(c.s, (0.25 + 1.0) / 2.0);
    EXPECT_DOUBLE_EQ(c.t, (-0.5 + 1.0) / 2.0);
    EXPECT_EQ(cubeFaceCoordinate({0.0, 0.0, -2.0}).face, 5);
    EXPECT_EQ(cubeFaceCoordinate({0.0, -1.0, 0.5}).face, 3);
}

TEST(CubeFaces, FaceMatricesPutEachBoxPointOnItsPixel) {
    // The render target flips the viewport, so NDC y = +1 is row 0: pixel row t grows as NDC y falls.
    const glm::vec3 center(0.5f, -2.0f, 1.0f);
    for (int face = 0; face < 6; ++face) {
        const glm::mat4 viewProjection = cubeFaceProjection() * cubeFaceView(face, center);
        for (double s : {0.1, 0.5, 0.9})
            for (double t : {0.2, 0.5, 0.7}) {
                const glm::vec4 world(glm::vec3(cubeFacePoint(face, s, t)) + center, 1.0f);
                const glm::vec4 clip = viewProjection * world;
                ASSERT_GT(clip.w, 0.0f);
                EXPECT_NEAR(clip.x / clip.w, 2.0 * s - 1.0, 1e-5) << face;
                EXPECT_NEAR(clip.y / clip.w, 1.0 - 2.0 * t, 1e-5) << face;
                EXPECT_NEAR(clip.z / clip.w, 0.5, 1e-6);
            }
    }
}

TEST(CubeFaces, CaptureBoxFacesCarryTheirFaceCoordinates) {
    const MeshData box = makeCubeCaptureBox();
    ASSERT_EQ(box.vertices.size(), 24u);
    ASSERT_EQ(box.indices.size(), 36u);
    for (std::size_t v = 0; v < box.vertices.size(); ++v) {
        const auto& vertex = box.vertices[v];
        const int face = static_cast<int>(v / 4);
        const glm::dvec3 expected = cubeFacePoint(face, vertex.uv0.x, vertex.uv0.y);
        EXPECT_NEAR(glm::distance(glm::dvec3(vertex.position), expected), 0.0, 1e-6);
        EXPECT_NEAR(glm::dot(glm::dvec3(vertex.normal), expected), -1.0, 1e-6); // inward
    }
}

// Six faces whose texels hold their centre's direction (normalized), so every value is a smooth function of
// direction and a seam would show as a jump.
std::array<Image, 6> directionCube(int size) {
    std::array<Image, 6> faces;
    for (int face = 0; face < 6; ++face) {
        faces[static_cast<std::size_t>(face)] = Image(size, size, 4, ColorSpace::Linear, Precision::F32);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const glm::dvec3 d = glm::normalize(cubeFacePoint(face, (i + 0.5) / size, (j + 0.5) / size));
                for (int c = 0; c < 3; ++c)
                    faces[static_cast<std::size_t>(face)].at(i, j, c) = static_cast<float>(d[c]);
                faces[static_cast<std::size_t>(face)].at(i, j, 3) = 1.0f;
            }
    }
    return faces;
}

TEST(ReferenceCubeSampling, NearestReadsTheTexelTheDirectionPoints) {
    const auto faces = directionCube(8);
    const glm::dvec3 direction = glm::normalize(cubeFacePoint(4, (5 + 0.3) / 8.0, (2 + 0.6) / 8.0));
    const auto value = sampleReferenceCube(faces, Filter::Nearest, direction);
    const glm::dvec3 centre = glm::normalize(cubeFacePoint(4, 5.5 / 8.0, 2.5 / 8.0));
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(value[static_cast<std::size_t>(c)], centre[c], 1e-6);
}

TEST(ReferenceCubeSampling, TexelsAcrossAnEdgeComeFromTheAdjacentFace) {
    const auto faces = directionCube(8);
    // Beyond every edge of every face, the folded texel is the adjacent face's edge texel: its direction is
    // within one texel's angle of the unfolded position's direction.
    for (int face = 0; face < 6; ++face)
        for (long long k = 0; k < 8; ++k)
            for (auto [i, j] :
                 {std::pair{-1LL, k}, std::pair{8LL, k}, std::pair{k, -1LL}, std::pair{k, 8LL}}) {
                const auto value = cubeTexel(faces, face, i, j);
                const glm::dvec3 unfolded = glm::normalize(cubeFacePoint(
                    face, (static_cast<double>(i) + 0.5) / 8.0, (static_cast<double>(j) + 0.5) / 8.0));
                const glm::dvec3 got(value[0], value[1], value[2]);
                EXPECT_LT(std::acos(std::min(1.0, glm::dot(got, unfolded))), 0.25)
                    << face << " " << i << " " << j;
                EXPECT_NE(cubeFaceCoordinate(got).face, face);
            }
}

TEST(ReferenceCubeSampling, BilinearIsContinuousAcrossEveryEdgeAndCorner) {
    const auto faces = directionCube(16);
    // Walk along great circles that cross edges and corners; neighbouring samples a small angle apart must
    // give neighbouring values (a seam would jump by a texel's worth of direction or more).
    const glm::dvec3 starts[] = {{1, 0.2, 0.1}, {0.3, 1, -0.2}, {1, 1, 1}, {-1, 1, -1}, {0.1, -1, 1}};
    for (const auto& start : starts) {
        const glm::dvec3 axis = glm::normalize(glm::cross(start, glm::dvec3(0.3, -0.5, 0.8)));
        glm::dvec3 previous(0.0);
        for (int step = 0; step <= 2000; ++step) {
            const double angle = step * (2.0 * 3.14159265358979 / 2000.0);
            const glm::dvec3 d = glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) *
                                            glm::dvec4(glm::normalize(start), 0.0));
            const auto value = sampleReferenceCube(faces, Filter::Linear, d);
            const glm::dvec3 current(value[0], value[1], value[2]);
            if (step > 0) EXPECT_LT(glm::distance(current, previous), 0.02) << step;
            previous = current;
        }
    }
}

} // namespace
} // namespace texgraph
