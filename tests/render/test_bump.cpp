// Bump mapping against the analytic normal of the bumped surface: B = scale x SINE_BUMPS on a plane, a
// sphere and a torus whose Ou and Ov are known in closed form, every variant and height precision, the
// SURFACE_NORMAL render compared with the displaced surface's exact normal in degrees. Also: the lecture's
// sign, the forms agreeing on a lit bumped surface, and a height too large for the small-B assumption. The
// other extremes (zero normals and tangents, degenerate uv, a NaN height) are in tests/extremes/.
#include "bump_check.hpp"
#include "gpu_test.hpp"
#include "image_compare.hpp"
#include "mesh_render.hpp"
#include "technique_check.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/displacement.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/reference_bump.hpp"
#include "texgraph/technique_names.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <map>

namespace texgraph::testing {
namespace {

constexpr int kCells = kBumpCells;

struct Measured {
    NormalError error;
    Image image;
};

MeshView viewOf(const SurfaceShape& shape, std::uint32_t size) {
    return bumpView(shape, size);
}

Measured measure(Engine& engine, const SurfaceShape& shape, const Technique& technique,
                 Form form = Form::MultiTexture, std::uint32_t size = 128) {
    const MeshData mesh = surfaceMesh(shape);
    const MeshView view = viewOf(shape, size);
    Measured result;
    result.image = renderTechniqueMesh(engine, technique, form, IntermediatePrecision::Rgba32F, mesh, view);
    const double scale = technique.bump.scale;
    result.error = compareNormals(result.image, mesh, view, [&](double u, double v) {
        return displacedNormal(
            shape, [&](double s, double t) { return scale * sineBumpsHeight(kCells, s, t); }, u, v);
    });
    return result;
}

void save(const Image& image, const std::string& name) {
    saveForViewing(image, "bump", name);
}

const SurfaceShape kPlane{.kind = AnalyticSurface::Plane, .size = 1.0};
const SurfaceShape kSphere{.kind = AnalyticSurface::Sphere, .size = 1.0, .segments = 96};
const SurfaceShape kTorus{.kind = AnalyticSurface::Torus, .size = 1.0, .minor = 0.4, .segments = 96};

// On the plane (|Ou| = |Ov| = 2) the lecture's formula is exact, so what remains is how each variant gets
// the slopes: the bilinear reconstruction of the map and its storage precision.
TEST_F(GpuTest, BumpVariantsMatchTheAnalyticNormalOnAPlane) {
    std::map<std::pair<BumpVariant, BumpStorage>, double> rms;
    auto at = [&](BumpVariant variant, BumpStorage storage) { return rms[{variant, storage}]; };
    for (const BumpVariant variant : {BumpVariant::Precomputed, BumpVariant::ForwardDifference,
                                      BumpVariant::CentralDifference, BumpVariant::NormalMap})
        for (const BumpStorage storage : {BumpStorage::Rg8, BumpStorage::Rg16F, BumpStorage::Rg32F}) {
            const std::string label =
                std::string(bumpVariantName(variant)) + "-" + std::string(bumpStorageName(storage));
            const auto result = measure(engine(), kPlane, bumpedNormals(variant, storage, 0.05f, 2.0f));
            save(result.image, "plane-" + label);
            std::cout << "plane " << label << ": max " << result.error.maxDegrees << " deg, mean "
                      << result.error.meanDegrees << ", rms " << result.error.rmsDegrees << " over "
                      << result.error.compared << " pixels\n";
            EXPECT_EQ(result.error.nonFinite, 0u) << label;
            EXPECT_GT(result.error.compared, 16000u) << label;
            rms[{variant, storage}] = result.error.rmsDegrees;
            EXPECT_LT(result.error.maxDegrees, 3.0) << label;
        }
    // The slopes are up to 0.63 (17 degrees of tilt): every float variant is within a fraction of a degree.
    for (const BumpVariant variant :
         {BumpVariant::Precomputed, BumpVariant::CentralDifference, BumpVariant::NormalMap})
        EXPECT_LT(at(variant, BumpStorage::Rg32F), 0.25) << bumpVariantName(variant);
    // The 8-bit staircase. An 8-bit height (R8, 1/255 of the height range) makes slopes in steps of
    // scale x 256 / 255: central differences are ten times further off than at R16F, the forward ones,
    // already biased by half a texel, almost twice. The RG8 SNORM normal map is three times off. The
    // precomputed map spends its 8 bits on the slopes themselves (scaled to their largest magnitude), so
    // its steps (1/127 of 0.63) stay below the bilinear error: visible, but small.
    EXPECT_GT(at(BumpVariant::CentralDifference, BumpStorage::Rg8),
              5.0 * at(BumpVariant::CentralDifference, BumpStorage::Rg16F));
    EXPECT_GT(at(BumpVariant::ForwardDifference, BumpStorage::Rg8),
              1.5 * at(BumpVariant::ForwardDifference, BumpStorage::Rg16F));
    EXPECT_GT(at(BumpVariant::NormalMap, BumpStorage::Rg8),
              2.0 * at(BumpVariant::NormalMap, BumpStorage::Rg16F));
    EXPECT_GT(at(BumpVariant::Precomputed, BumpStorage::Rg8),
              1.1 * at(BumpVariant::Precomputed, BumpStorage::Rg16F));
    // A forward difference is the slope half a texel away: worse than the central one.
    EXPECT_GT(at(BumpVariant::ForwardDifference, BumpStorage::Rg32F),
              2.0 * at(BumpVariant::CentralDifference, BumpStorage::Rg32F));
}

// Unbumped, the shading normal is the interpolated vertex normal: the same as the CPU mesh reference.
TEST_F(GpuTest, SurfaceNormalPrimaryMatchesTheMeshReference) {
    const Technique plain = normalsTechnique();
    const MeshData mesh = surfaceMesh(kSphere);
    const MeshView view = viewOf(kSphere, 96);
    const MeshReference reference = referenceTechniqueMesh(plain, mesh, view);
    for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
        const Image image =
            renderTechniqueMesh(engine(), plain, form, IntermediatePrecision::Rgba32F, mesh, view);
        double largest = 0.0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (reference.isReliable(x, y))
                    for (int c = 0; c < 4; ++c)
                        largest = std::max(largest, std::abs(static_cast<double>(image.at(x, y, c)) -
                                                             reference.image.at(x, y, c)));
        EXPECT_LT(largest, 1e-4) << formName(form);
    }
}

// On curved surfaces the map's slopes meet Ou and Ov that vary: the precomputed map stays close to the
// displaced surface; the normal map, made for one uv length, tilts where the surface stretches otherwise.
TEST_F(GpuTest, BumpOnASphereAndATorusAgainstTheDisplacedSurface) {
    for (const SurfaceShape& shape : {kSphere, kTorus}) {
        const std::string name(analyticSurfaceName(shape.kind));
        const auto precomputed = measure(
            engine(), shape, bumpedNormals(BumpVariant::Precomputed, BumpStorage::Rg16F, 0.01f, 1.0f));
        const auto normalMap =
            measure(engine(), shape, bumpedNormals(BumpVariant::NormalMap, BumpStorage::Rg16F, 0.01f, 4.0f));
        save(precomputed.image, name + "-precomputed");
        save(normalMap.image, name + "-normal-map");
        std::cout << name << " precomputed: max " << precomputed.error.maxDegrees << " rms "
                  << precomputed.error.rmsDegrees << " deg; normal map (uv length 4): max "
                  << normalMap.error.maxDegrees << " rms " << normalMap.error.rmsDegrees << " deg over "
                  << precomputed.error.compared << " pixels\n";
        EXPECT_EQ(precomputed.error.nonFinite + normalMap.error.nonFinite, 0u);
        EXPECT_GT(precomputed.error.compared, 2000u);
        EXPECT_LT(precomputed.error.rmsDegrees, 1.0) << name;
        EXPECT_GT(normalMap.error.rmsDegrees, precomputed.error.rmsDegrees) << name;
    }
}

// The lecture writes N' = N - Bu (N x Ov) + Bv (N x Ou); differentiating O + B N gives the opposite sign
// (O'u x O'v = N + Bu (N x Ov) - Bv (N x Ou)). With the lecture's sign a bump would light as a dent: the
// normal of -B, which the test tells apart.
TEST_F(GpuTest, BumpsLightAsBumpsNotDents) {
    const auto result =
        measure(engine(), kPlane, bumpedNormals(BumpVariant::Precomputed, BumpStorage::Rg32F, 0.05f, 2.0f));
    const MeshData mesh = surfaceMesh(kPlane);
    const NormalError dent = compareNormals(result.image, mesh, viewOf(kPlane, 128), [&](double u, double v) {
        return displacedNormal(
            kPlane, [&](double s, double t) { return -0.05 * sineBumpsHeight(kCells, s, t); }, u, v);
    });
    std::cout << "against the bump: rms " << result.error.rmsDegrees << " deg; against the dent: rms "
              << dent.rmsDegrees << " deg\n";
    EXPECT_LT(result.error.rmsDegrees, 0.25);
    EXPECT_GT(dent.rmsDegrees, 10.0);
}

// A lit bumped surface in both forms: the multi-pass form evaluates the same shading normal in its pass.
TEST_F(GpuTest, LitBumpedSurfaceIsTheSameInBothForms) {
    Technique lit = bumpedNormals(BumpVariant::CentralDifference, BumpStorage::Rg16F, 0.02f, 1.0f);
    lit.primary = PrimaryColor::LightingPerPixel;
    lit.material = {.diffuse = {0.8f, 0.7f, 0.6f, 1.0f}, .specular = {0.5f, 0.5f, 0.5f}, .shininess = 24.0f};
    Stage bricks;
    bricks.texture.procedural = {.kind = ProceduralKind::Bricks, .size = 128, .cells = 8};
    bricks.mode = EnvMode::Modulate;
    lit.stages = {bricks};
    const MeshData mesh = surfaceMesh(kTorus);
    const MeshView view = viewOf(kTorus, 128);
    const Image fused =
        renderTechniqueMesh(engine(), lit, Form::MultiTexture, IntermediatePrecision::Rgba32F, mesh, view);
    const Image passes =
        renderTechniqueMesh(engine(), lit, Form::MultiPass, IntermediatePrecision::Rgba32F, mesh, view);
    save(fused, "torus-lit");
    double largest = 0.0;
    for (std::size_t i = 0; i < fused.pixels.size(); ++i)
        largest = std::max(largest, std::abs(static_cast<double>(fused.pixels[i]) - passes.pixels[i]));
    std::cout << "lit bumped torus, multipass vs multitexture: max " << largest * 255.0 << "/255\n";
    EXPECT_LT(largest * 255.0, 0.01);
    const Technique flat = [&] {
        Technique t = lit;
        t.bump.variant = BumpVariant::None;
        return t;
    }();
    const Image unbumped =
        renderTechniqueMesh(engine(), flat, Form::MultiTexture, IntermediatePrecision::Rgba32F, mesh, view);
    double changed = 0.0;
    for (std::size_t i = 0; i < fused.pixels.size(); ++i)
        changed = std::max(changed, std::abs(static_cast<double>(fused.pixels[i]) - unbumped.pixels[i]));
    EXPECT_GT(changed * 255.0, 20.0) << "the bumps change the lighting";
}

// Displacement's CPU form draws like any mesh: the displaced torus, lit and textured, in both forms against
// the CPU mesh reference of the same mesh (bilinear without mips, which the reference models per pixel).
TEST_F(GpuTest, DisplacedTorusMatchesTheMeshReferenceInBothForms) {
    const MeshData displaced = displaceMesh(
        surfaceMesh({.kind = AnalyticSurface::Torus, .size = 1.0, .minor = 0.4, .segments = 48}),
        [](double u, double v) { return sineBumpsHeight(kCells, u, v); }, {.level = 4, .scale = 0.08f});
    Technique lit{.name = "displaced", .primary = PrimaryColor::LightingPerPixel};
    lit.material = {.diffuse = {0.8f, 0.7f, 0.6f, 1.0f}, .specular = {0.4f, 0.4f, 0.4f}, .shininess = 24.0f};
    Stage bricks;
    bricks.texture.procedural = {.kind = ProceduralKind::Bricks, .size = 128, .cells = 8};
    bricks.texture.mipmaps = false;
    bricks.sampler = SamplerDesc::bilinear(Wrap::Repeat);
    bricks.mode = EnvMode::Modulate;
    lit.stages = {bricks};
    const MeshView view = viewOf(kTorus, 128);
    const MeshReference reference = referenceTechniqueMesh(lit, displaced, view);
    for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
        const Image image =
            renderTechniqueMesh(engine(), lit, form, IntermediatePrecision::Rgba32F, displaced, view);
        save(image, std::string("torus-displaced-") + std::string(formName(form)));
        double largest = 0.0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (reference.isReliable(x, y))
                    for (int c = 0; c < 3; ++c)
                        largest = std::max(largest, std::abs(static_cast<double>(image.at(x, y, c)) -
                                                             reference.image.at(x, y, c)));
        std::cout << "displaced torus " << formName(form) << ": max " << largest * 255.0 << "/255 over "
                  << reference.reliableCoveredCount() << " covered pixels\n";
        EXPECT_GT(reference.reliableCoveredCount(), 3000u);
        EXPECT_LT(largest * 255.0, 2.6) << "the bilinear bound of the mesh tests";
    }
}

// The small-B assumption: bump mapping drops B times the normal's own change, which on a sphere of radius 1
// is B itself. The error against the displaced surface grows with the height; at heights of a tenth of the
// radius it is degrees, and no height makes a NaN.
TEST_F(GpuTest, BumpBreaksDownForLargeHeightsAndSaysByHowMuch) {
    double previous = 0.0;
    for (const float scale : {0.002f, 0.02f, 0.2f, 2.0f}) {
        const auto result = measure(engine(), kSphere,
                                    bumpedNormals(BumpVariant::Precomputed, BumpStorage::Rg32F, scale, 1.0f));
        std::cout << "sphere, height scale " << scale << ": rms " << result.error.rmsDegrees << " deg, max "
                  << result.error.maxDegrees << "\n";
        EXPECT_EQ(result.error.nonFinite, 0u);
        EXPECT_GT(result.error.rmsDegrees, previous) << scale;
        previous = result.error.rmsDegrees;
    }
    EXPECT_GT(previous, 10.0) << "at twice the radius the approximation is gone";
}

} // namespace
} // namespace texgraph::testing
