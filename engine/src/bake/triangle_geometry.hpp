// A mesh triangle in double precision, the one place that decides which triangles are too degenerate to
// chart, bake or trace.
#pragma once

#include "texgraph/mesh.hpp"

#include <cstdint>
#include <glm/glm.hpp>

namespace texgraph::lightmap {

struct TriangleGeometry {
    glm::dvec3 p[3]{};
    glm::dvec3 normal{0.0}; // unit, counter-clockwise front; zero when not valid
    double area = 0.0;
    bool valid = false; // finite corners and an area that is not (near) zero for its size
};

TriangleGeometry triangleGeometry(const MeshData& mesh, std::uint32_t triangle);

inline std::uint32_t triangleCount(const MeshData& mesh) {
    return static_cast<std::uint32_t>(mesh.indices.size() / 3);
}

} // namespace texgraph::lightmap
