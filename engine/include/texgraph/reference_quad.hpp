// The CPU reference image of a technique on a square quad that exactly fills a square target through
// Camera::orthographicOverSquare(), with uv0 running linearly from uvMin (top-left) to uvMax (bottom-right):
// pixel (x, y) shows uv = uvMin + (x + 0.5, y + 0.5) / size * (uvMax - uvMin). It is the mesh reference
// (reference_mesh.hpp) of makePlane(1, uvMin, uvMax) under that camera, so everything it evaluates is
// evaluated as on any mesh; no pixel centre lies near the quad's silhouette, so every pixel is reliable.
// Tests and benchmarks measure GPU renders against it.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/image.hpp"
#include "texgraph/reference_mesh.hpp"
#include "texgraph/technique.hpp"

#include <glm/glm.hpp>

namespace texgraph {

struct QuadView {
    glm::vec2 uvMin{0.0f};
    glm::vec2 uvMax{1.0f};
    std::uint32_t size = 64;
};

// The texture coordinate at the centre of pixel (x, y).
glm::dvec2 quadPixelUv(const QuadView& quad, int x, int y);

// The mesh view of the quad: identity model, Camera::orthographicOverSquare(), size x size pixels.
MeshView quadMeshView(const QuadView& quad);

// Linear RGBA32F values, as an RGBA32F target would hold them.
Image referenceTechniqueQuad(const Technique& technique, const QuadView& quad,
                             const ReferenceOptions& options = {});

} // namespace texgraph
