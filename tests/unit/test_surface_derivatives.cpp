// computeSurfaceDerivatives: the per-vertex Ou and Ov bump mapping needs, and the tangent frame with its
// handedness, for meshes that come without them: against the closed forms of the engine's own sphere and
// plane, mirrored uv included, and degenerate triangles left out.
#include "texgraph/error.hpp"
#include "texgraph/mesh.hpp"

#include <gtest/gtest.h>

namespace texgraph {
namespace {

TEST(SurfaceDerivatives, SphereDerivativesMatchTheClosedFormAwayFromThePoles) {
    const MeshData analytic = makeUvSphere(1.0f, 64, 32);
    MeshData generated = analytic;
    for (auto& vertex : generated.vertices) {
        vertex.dPdu = vertex.dPdv = glm::vec3(0.0f);
        vertex.tangent = glm::vec4(0.0f);
    }
    computeSurfaceDerivatives(generated, false);
    std::size_t compared = 0;
    for (std::size_t v = 0; v < analytic.vertices.size(); ++v) {
        const Vertex& want = analytic.vertices[v];
        const Vertex& got = generated.vertices[v];
        const float latitude = std::abs(want.position.z);
        if (latitude > 0.7f) continue; // towards the poles the rings above and below differ ever more
        // Averages of the triangles around a vertex: within a few percent of the derivative there.
        EXPECT_NEAR(glm::length(got.dPdu), glm::length(want.dPdu), 0.05f * glm::length(want.dPdu)) << v;
        EXPECT_NEAR(glm::length(got.dPdv), glm::length(want.dPdv), 0.05f * glm::length(want.dPdv)) << v;
        EXPECT_GT(glm::dot(glm::normalize(got.dPdu), glm::normalize(want.dPdu)), 0.998f) << v;
        EXPECT_GT(glm::dot(glm::normalize(got.dPdv), glm::normalize(want.dPdv)), 0.998f) << v;
        EXPECT_GT(glm::dot(glm::vec3(got.tangent), glm::vec3(want.tangent)), 0.998f) << v;
        EXPECT_EQ(got.tangent.w, want.tangent.w) << v;
        ++compared;
    }
    EXPECT_GT(compared, 900u);
}

TEST(SurfaceDerivatives, MirroredUvFlipsTheHandedness) {
    MeshData plane = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    MeshData mirrored = makePlane(1.0f, {1.0f, 0.0f}, {0.0f, 1.0f}); // u runs right to left
    computeSurfaceDerivatives(plane, false);
    computeSurfaceDerivatives(mirrored, false);
    for (std::size_t v = 0; v < plane.vertices.size(); ++v) {
        EXPECT_NEAR(plane.vertices[v].dPdu.x, 2.0f, 1e-5f);
        EXPECT_NEAR(plane.vertices[v].dPdv.y, -2.0f, 1e-5f);
        EXPECT_NEAR(mirrored.vertices[v].dPdu.x, -2.0f, 1e-5f);
        EXPECT_EQ(plane.vertices[v].tangent.w, -1.0f) << "+v is -y = -(n x t)";
        EXPECT_EQ(mirrored.vertices[v].tangent.w, 1.0f) << "the tangent turned round, v did not";
    }
}

TEST(SurfaceDerivatives, TrianglesWithoutUvAreaContributeNothing) {
    MeshData plane = makePlane(1.0f, {0.0f, 0.0f}, {1.0f, 1.0f});
    const glm::vec4 tangent = plane.vertices[0].tangent;
    for (auto& vertex : plane.vertices)
        vertex.uv0 = glm::vec2(0.25f, 0.5f);
    computeSurfaceDerivatives(plane, false);
    for (const auto& vertex : plane.vertices) {
        EXPECT_EQ(vertex.dPdu, glm::vec3(0.0f));
        EXPECT_EQ(vertex.dPdv, glm::vec3(0.0f));
        EXPECT_EQ(vertex.tangent, tangent) << "no derivatives: the tangent is kept";
    }
    MeshData bad = plane;
    bad.indices.push_back(99);
    bad.indices.push_back(0);
    bad.indices.push_back(1);
    EXPECT_THROW(computeSurfaceDerivatives(bad), Error);
}

} // namespace
} // namespace texgraph
