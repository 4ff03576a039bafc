// The torus generator: counts, uv range and seams, normals against the analytic tube, tangent frames and
// counter-clockwise winding seen from outside.
#include "texgraph/error.hpp"
#include "texgraph/mesh.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

constexpr float kMajor = 1.5f, kMinor = 0.5f;
constexpr int kAround = 24, kTube = 12;

// The vertex at (segment, ring) of makeTorus's grid.
const Vertex& at(const MeshData& mesh, int segment, int ring) {
    return mesh.vertices[static_cast<std::size_t>(ring * (kAround + 1) + segment)];
}

void expectNear(glm::vec3 actual, glm::vec3 expected, const char* what) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f) << what;
    EXPECT_NEAR(actual.y, expected.y, 1e-5f) << what;
    EXPECT_NEAR(actual.z, expected.z, 1e-5f) << what;
}

TEST(Torus, VertexAndIndexCounts) {
    const MeshData mesh = makeTorus(kMajor, kMinor, kAround, kTube);
    EXPECT_EQ(mesh.vertices.size(), static_cast<std::size_t>((kAround + 1) * (kTube + 1)));
    EXPECT_EQ(mesh.indices.size(), static_cast<std::size_t>(6 * kAround * kTube));
    for (auto index : mesh.indices)
        ASSERT_LT(index, mesh.vertices.size());
}

TEST(Torus, UvSpansTheUnitSquareWithDuplicatedSeams) {
    const MeshData mesh = makeTorus(kMajor, kMinor, kAround, kTube);
    for (const auto& vertex : mesh.vertices) {
        EXPECT_GE(vertex.uv0.x, 0.0f);
        EXPECT_LE(vertex.uv0.x, 1.0f);
        EXPECT_GE(vertex.uv0.y, 0.0f);
        EXPECT_LE(vertex.uv0.y, 1.0f);
        EXPECT_EQ(vertex.uv0, vertex.uv1);
    }
    EXPECT_EQ(at(mesh, 0, 0).uv0, glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(at(mesh, kAround, kTube).uv0, glm::vec2(1.0f, 1.0f));
    for (int ring = 0; ring <= kTube; ++ring) // the u seam: same point, u = 0 and u = 1
        expectNear(at(mesh, 0, ring).position, at(mesh, kAround, ring).position, "u seam");
    for (int segment = 0; segment <= kAround; ++segment) // the v seam
        expectNear(at(mesh, segment, 0).position, at(mesh, segment, kTube).position, "v seam");
}

TEST(Torus, NormalsAreUnitAndPerpendicularToTheTube) {
    const MeshData mesh = makeTorus(kMajor, kMinor, kAround, kTube);
    for (const auto& vertex : mesh.vertices) {
        EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-5f);
        // The tube's centre circle point nearest the vertex; the normal points from it to the vertex.
        const glm::vec3 radial = glm::normalize(glm::vec3(vertex.position.x, vertex.position.y, 0.0f));
        const glm::vec3 centre = kMajor * radial;
        EXPECT_NEAR(glm::length(vertex.position - centre), kMinor, 1e-5f);
        expectNear(vertex.normal, (vertex.position - centre) / kMinor, "normal along centre -> vertex");
        // Perpendicular to the centre circle's direction there (the tube's axis).
        EXPECT_NEAR(glm::dot(vertex.normal, glm::vec3(-radial.y, radial.x, 0.0f)), 0.0f, 1e-5f);
    }
}

TEST(Torus, AnalyticPoints) {
    const MeshData mesh = makeTorus(kMajor, kMinor, kAround, kTube);
    // v = 0: the top of the tube; v = 1/4: the outside; v = 1/2: the bottom; v = 3/4: the inside.
    expectNear(at(mesh, 0, 0).position, {kMajor, 0.0f, kMinor}, "top at u = 0");
    expectNear(at(mesh, 0, 0).normal, {0.0f, 0.0f, 1.0f}, "top normal");
    expectNear(at(mesh, 0, kTube / 4).position, {kMajor + kMinor, 0.0f, 0.0f}, "outside at u = 0");
    expectNear(at(mesh, 0, kTube / 4).normal, {1.0f, 0.0f, 0.0f}, "outside normal");
    expectNear(at(mesh, kAround / 4, kTube / 2).position, {0.0f, kMajor, -kMinor}, "bottom at u = 1/4");
    expectNear(at(mesh, kAround / 4, kTube / 2).normal, {0.0f, 0.0f, -1.0f}, "bottom normal");
    expectNear(at(mesh, kAround / 4, 3 * kTube / 4).position, {0.0f, kMajor - kMinor, 0.0f}, "inside");
    expectNear(at(mesh, kAround / 4, 3 * kTube / 4).normal, {0.0f, -1.0f, 0.0f}, "inside normal");
}

TEST(Torus, TangentFrameFollowsUAndV) {
    const MeshData mesh = makeTorus(kMajor, kMinor, kAround, kTube);
    for (int ring = 0; ring < kTube; ++ring)
        for (int segment = 0; segment < kAround; ++segment) {
            const Vertex& vertex = at(mesh, segment, ring);
            const glm::vec3 tangent(vertex.tangent);
            EXPECT_NEAR(glm::length(tangent), 1.0f, 1e-5f);
            EXPECT_NEAR(glm::dot(tangent, vertex.normal), 0.0f, 1e-5f);
            EXPECT_GT(glm::dot(tangent, at(mesh, segment + 1, ring).position - vertex.position), 0.0f)
                << "+u";
            const glm::vec3 bitangent = vertex.tangent.w * glm::cross(vertex.normal, tangent);
            EXPECT_GT(glm::dot(bitangent, at(mesh, segment, ring + 1).position - vertex.position), 0.0f)
                << "bitangent along +v at " << segment << ", " << ring;
        }
}

TEST(Torus, TrianglesTurnCounterClockwiseSeenFromOutside) {
    const MeshData mesh = makeTorus(kMajor, kMinor, kAround, kTube);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const Vertex &a = mesh.vertices[mesh.indices[i]], &b = mesh.vertices[mesh.indices[i + 1]],
                     &c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        ASSERT_GT(glm::length(face), 0.0f) << "degenerate triangle " << i / 3;
        EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << i / 3;
    }
}

TEST(Torus, RejectsDegenerateArguments) {
    EXPECT_THROW(makeTorus(1.0f, 1.0f, 24, 12), Error); // no hole
    EXPECT_THROW(makeTorus(1.0f, 0.0f, 24, 12), Error);
    EXPECT_THROW(makeTorus(1.0f, 0.3f, 2, 12), Error);
    EXPECT_THROW(makeTorus(1.0f, 0.3f, 24, 2), Error);
}

} // namespace
} // namespace texgraph
