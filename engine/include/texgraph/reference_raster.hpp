// Which triangles of a mesh cover each pixel centre of a target, and where on them, in double precision, as
// the engine's Vulkan pipelines rasterize: clip = viewProjection * (model * position) with the camera's
// matrices for the target's aspect (as the renderers compute them); RenderTarget's flipped viewport, so the
// centre of pixel (x, y) of a W x H target is NDC ((x + 0.5) / W * 2 - 1, 1 - (y + 0.5) / H * 2) and row 0
// is the top; counter-clockwise front faces, the faces a CullMode culls left out (back faces by default);
// fragments clipped to depth z / w in
// [0, 1]; perspective-correct barycentrics. The rasterization is homogeneous (Olano and Greer): the
// barycentrics come from the inverse of the vertices' (x, y, w), so a triangle that crosses the eye plane
// needs no clipping.
//
// It also says which pixels a test may compare: a pixel whose centre lies within `edgeTolerance` pixels of
// a place where the image can change abruptly is marked unreliable, because the device may decide its
// coverage the other way. Those places are the edges that are not shared with exactly one drawn neighbour
// facing the same way that has the same two vertices (silhouettes, boundaries, seams where a vertex is
// duplicated to carry other attributes, the fans at a UV sphere's poles, edges of slivers thinner than the
// tolerance), the lines where two covering surfaces swap depth order (intersections, coplanar overlaps), and
// the near and far planes. Everything else is continuous across the pixel centre, so a device that puts an
// interior edge a little elsewhere shows the same value.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/technique.hpp"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace texgraph {

// How a mesh is seen: its model matrix, the camera and the target's size.
struct MeshView {
    glm::mat4 model{1.0f};
    Camera camera;
    std::uint32_t width = 64;
    std::uint32_t height = 64;
    // In pixels. Devices snap vertex positions to a subpixel grid (Vulkan's subPixelPrecisionBits; 8 on
    // lavapipe and current desktop GPUs, so an edge moves by at most 1/512 pixel) and compute in float
    // (about 1e-5 pixel here): 0.01 is five times the snapping and still marks only a few pixels in a
    // hundred along each discontinuity.
    double edgeTolerance = 0.01;
    // In NDC depth: a 32-bit float depth buffer and its float interpolation are good to a few 1e-8 near 1.
    double depthTolerance = 1e-6;
};

// One drawn triangle covering a pixel centre.
struct RasterFragment {
    std::uint32_t triangle = 0; // the triangle's index: its vertices are mesh.indices[3 t .. 3 t + 2]
    bool frontFacing = true;    // counter-clockwise on the screen (gl_FrontFacing)
    // Perspective-correct weights of its three vertices (summing to 1) at the pixel centre, and at the
    // centres of the neighbours (x + 1, y) and (x, y + 1) on the same triangle's plane, extrapolated beyond
    // its edges where need be: the differences a device takes for the level of detail.
    glm::dvec3 barycentric{0.0};
    glm::dvec3 barycentricRight{0.0};
    glm::dvec3 barycentricBelow{0.0};
    double depth = 0.0; // z / w, in [0, 1]
};

struct RasterCoverage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<RasterFragment> fragments;  // grouped by pixel, row-major; each pixel's in draw order
    std::vector<std::size_t> firstFragment; // pixel i's fragments start at firstFragment[i]; one past the end
    std::vector<std::uint8_t> reliable;     // 1 where a test may compare the pixel, row-major

    std::span<const RasterFragment> at(int x, int y) const;
    bool isReliable(int x, int y) const { return reliable[pixel(x, y)] != 0; }
    std::size_t unreliableCount() const;

private:
    std::size_t pixel(int x, int y) const {
        return static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
    }
};

// Throws texgraph::Error for an index count that is not a multiple of 3, an index beyond the vertices, or a
// target of zero size.
RasterCoverage rasterizeReference(const MeshData& mesh, const MeshView& view, CullMode cull = CullMode::Back);

} // namespace texgraph
