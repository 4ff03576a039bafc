#include "texgraph/reference_quad.hpp"

#include "texgraph/mesh.hpp"

namespace texgraph {

glm::dvec2 quadPixelUv(const QuadView& quad, int x, int y) {
    const glm::dvec2 t{(x + 0.5) / quad.size, (y + 0.5) / quad.size};
    return glm::dvec2(quad.uvMin) + t * (glm::dvec2(quad.uvMax) - glm::dvec2(quad.uvMin));
}

MeshView quadMeshView(const QuadView& quad) {
    return {.model = glm::mat4(1.0f),
            .camera = Camera::orthographicOverSquare(),
            .width = quad.size,
            .height = quad.size};
}

Image referenceTechniqueQuad(const Technique& technique, const QuadView& quad,
                             const ReferenceOptions& options) {
    // The same plane renderTechniqueQuad draws.
    return referenceTechniqueMesh(technique, makePlane(1.0f, quad.uvMin, quad.uvMax), quadMeshView(quad),
                                  options)
        .image;
}

} // namespace texgraph
