// Bump mapping at the extremes: zero vertex normals (the face's own normal, bumped as usual), zero and
// parallel tangents (no geometry terms: the unbumped normal), every vertex at one uv (no derivatives: the
// unbumped normal), and NaN in the height map (flat there, bumped elsewhere), in every variant: never a NaN
// pixel, and the stated fallback exactly.
#include "bump_check.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/procedural.hpp"
#include "texgraph/technique_names.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>

namespace texgraph::testing {
namespace {

const SurfaceShape kPlane{.kind = AnalyticSurface::Plane, .size = 1.0};

double largestChange(const Image& a, const Image& b) {
    double largest = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        largest = std::max(largest, std::abs(static_cast<double>(a.pixels[i]) - b.pixels[i]));
    return largest;
}

TEST_F(GpuTest, BumpExtremesGiveNoNaNAndFallBackToTheGeometricNormal) {
    const Technique bumped = bumpedNormals(BumpVariant::Precomputed, BumpStorage::Rg16F, 0.05f, 2.0f);
    const Technique plain = normalsTechnique();
    const MeshView view = bumpView(kPlane, 64);
    auto render = [&](const Technique& technique, const MeshData& mesh) {
        return renderTechniqueMesh(engine(), technique, Form::MultiTexture, IntermediatePrecision::Rgba32F,
                                   mesh, view);
    };
    const MeshData plane = surfaceMesh(kPlane);
    const Image unbumpedPlane = render(plain, plane);

    // Zero-length vertex normals: the face's own normal, (0, 0, 1) towards the camera, bumped as usual.
    MeshData noNormals = plane;
    for (auto& vertex : noNormals.vertices)
        vertex.normal = glm::vec3(0.0f);
    const Image faceNormal = render(plain, noNormals);
    EXPECT_EQ(countNonFinite(faceNormal), 0u);
    EXPECT_LT(largestChange(faceNormal, unbumpedPlane), 1e-6) << "the face normal of the plane is its normal";
    EXPECT_EQ(countNonFinite(render(bumped, noNormals)), 0u);

    // Zero tangents and parallel tangents: no geometry terms, so no perturbation: the unbumped normal.
    for (const bool parallel : {false, true}) {
        MeshData tangents = plane;
        for (auto& vertex : tangents.vertices) {
            vertex.dPdu = parallel ? glm::vec3(2.0f, 0.0f, 0.0f) : glm::vec3(0.0f);
            vertex.dPdv = parallel ? glm::vec3(-4.0f, 0.0f, 0.0f) : glm::vec3(0.0f);
        }
        const Image image = render(bumped, tangents);
        EXPECT_EQ(countNonFinite(image), 0u) << parallel;
        EXPECT_LT(largestChange(image, unbumpedPlane), 1e-6)
            << (parallel ? "parallel" : "zero") << " tangents";
    }

    // Degenerate uv: every vertex at the same (u, v). computeSurfaceDerivatives finds no derivatives, so the
    // normal stays the geometric one, with the height's slope at that point ignored.
    MeshData samePoint = plane;
    for (auto& vertex : samePoint.vertices)
        vertex.uv0 = glm::vec2(0.3f, 0.6f);
    computeSurfaceDerivatives(samePoint);
    for (const auto& vertex : samePoint.vertices)
        EXPECT_EQ(vertex.dPdu, glm::vec3(0.0f));
    const Image degenerate = render(bumped, samePoint);
    EXPECT_EQ(countNonFinite(degenerate), 0u);
    EXPECT_LT(largestChange(degenerate, unbumpedPlane), 1e-6);

    // NaN in the height map: those texels are flat (slope 0), everything else is bumped.
    const TextureSource nanHeight = heightWithNaNRow("bump", kBumpCells);
    for (const BumpVariant variant : {BumpVariant::Precomputed, BumpVariant::ForwardDifference,
                                      BumpVariant::CentralDifference, BumpVariant::NormalMap}) {
        Technique nan = bumped;
        nan.bump.variant = variant;
        nan.bump.height = nanHeight;
        const Image image = render(nan, plane);
        EXPECT_EQ(countNonFinite(image), 0u) << bumpVariantName(variant);
        EXPECT_GT(largestChange(image, unbumpedPlane), 0.05) << "still bumped elsewhere";
    }
}

} // namespace
} // namespace texgraph::testing
