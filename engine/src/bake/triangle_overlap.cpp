// Two triangles in a chart's plane overlap when their interiors meet. By the separating-axis theorem two
// convex polygons are disjoint exactly when their projections onto the normal of one of their edges are
// disjoint; touching (a shared edge or corner) projects to intervals that meet in a point, which the
// tolerance counts as disjoint.
#include "texgraph/lightmap_chart.hpp"

#include <algorithm>

namespace texgraph::lightmap {
namespace {

bool separatedAlong(const glm::dvec2& edge, const glm::dvec2 a[3], const glm::dvec2 b[3], double tolerance) {
    const double length = glm::length(edge);
    if (!(length > 0.0)) return false; // a zero edge defines no axis
    const glm::dvec2 axis = glm::dvec2(-edge.y, edge.x) / length;
    const double a0 = glm::dot(axis, a[0]), a1 = glm::dot(axis, a[1]), a2 = glm::dot(axis, a[2]);
    const double b0 = glm::dot(axis, b[0]), b1 = glm::dot(axis, b[1]), b2 = glm::dot(axis, b[2]);
    const double minA = std::min({a0, a1, a2}), maxA = std::max({a0, a1, a2});
    const double minB = std::min({b0, b1, b2}), maxB = std::max({b0, b1, b2});
    return maxA <= minB + tolerance || maxB <= minA + tolerance;
}

} // namespace

bool trianglesOverlap2d(const glm::dvec2 a[3], const glm::dvec2 b[3], double tolerance) {
    for (int i = 0; i < 3; ++i) {
        if (separatedAlong(a[(i + 1) % 3] - a[i], a, b, tolerance)) return false;
        if (separatedAlong(b[(i + 1) % 3] - b[i], a, b, tolerance)) return false;
    }
    return true;
}

} // namespace texgraph::lightmap
