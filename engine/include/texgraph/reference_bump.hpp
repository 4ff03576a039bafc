// The double-precision reference for bump mapping: the engine's plane, UV sphere and torus in closed form
// (the same parameterization as makePlane, makeUvSphere and makeTorus), the exact normal of such a surface
// displaced along its normal by a height, and the comparison of a SURFACE_NORMAL render with it in degrees.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/reference_raster.hpp"

#include <cstddef>
#include <functional>
#include <glm/glm.hpp>
#include <string_view>

namespace texgraph {

enum class AnalyticSurface { Plane, Sphere, Torus };

struct SurfaceShape {
    AnalyticSurface kind = AnalyticSurface::Plane;
    double size = 1.0;  // the plane's half side, the sphere's radius, the torus's major radius
    double minor = 0.0; // the torus's tube radius
    int segments = 64;  // the mesh's subdivisions (the torus's tube gets half)
};

std::string_view analyticSurfaceName(AnalyticSurface kind); // "plane", "sphere", "torus"

glm::dvec3 surfacePoint(const SurfaceShape& shape, double u, double v);
glm::dvec3 surfaceNormal(const SurfaceShape& shape, double u, double v); // unit, outward
MeshData surfaceMesh(const SurfaceShape& shape);                         // with analytic dPdu and dPdv

// The unit normal, on the outward side, of O(u, v) + height(u, v) n(u, v): the displaced surface itself,
// from central differences in double precision (step 1e-6), without bump mapping's small-B approximation.
glm::dvec3 displacedNormal(const SurfaceShape& shape, const std::function<double(double, double)>& height,
                           double u, double v);

// How far a displaced mesh (displaceMesh of surfaceMesh(shape)) lies from the exact displaced surface
// O(u, v) + scaledHeight(u, v) n(u, v): at its vertices (which should lie on it) and at the centroids of its
// triangles (flat triangles against the curved surface at the centroid's uv).
struct GeometricError {
    double vertexMax = 0.0;
    double centroidMax = 0.0, centroidRms = 0.0;
    std::size_t triangles = 0;
};
GeometricError displacedSurfaceError(const MeshData& displaced, const SurfaceShape& shape,
                                     const std::function<double(double, double)>& scaledHeight);

// How far the surface in a SURFACE_POSITION render (world position per pixel, float target) lies from the
// exact displaced surface O(u, v) + scaledHeight(u, v) n(u, v): at every pixel that both the render and
// `proxy` cover reliably, the distance to the nearest exact point, searched from the uv of `proxy` (a
// mesh near the displaced surface) at that pixel. Measures the tessellated surface the GPU drew, in the
// model's units: the render's world positions are taken back through view.model (colours are clamped to
// [0, 1], so a model matrix that puts the mesh inside the unit cube keeps them).
struct SurfaceDistance {
    double max = 0.0, mean = 0.0, rms = 0.0;
    std::size_t compared = 0;
    std::size_t nonFinite = 0;
};
// The same picture as `view` with the model scaled and moved so that the cube [-halfExtent, halfExtent]^3
// of model space lands in the unit cube, where a SURFACE_POSITION render keeps its positions unclamped.
MeshView unitCubeView(const MeshView& view, float halfExtent);

SurfaceDistance renderedSurfaceDistance(const Image& rendered, const MeshData& proxy, const MeshView& view,
                                        const SurfaceShape& shape,
                                        const std::function<double(double, double)>& scaledHeight);

struct NormalError {
    double maxDegrees = 0.0, meanDegrees = 0.0, rmsDegrees = 0.0;
    std::size_t compared = 0;
    std::size_t nonFinite = 0; // rendered pixels with a NaN or infinite value (there should be none)
};

// Compares `rendered`, a SURFACE_NORMAL render (0.5 n + 0.5, linear float) of `mesh` seen by `view`, with
// `expected(u, v)` at every reliable pixel that the mesh covers (u, v: the nearest fragment's interpolated
// uv0), as the angle between the decoded normal and the expected one.
NormalError compareNormals(const Image& rendered, const MeshData& mesh, const MeshView& view,
                           const std::function<glm::dvec3(double u, double v)>& expected);

} // namespace texgraph
