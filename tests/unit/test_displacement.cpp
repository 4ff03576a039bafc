// displaceMesh, the CPU form of displacement mapping: its vertices on the exact displaced surface, its
// flat triangles converging to it as the level grows, no cracks between neighbouring triangles, normals
// recomputed from the displaced surface, and no NaN from degenerate input.
#include "texgraph/bump.hpp"
#include "texgraph/displacement.hpp"
#include "texgraph/error.hpp"
#include "texgraph/reference_bump.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <map>

namespace texgraph {
namespace {

constexpr int kCells = 4;
constexpr float kScale = 0.05f;

HeightFunction sine() {
    return [](double u, double v) { return sineBumpsHeight(kCells, u, v); };
}
std::function<double(double, double)> scaledSine() {
    return [](double u, double v) { return kScale * sineBumpsHeight(kCells, u, v); };
}

// On the plane the base surface is exact, so the flat triangles converge to the displaced surface with the
// level, by about 4x per doubling (second order); coarser levels than 16 sample the 4 periods at their
// zero crossings only. On the torus the new vertices are interpolated on the
// base mesh's flat triangles: the error stops at the base mesh's own chord error, which the test measures
// on the undisplaced tessellation.
TEST(Displacement, TrianglesConvergeToTheDisplacedSurface) {
    const SurfaceShape plane{.kind = AnalyticSurface::Plane, .size = 1.0};
    double previous = 0.0;
    for (const int level : {16, 32, 64, 128}) {
        const MeshData displaced =
            displaceMesh(surfaceMesh(plane), sine(), {.level = level, .scale = kScale});
        const GeometricError error = displacedSurfaceError(displaced, plane, scaledSine());
        std::cout << "plane, level " << level << ": " << displaced.indices.size() / 3
                  << " triangles, vertex max " << error.vertexMax << ", centroid max " << error.centroidMax
                  << " rms " << error.centroidRms << "\n";
        EXPECT_LT(error.vertexMax, 1e-6);
        if (previous > 0.0) EXPECT_LT(error.centroidRms, 0.4 * previous) << "level " << level;
        previous = error.centroidRms;
    }
    const SurfaceShape torus{.kind = AnalyticSurface::Torus, .size = 1.0, .minor = 0.4, .segments = 32};
    const auto flat = [](double, double) { return 0.0; };
    const double chord = displacedSurfaceError(
                             displaceMesh(surfaceMesh(torus), flat, {.level = 8, .scale = 0.0f}), torus, flat)
                             .vertexMax;
    const MeshData displaced = displaceMesh(surfaceMesh(torus), sine(), {.level = 8, .scale = kScale});
    const GeometricError error = displacedSurfaceError(displaced, torus, scaledSine());
    std::cout << "torus, level 8: vertex max " << error.vertexMax
              << " (the base mesh's chord error: " << chord << "), centroid rms " << error.centroidRms
              << "\n";
    EXPECT_GT(chord, 0.005);
    EXPECT_LT(error.vertexMax, 1.2 * chord + 1e-4);
}

TEST(Displacement, NeighbouringTrianglesShareTheirEdgesSoThereAreNoCracks) {
    const SurfaceShape torus{.kind = AnalyticSurface::Torus, .size = 1.0, .minor = 0.4, .segments = 16};
    // The generator's seam vertices (u = 0 and 1, v = 0 and 1) differ in the last bits of their positions
    // (cos 2 pi is not quite 1 in float): make them one point, so that the base mesh itself is closed.
    MeshData base = surfaceMesh(torus);
    for (std::size_t i = 0; i < base.vertices.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (glm::length(base.vertices[i].position - base.vertices[j].position) < 1e-5f) {
                base.vertices[i].position = base.vertices[j].position;
                base.vertices[i].normal = base.vertices[j].normal;
                break;
            }
    // A height that jumps across the u seam (0 on one side, 1 on the other): each point there is moved once,
    // by the first height read, so the two sides still meet.
    const HeightFunction ramp = [](double u, double) { return u; };
    const MeshData displaced = displaceMesh(base, ramp, {.level = 5, .scale = kScale});
    // Every edge of a closed surface belongs to two triangles; an edge of one only is a crack. Positions
    // are compared bit for bit, so the uv seams, whose vertices are duplicated, count as shared too.
    std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> edges;
    auto key = [](const glm::vec3& p) { return std::array<float, 3>{p.x, p.y, p.z}; };
    for (std::size_t t = 0; t + 2 < displaced.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            auto a = key(displaced.vertices[displaced.indices[t + static_cast<std::size_t>(k)]].position);
            auto b = key(
                displaced.vertices[displaced.indices[t + static_cast<std::size_t>((k + 1) % 3)]].position);
            if (b < a) std::swap(a, b);
            ++edges[{a, b}];
        }
    std::size_t open = 0;
    for (const auto& [edge, count] : edges)
        open += count == 2 ? 0 : 1;
    EXPECT_EQ(open, 0u) << "of " << edges.size() << " edges";
}

TEST(Displacement, NormalsFollowTheDisplacedSurface) {
    const SurfaceShape plane{.kind = AnalyticSurface::Plane, .size = 1.0};
    double previous = 180.0;
    for (const int level : {32, 64, 128}) {
        const MeshData displaced =
            displaceMesh(surfaceMesh(plane), sine(), {.level = level, .scale = kScale});
        double worst = 0.0;
        for (const auto& vertex : displaced.vertices) {
            const auto& uv = vertex.uv0;
            if (uv.x < 0.02f || uv.y < 0.02f || uv.x > 0.98f || uv.y > 0.98f)
                continue; // one-sided at the border
            const glm::dvec3 want = displacedNormal(plane, scaledSine(), uv.x, uv.y);
            worst = std::max(worst, glm::degrees(std::acos(
                                        std::clamp(glm::dot(glm::dvec3(vertex.normal), want), -1.0, 1.0))));
        }
        std::cout << "plane, level " << level << ": worst normal " << worst << " degrees\n";
        EXPECT_LT(worst, previous);
        previous = worst;
    }
    EXPECT_LT(previous, 1.0);
}

TEST(Displacement, DegenerateInputGivesNoNaNAndBadLevelsAreErrors) {
    MeshData plane = makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f));
    plane.vertices[0].normal = glm::vec3(0.0f);              // a vertex without a normal stays put
    plane.vertices[2].position = plane.vertices[1].position; // a degenerate triangle
    const HeightFunction nan = [](double, double) { return std::nan(""); };
    for (const HeightFunction& height : {sine(), nan}) {
        const MeshData displaced = displaceMesh(plane, height, {.level = 3, .scale = 1.0f});
        for (const auto& vertex : displaced.vertices)
            for (int c = 0; c < 3; ++c) {
                EXPECT_TRUE(std::isfinite(vertex.position[c]));
                EXPECT_TRUE(std::isfinite(vertex.normal[c]));
            }
    }
    EXPECT_THROW(displaceMesh(plane, sine(), {.level = 0}), Error);
    EXPECT_THROW(displaceMesh(plane, sine(), {.level = 257}), Error);
    Image image(2, 2, 1, ColorSpace::Linear, Precision::F32);
    image.pixels = {0.0f, 1.0f, std::nanf(""), 1.0f};
    const HeightFunction bilinear = bilinearHeight(image, Wrap::ClampToEdge, Wrap::ClampToEdge);
    EXPECT_DOUBLE_EQ(bilinear(0.25, 0.25), 0.0);
    EXPECT_DOUBLE_EQ(bilinear(0.75, 0.25), 1.0);
    EXPECT_DOUBLE_EQ(bilinear(0.25, 0.75), 0.0) << "a NaN texel reads as 0";
    EXPECT_DOUBLE_EQ(bilinear(0.5, 0.25), 0.5);
}

} // namespace
} // namespace texgraph
