#include "bake/triangle_geometry.hpp"

#include "texgraph/lightmap_scene.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph::lightmap {

TriangleGeometry triangleGeometry(const MeshData& mesh, std::uint32_t triangle) {
    TriangleGeometry geometry;
    bool finite = true;
    for (int corner = 0; corner < 3; ++corner) {
        const std::uint32_t index = mesh.indices[3 * static_cast<std::size_t>(triangle) + corner];
        geometry.p[corner] = glm::dvec3(mesh.vertices[index].position);
        finite = finite && std::isfinite(geometry.p[corner].x) && std::isfinite(geometry.p[corner].y) &&
                 std::isfinite(geometry.p[corner].z);
    }
    if (!finite) return geometry;
    const glm::dvec3 cross = glm::cross(geometry.p[1] - geometry.p[0], geometry.p[2] - geometry.p[0]);
    const double twiceArea = glm::length(cross);
    const double longestEdge2 =
        std::max({glm::dot(geometry.p[1] - geometry.p[0], geometry.p[1] - geometry.p[0]),
                  glm::dot(geometry.p[2] - geometry.p[1], geometry.p[2] - geometry.p[1]),
                  glm::dot(geometry.p[0] - geometry.p[2], geometry.p[0] - geometry.p[2])});
    // twiceArea / longestEdge is the triangle's smallest height: below 1e-10 of its length, float positions
    // cannot say which way it faces. Thin slivers above that are kept and charted like any triangle.
    if (!(twiceArea > 1e-10 * longestEdge2)) return geometry;
    geometry.normal = cross / twiceArea;
    geometry.area = 0.5 * twiceArea;
    geometry.valid = true;
    return geometry;
}

double surfaceArea(const Scene& scene) {
    double area = 0.0;
    for (const SceneMesh& mesh : scene.meshes)
        for (std::uint32_t t = 0; t < triangleCount(mesh.geometry); ++t)
            if (const TriangleGeometry g = triangleGeometry(mesh.geometry, t); g.valid) area += g.area;
    return area;
}

} // namespace texgraph::lightmap
