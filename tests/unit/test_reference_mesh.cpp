// The CPU rasterizer and mesh reference: coverage, culling and the shared-edge rule on triangles of known
// extent, perspective-correct weights against a ray cast written out here, a triangle crossing the eye
// plane, the reliability mask on silhouettes, seams and intersections, depth order, the alpha test and
// blending in draw order, and the quad reference built on it.
#include "reference/reference_sampling.hpp"
#include "reference/reference_technique.hpp"
#include "texgraph/error.hpp"
#include "texgraph/reference_mesh.hpp"
#include "texgraph/reference_quad.hpp"
#include "texgraph/texture_source_images.hpp"

#include <cmath>
#include <functional>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace texgraph {
namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

Vertex vertexAt(glm::vec3 position, glm::vec4 color = glm::vec4(1.0f)) {
    Vertex vertex;
    vertex.position = position;
    vertex.color = color;
    return vertex;
}

// NDC of a pixel centre, as RenderTarget's flipped viewport maps it.
dvec2 ndcOf(const MeshView& view, double x, double y) {
    return {(x + 0.5) / view.width * 2.0 - 1.0, 1.0 - (y + 0.5) / view.height * 2.0};
}

MeshView squareView(std::uint32_t size) {
    return quadMeshView({.size = size});
}

template <typename T>
T interpolate(const MeshData& mesh, const RasterFragment& fragment, const dvec3& weights, T Vertex::*member) {
    T result(0.0f);
    for (int k = 0; k < 3; ++k)
        result += static_cast<float>(weights[k]) *
                  mesh.vertices[mesh.indices[3 * fragment.triangle + static_cast<std::size_t>(k)]].*member;
    return result;
}

dvec3 positionAt(const MeshData& mesh, const RasterFragment& fragment, const dvec3& weights) {
    dvec3 result(0.0);
    for (int k = 0; k < 3; ++k)
        result +=
            weights[k] *
            dvec3(mesh.vertices[mesh.indices[3 * fragment.triangle + static_cast<std::size_t>(k)]].position);
    return result;
}

// ---- Coverage ------------------------------------------------------------------------------------------

// The lower-left half of the square: NDC x + y < 0, which at 16 pixels is x < y; the centres x == y lie on
// the hypotenuse, a boundary edge, so they are unreliable and (inside to the left: not a top-left edge)
// uncovered.
TEST(ReferenceRaster, AKnownTriangleCoversTheCentresBelowItsDiagonal) {
    MeshData mesh;
    mesh.vertices = {vertexAt({-1, -1, 0}), vertexAt({1, -1, 0}), vertexAt({-1, 1, 0})};
    mesh.indices = {0, 1, 2};
    const MeshView view = squareView(16);
    const auto coverage = rasterizeReference(mesh, view);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const auto fragments = coverage.at(x, y);
            ASSERT_EQ(fragments.size(), x < y ? 1u : 0u) << x << "," << y;
            EXPECT_EQ(coverage.isReliable(x, y), x != y) << x << "," << y;
            if (fragments.empty()) continue;
            const auto& fragment = fragments[0];
            EXPECT_NEAR(fragment.barycentric.x + fragment.barycentric.y + fragment.barycentric.z, 1.0, 1e-12);
            const dvec3 position = positionAt(mesh, fragment, fragment.barycentric);
            const dvec2 ndc = ndcOf(view, x, y);
            EXPECT_NEAR(position.x, ndc.x, 1e-12);
            EXPECT_NEAR(position.y, ndc.y, 1e-12);
            // The eye is 5 above the plane, near 1, far 10: depth (5 - 1) / (10 - 1).
            EXPECT_NEAR(fragment.depth, 4.0 / 9.0, 1e-6);
        }
    EXPECT_EQ(coverage.unreliableCount(), 16u);
}

TEST(ReferenceRaster, ClockwiseTrianglesAreCulled) {
    MeshData mesh;
    mesh.vertices = {vertexAt({-1, -1, 0}), vertexAt({1, -1, 0}), vertexAt({-1, 1, 0})};
    mesh.indices = {0, 2, 1};
    const auto coverage = rasterizeReference(mesh, squareView(16));
    EXPECT_TRUE(coverage.fragments.empty());
    EXPECT_EQ(coverage.unreliableCount(), 0u);
    // Seen from behind, the plane's counter-clockwise triangles turn clockwise.
    MeshView behind = squareView(16);
    behind.model = glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(0, 1, 0));
    EXPECT_TRUE(rasterizeReference(makePlane(1.0f, {0, 0}, {1, 1}), behind).fragments.empty());
}

// The quad's diagonal passes through pixel centres (x + y = 15 at 16 pixels): exactly one of its two
// triangles takes each, and they are reliable because the triangles share the diagonal's vertices. With
// the vertices duplicated (a seam) the same centres become unreliable.
TEST(ReferenceRaster, ASharedEdgeIsCoveredOnceAndASeamIsUnreliable) {
    const MeshData plane = makePlane(1.0f, {0, 0}, {1, 1});
    const auto coverage = rasterizeReference(plane, squareView(16));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            EXPECT_EQ(coverage.at(x, y).size(), 1u) << x << "," << y;
    EXPECT_EQ(coverage.unreliableCount(), 0u);

    MeshData seamed;
    for (std::uint32_t index : plane.indices) {
        seamed.vertices.push_back(plane.vertices[index]);
        seamed.indices.push_back(static_cast<std::uint32_t>(seamed.indices.size()));
    }
    const auto seam = rasterizeReference(seamed, squareView(16));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            EXPECT_EQ(seam.at(x, y).size(), 1u) << x << "," << y;
            EXPECT_EQ(seam.isReliable(x, y), x + y != 15) << x << "," << y;
        }
}

// ---- Perspective ---------------------------------------------------------------------------------------

struct Ray {
    dvec3 origin, direction; // direction's component along the view axis is 1, so t is the eye depth
};

// The ray through a pixel centre of a look-at camera, written from the pinhole model.
Ray rayThrough(const Camera& camera, const MeshView& view, int x, int y) {
    const dvec2 ndc = ndcOf(view, x, y);
    const double tanHalf = std::tan(glm::radians(static_cast<double>(camera.fovYDegrees)) / 2.0);
    const double aspect = static_cast<double>(view.width) / view.height;
    const dvec3 forward = glm::normalize(dvec3(camera.target) - dvec3(camera.eye));
    const dvec3 right = glm::normalize(glm::cross(forward, dvec3(camera.up)));
    const dvec3 up = glm::cross(right, forward);
    return {dvec3(camera.eye), forward + right * (ndc.x * tanHalf * aspect) + up * (ndc.y * tanHalf)};
}

double perspectiveDepth(const Camera& camera, double eyeDepth) {
    const double n = camera.nearPlane, f = camera.farPlane;
    return f / (f - n) * (1.0 - n / eyeDepth);
}

// A plane tilted by 50 degrees under a perspective camera on a non-square target: the interpolated texture
// coordinate at every covered centre, and at its right and lower neighbours on the same triangle, is the
// one of the point the ray hits.
TEST(ReferenceRaster, PerspectiveCorrectWeightsFollowTheRay) {
    const MeshData plane = makePlane(1.0f, {0, 0}, {1, 1});
    const glm::dmat3 rotation(glm::rotate(glm::dmat4(1.0), glm::radians(50.0), dvec3(1, 0, 0)));
    MeshView view{
        .model = glm::mat4(glm::dmat4(rotation)),
        .camera = {.eye = {0.3f, 0.0f, 2.2f}, .target = {0, 0, 0}, .up = {0, 1, 0}, .fovYDegrees = 60},
        .width = 32,
        .height = 24};
    const dvec3 normal = rotation * dvec3(0, 0, 1);
    auto uvOfRay = [&](int x, int y, double* eyeDepth) {
        const Ray ray = rayThrough(view.camera, view, x, y);
        const double t = -glm::dot(normal, ray.origin) / glm::dot(normal, ray.direction);
        if (eyeDepth) *eyeDepth = t;
        const dvec3 object = glm::transpose(rotation) * (ray.origin + t * ray.direction);
        return dvec2((object.x + 1.0) / 2.0, (1.0 - object.y) / 2.0); // makePlane's uv0
    };
    const auto coverage = rasterizeReference(plane, view);
    int covered = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x) {
            double eyeDepth = 0.0;
            const dvec2 expected = uvOfRay(x, y, &eyeDepth);
            const bool inside = expected.x > 0 && expected.x < 1 && expected.y > 0 && expected.y < 1;
            const auto fragments = coverage.at(x, y);
            if (!coverage.isReliable(x, y)) continue;
            ASSERT_EQ(fragments.size(), inside ? 1u : 0u) << x << "," << y;
            if (!inside) continue;
            ++covered;
            const auto& fragment = fragments[0];
            const glm::vec2 uv = interpolate(plane, fragment, fragment.barycentric, &Vertex::uv0);
            EXPECT_NEAR(uv.x, expected.x, 1e-5) << x << "," << y;
            EXPECT_NEAR(uv.y, expected.y, 1e-5) << x << "," << y;
            EXPECT_NEAR(fragment.depth, perspectiveDepth(view.camera, eyeDepth), 1e-6);
            const glm::vec2 right = interpolate(plane, fragment, fragment.barycentricRight, &Vertex::uv0);
            const glm::vec2 below = interpolate(plane, fragment, fragment.barycentricBelow, &Vertex::uv0);
            EXPECT_NEAR(right.x, uvOfRay(x + 1, y, nullptr).x, 1e-5);
            EXPECT_NEAR(below.y, uvOfRay(x, y + 1, nullptr).y, 1e-5);
        }
    EXPECT_GT(covered, 150);
}

// A ground triangle that reaches behind the camera (one vertex has w < 0) and beyond the far plane: the
// homogeneous rasterizer covers exactly the centres whose rays hit it between the near and far planes.
TEST(ReferenceRaster, ATriangleThroughTheEyePlaneNeedsNoClipping) {
    MeshData ground;
    ground.vertices = {vertexAt({-300, -100, 0}), vertexAt({300, -100, 0}), vertexAt({0, 400, 0})};
    ground.indices = {0, 1, 2};
    const MeshView view{
        .camera = {.eye = {0, 0, 1}, .target = {0.4f, 10, 0.6f}, .farPlane = 20}, .width = 24, .height = 24};
    const auto coverage = rasterizeReference(ground, view);
    int covered = 0, clipped = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            const Ray ray = rayThrough(view.camera, view, x, y);
            const double t = ray.direction.z < 0 ? -ray.origin.z / ray.direction.z : -1.0;
            const dvec3 hit = ray.origin + t * ray.direction;
            // Inside the triangle: the ray's forward component is 1, so t is the eye depth.
            const bool hitsPlane = t > view.camera.nearPlane && t < view.camera.farPlane;
            const bool inside = hit.y > -100 && hit.y < 400 - 500.0 / 300.0 * std::abs(hit.x);
            if (!coverage.isReliable(x, y)) continue;
            ASSERT_EQ(coverage.at(x, y).size(), hitsPlane && inside ? 1u : 0u) << x << "," << y;
            clipped += t > view.camera.farPlane;
            if (!(hitsPlane && inside)) continue;
            ++covered;
            const auto& fragment = coverage.at(x, y)[0];
            const dvec3 position = positionAt(ground, fragment, fragment.barycentric);
            EXPECT_NEAR(position.x, hit.x, 1e-5 * t);
            EXPECT_NEAR(position.y, hit.y, 1e-5 * t);
        }
    EXPECT_GT(covered, 100);
    EXPECT_GT(clipped, 10); // the horizon lies beyond the far plane: the test sees the far clip
}

// ---- The mask ------------------------------------------------------------------------------------------

// The sphere's silhouette is a polygon inscribed in its outline: a centre whose ray misses the sphere is
// never covered, one whose ray passes well inside is; the unreliable centres are few.
TEST(ReferenceRaster, ASphereCoversItsOutlineAndFewCentresAreUnreliable) {
    const MeshData sphere = makeUvSphere(1.0f, 32, 16);
    const MeshView view{
        .camera = {.eye = {0, -4, 1.5f}, .target = {0, 0, 0}, .fovYDegrees = 40}, .width = 48, .height = 48};
    const auto coverage = rasterizeReference(sphere, view);
    int covered = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const Ray ray = rayThrough(view.camera, view, x, y);
            const dvec3 d = glm::normalize(ray.direction);
            // Distance of the ray from the centre.
            const double miss = glm::length(glm::cross(d, -ray.origin));
            const std::size_t fragments = coverage.at(x, y).size();
            if (miss > 1.0) EXPECT_EQ(fragments, 0u) << x << "," << y;
            if (miss < 0.95) EXPECT_EQ(fragments, 1u) << x << "," << y;
            covered += fragments > 0;
        }
    EXPECT_GT(covered, 400);
    EXPECT_GT(coverage.unreliableCount(), 0u);
    EXPECT_LT(coverage.unreliableCount(), 20u);
}

MeshData twoPlanes(float zA, const std::function<float(float)>& zOfB, glm::vec4 colorA, glm::vec4 colorB) {
    MeshData mesh;
    for (const auto& [color, z] :
         {std::pair{colorA, std::function<float(float)>([&](float) { return zA; })}, std::pair{colorB, zOfB}})
        for (glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            mesh.vertices.push_back(vertexAt({corner, z(corner.x)}, color));
    mesh.indices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
    return mesh;
}

const glm::vec4 kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1};

Technique vertexColors() {
    Technique technique;
    technique.primary = PrimaryColor::VertexColor;
    return technique;
}

// Plane B rises through plane A along x = 1/16, the centre of column 8: A shows to its left, B to its right,
// and only column 8, where the depth order changes, is unreliable.
TEST(ReferenceRaster, TheLineWhereTwoSurfacesIntersectIsUnreliable) {
    const MeshData mesh = twoPlanes(
        0.0f, [](float x) { return 0.5f * (x - 1.0f / 16.0f); }, kRed, kGreen);
    const MeshView view = squareView(16);
    const auto reference = referenceTechniqueMesh(vertexColors(), mesh, view);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            EXPECT_EQ(reference.isReliable(x, y), x != 8) << x << "," << y;
            if (x == 8) continue;
            EXPECT_EQ(reference.image.at(x, y, 0), x < 8 ? 1.0f : 0.0f) << x << "," << y;
            EXPECT_EQ(reference.image.at(x, y, 1), x < 8 ? 0.0f : 1.0f) << x << "," << y;
        }
}

// ---- Fragment operations in draw order -----------------------------------------------------------------

TEST(ReferenceMesh, TheNearerSurfaceWinsWhateverTheDrawOrder) {
    for (float zB : {-0.5f, 0.5f}) {
        const MeshData mesh = twoPlanes(
            0.0f, [&](float) { return zB; }, kRed, kGreen);
        const auto reference = referenceTechniqueMesh(vertexColors(), mesh, squareView(8));
        EXPECT_EQ(reference.image.at(3, 3, 1), zB > 0 ? 1.0f : 0.0f);
        EXPECT_EQ(reference.unreliableCount(), 0u);
        EXPECT_EQ(reference.coveredCount(), 64u);
    }
}

// The nearer plane is drawn first with an alpha that fails the test: it writes no depth, so the farther
// plane drawn after it shows.
TEST(ReferenceMesh, AnAlphaTestedFragmentLetsWhatIsBehindShow) {
    const MeshData mesh = twoPlanes(
        0.5f, [](float) { return 0.0f; }, {1, 0, 0, 0.25f}, kGreen);
    Technique technique = vertexColors();
    technique.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
    const auto reference = referenceTechniqueMesh(technique, mesh, squareView(8));
    EXPECT_EQ(reference.image.at(4, 4, 0), 0.0f);
    EXPECT_EQ(reference.image.at(4, 4, 1), 1.0f);
}

// A translucent plane blends over what the target holds when it is drawn: the farther opaque plane when
// that comes first, the clear colour when the depth test then rejects the farther one.
TEST(ReferenceMesh, BlendingFollowsTheDrawOrder) {
    Technique technique = vertexColors();
    technique.blending = {
        .enable = true, .source = BlendFactor::SrcAlpha, .destination = BlendFactor::OneMinusSrcAlpha};
    const glm::vec4 halfRed{1, 0, 0, 0.5f};
    const ReferenceOptions options{.clearColor = {0, 0, 1, 1}};
    // Drawn first: the far green plane (z = 0), then the near half red one (z = 0.5).
    MeshData farFirst = twoPlanes(
        0.0f, [](float) { return 0.5f; }, kGreen, halfRed);
    auto reference = referenceTechniqueMesh(technique, farFirst, squareView(8), options);
    EXPECT_DOUBLE_EQ(reference.image.at(2, 3, 0), 0.5);
    EXPECT_DOUBLE_EQ(reference.image.at(2, 3, 1), 0.5);
    EXPECT_DOUBLE_EQ(reference.image.at(2, 3, 2), 0.0);
    MeshData nearFirst = twoPlanes(
        0.5f, [](float) { return 0.0f; }, halfRed, kGreen);
    reference = referenceTechniqueMesh(technique, nearFirst, squareView(8), options);
    EXPECT_DOUBLE_EQ(reference.image.at(2, 3, 0), 0.5);
    EXPECT_DOUBLE_EQ(reference.image.at(2, 3, 1), 0.0);
    EXPECT_DOUBLE_EQ(reference.image.at(2, 3, 2), 0.5);
}

TEST(ReferenceMesh, UncoveredPixelsKeepTheClearColour) {
    MeshData mesh;
    mesh.vertices = {vertexAt({-1, -1, 0}), vertexAt({1, -1, 0}), vertexAt({-1, 1, 0})};
    mesh.indices = {0, 1, 2};
    const auto reference =
        referenceTechniqueMesh(vertexColors(), mesh, squareView(8), {.clearColor = {0.25, 0.5, 0.75, 0.125}});
    EXPECT_FALSE(reference.isCovered(6, 1));
    EXPECT_EQ(reference.image.at(6, 1, 0), 0.25f);
    EXPECT_EQ(reference.image.at(6, 1, 3), 0.125f);
    EXPECT_TRUE(reference.isCovered(1, 6));
    EXPECT_EQ(reference.image.at(1, 6, 0), 1.0f);
}

TEST(ReferenceRaster, MalformedMeshesThrow) {
    MeshData mesh = makePlane(1.0f, {0, 0}, {1, 1});
    mesh.indices.push_back(0);
    EXPECT_THROW(rasterizeReference(mesh, squareView(4)), Error);
    mesh.indices = {0, 1, 7};
    EXPECT_THROW(rasterizeReference(mesh, squareView(4)), Error);
    EXPECT_THROW(rasterizeReference(makePlane(1.0f, {0, 0}, {1, 1}), MeshView{.width = 0}), Error);
}

// ---- The quad reference on top of it -------------------------------------------------------------------

Technique checkerOnUv0() {
    Technique technique;
    Stage stage;
    stage.texture.procedural = {.kind = ProceduralKind::Checker,
                                .size = 8,
                                .cells = 4,
                                .colorA = {0.9f, 0.2f, 0.1f, 1},
                                .colorB = {0.1f, 0.3f, 0.8f, 1}};
    stage.texture.colorSpace = ColorSpace::Linear;
    stage.texture.mipmaps = false;
    stage.sampler = SamplerDesc::nearest(Wrap::Repeat);
    stage.mode = EnvMode::Replace;
    technique.stages = {stage};
    return technique;
}

// Pixel (x, y) shows the texel at quadPixelUv, also for texture coordinates beyond [0, 1].
TEST(ReferenceQuad, EveryPixelShowsTheTexelAtItsUv) {
    const Technique technique = checkerOnUv0();
    const QuadView quad{.uvMin = {-0.5f, 0.25f}, .uvMax = {1.5f, 1.75f}, .size = 24};
    const Image image = referenceTechniqueQuad(technique, quad);
    const Image texture = loadTextureSourceImage(technique.stages[0].texture, {});
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            const dvec2 uv = quadPixelUv(quad, x, y);
            const auto texel = sampleReference(texture, technique.stages[0].sampler, uv.x, uv.y);
            for (int c = 0; c < 4; ++c)
                EXPECT_EQ(image.at(x, y, c), static_cast<float>(texel[static_cast<std::size_t>(c)]))
                    << x << "," << y << " channel " << c;
        }
    const auto mesh =
        referenceTechniqueMesh(technique, makePlane(1.0f, quad.uvMin, quad.uvMax), quadMeshView(quad));
    EXPECT_EQ(mesh.unreliableCount(), 0u);
    EXPECT_EQ(mesh.coveredCount(), 24u * 24u);
}

// Per-pixel lighting evaluates the light at the quad's point under the pixel (X, Y, 0), normal +z, seen from
// the camera at (0, 0, 5); per-vertex lighting lights the corners and interpolates them over makePlane's
// triangles 0 1 2 (the lower-right half, corner weights cx >= cy) and 0 2 3.
TEST(ReferenceQuad, LightingPerPixelAndPerVertex) {
    Technique technique;
    technique.material = {.diffuse = {0.8f, 0.6f, 0.4f, 1}, .specular = {0.5f, 0.5f, 0.5f}, .shininess = 8};
    const QuadView quad{.size = 16};
    const DirectionalLight light;
    auto litAt = [&](double px, double py) {
        return referenceLitColor(technique.material, light, {0, 0, 5}, {px, py, 0}, {0, 0, 1});
    };
    technique.primary = PrimaryColor::LightingPerPixel;
    const Image perPixel = referenceTechniqueQuad(technique, quad);
    technique.primary = PrimaryColor::LightingPerVertex;
    const Image perVertex = referenceTechniqueQuad(technique, quad);
    const dvec4 c0 = litAt(-1, -1), c1 = litAt(1, -1), c2 = litAt(1, 1), c3 = litAt(-1, 1);
    double largestDifference = 0.0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const double px = (x + 0.5) / 8.0 - 1.0, py = 1.0 - (y + 0.5) / 8.0;
            const double cx = (px + 1.0) / 2.0, cy = (py + 1.0) / 2.0; // corner weights along x and y
            const dvec4 gouraud =
                cx >= cy ? c0 + cx * (c1 - c0) + cy * (c2 - c1) : c0 + cx * (c2 - c3) + cy * (c3 - c0);
            const dvec4 phong = litAt(px, py);
            for (int c = 0; c < 4; ++c) {
                EXPECT_NEAR(perPixel.at(x, y, c), phong[c], 1e-6) << x << "," << y;
                EXPECT_NEAR(perVertex.at(x, y, c), gouraud[c], 1e-6) << x << "," << y;
                largestDifference = std::max(largestDifference, std::abs(phong[c] - gouraud[c]));
            }
        }
    EXPECT_GT(largestDifference, 0.01); // the light makes the two differ, so the test tells them apart
}

// ---- Lighting and blending formulas --------------------------------------------------------------------

TEST(ReferenceLighting, BlinnPhongWrittenOut) {
    const Material material{
        .diffuse = {0.5f, 0.25f, 1.0f, 0.75f}, .specular = {0.25f, 0.5f, 0.125f}, .shininess = 4};
    const DirectionalLight light{
        .towardsLight = {0, 0, 2}, .color = {1, 1, 1}, .ambient = {0.25f, 0.25f, 0.25f}};
    // Light, normal and eye all along +z: lambert 1 and highlight 1; the normal's length does not matter.
    const dvec4 lit = referenceLitColor(material, light, {0, 0, 10}, {0, 0, 0}, {0, 0, 3});
    EXPECT_NEAR(lit.r, 0.5 * 1.25 + 0.25, 1e-12);
    EXPECT_NEAR(lit.g, 0.25 * 1.25 + 0.5, 1e-12);
    EXPECT_NEAR(lit.b, 1.0, 1e-12); // 1.25 + 0.125, clamped
    EXPECT_NEAR(lit.a, 0.75, 1e-12);
    // A normal turned just away from the light: ambient only, and no highlight although the halfway vector
    // of the light and the eye (along +x) lies close to the normal.
    const dvec4 dark = referenceLitColor(material, light, {10, 0, 0}, {0, 0, 0}, {1, 0, -0.1});
    EXPECT_NEAR(dark.r, 0.5 * 0.25, 1e-12);
    EXPECT_NEAR(dark.g, 0.25 * 0.25, 1e-12);
    // At 60 degrees from the light: lambert 1/2; the eye on the normal: halfway at 30 degrees, cos^4.
    const dvec3 normal{std::sqrt(3.0) / 2.0, 0.0, 0.5};
    const dvec4 oblique = referenceLitColor(material, light, normal * 10.0, {0, 0, 0}, normal);
    const double highlight = std::pow(std::cos(glm::radians(30.0)), 4.0);
    EXPECT_NEAR(oblique.r, 0.5 * (0.25 + 0.5) + 0.25 * highlight, 1e-12);
}

TEST(ReferenceBlend, FactorsWrittenOut) {
    const dvec4 source{0.5, 0.25, 1.0, 0.25}, destination{0.0, 1.0, 0.5, 0.5};
    const dvec4 over =
        referenceBlend({.enable = true}, source, destination); // SRC_ALPHA, ONE_MINUS_SRC_ALPHA
    EXPECT_DOUBLE_EQ(over.r, 0.5 * 0.25);
    EXPECT_DOUBLE_EQ(over.g, 0.25 * 0.25 + 0.75);
    EXPECT_DOUBLE_EQ(over.a, 0.25 * 0.25 + 0.5 * 0.75);
    const dvec4 modulate =
        referenceBlend({.enable = true, .source = BlendFactor::DstColor, .destination = BlendFactor::Zero},
                       source, destination);
    EXPECT_DOUBLE_EQ(modulate.b, 0.5);
    EXPECT_DOUBLE_EQ(modulate.g, 0.25);
    const dvec4 add = referenceBlend(
        {.enable = true, .source = BlendFactor::One, .destination = BlendFactor::One}, source, destination);
    EXPECT_DOUBLE_EQ(add.g, 1.25); // unclamped, as a float target stores it
}

TEST(ReferenceCompare, DepthAndAlphaShareTheComparison) {
    EXPECT_TRUE(referenceCompare(CompareFunction::Less, 0.25, 0.5));
    EXPECT_FALSE(referenceCompare(CompareFunction::Less, 0.5, 0.5));
    EXPECT_TRUE(referenceCompare(CompareFunction::LessOrEqual, 0.5, 0.5));
    EXPECT_TRUE(referenceCompare(CompareFunction::GreaterOrEqual, 0.5, 0.5));
    EXPECT_FALSE(referenceCompare(CompareFunction::Never, 0.5, 0.5));
    EXPECT_TRUE(referenceCompare(CompareFunction::NotEqual, 0.25, 0.5));
}

TEST(ReferenceMesh, BumpMappingIsAnErrorNotASilentlyFlatReference) {
    Technique bumped{.name = "bumped", .primary = PrimaryColor::LightingPerPixel};
    Stage stage;
    stage.mode = EnvMode::Modulate;
    bumped.stages = {stage};
    bumped.bump.variant = BumpVariant::Precomputed;
    bumped.bump.height.procedural = {.kind = ProceduralKind::SineBumps, .size = 16, .cells = 2};
    const MeshView view{.camera = Camera::orthographicOverSquare(), .width = 8, .height = 8};
    const MeshData plane = makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f));
    try {
        referenceTechniqueMesh(bumped, plane, view);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("reference_bump.hpp"), std::string::npos) << e.what();
    }
    bumped.bump.variant = BumpVariant::None;
    EXPECT_NO_THROW(referenceTechniqueMesh(bumped, plane, view));
}

} // namespace
} // namespace texgraph
