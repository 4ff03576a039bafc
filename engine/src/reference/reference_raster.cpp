// The homogeneous rasterizer of reference_raster.hpp.
#include "texgraph/reference_raster.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace texgraph {
namespace {

// One triangle as the rasterizer sees it. Writing M for the 3x3 matrix whose columns are the vertices'
// clip-space (x, y, w), the rows of M's adjugate are the edge functions: edge[k] . (ndcX, ndcY, 1) is det(M)
// times the weight of vertex k at that point before the perspective division, so it is zero on the edge
// opposite vertex k, positive inside when det(M) > 0 (counter-clockwise on the screen: front-facing), and
// linear on the screen.
struct Triangle {
    std::array<std::uint32_t, 3> vertex{};
    std::array<glm::dvec4, 3> clip{};
    std::array<glm::dvec3, 3> edge{};
    double det = 0.0;
    bool facesFront = true; // counter-clockwise on the screen; a back face's edge functions are negated
    bool drawn = false;     // in front of the eye, not degenerate, and not culled
    bool sliver = false;    // thinner than the edge tolerance on the screen
    std::array<bool, 3> smoothEdge{};     // edge k (opposite vertex k) continues into one drawn neighbour
    std::array<double, 3> edgeScale{};    // 1 / |gradient of edge k in pixels|: signed distance per unit
    std::array<bool, 3> ownsEdge{};       // a pixel centre exactly on edge k is covered (top-left rule)
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1; // the pixels it may concern, inclusive
};

struct Screen {
    double width, height;
    glm::dvec3 ndc(double x, double y) const { return {x / width * 2.0 - 1.0, 1.0 - y / height * 2.0, 1.0}; }
    glm::dvec2 pixel(const glm::dvec4& clip) const {
        return {(clip.x / clip.w + 1.0) * 0.5 * width, (1.0 - clip.y / clip.w) * 0.5 * height};
    }
};

void checkMesh(const MeshData& mesh, const MeshView& view) {
    if (view.width == 0 || view.height == 0) throw Error("rasterizeReference: the target has no pixels");
    if (mesh.indices.size() % 3 != 0)
        throw Error("rasterizeReference: " + std::to_string(mesh.indices.size()) +
                    " indices are not a triangle list");
    for (std::uint32_t index : mesh.indices)
        if (index >= mesh.vertices.size())
            throw Error("rasterizeReference: index " + std::to_string(index) + " is beyond the " +
                        std::to_string(mesh.vertices.size()) + " vertices");
}

Triangle setUp(const MeshData& mesh, std::size_t t, const glm::dmat4& modelViewProjection,
               const Screen& screen, const MeshView& view, CullMode cull) {
    Triangle triangle;
    std::array<glm::dvec3, 3> xyw;
    for (int k = 0; k < 3; ++k) {
        triangle.vertex[k] = mesh.indices[3 * t + static_cast<std::size_t>(k)];
        triangle.clip[k] =
            modelViewProjection * glm::dvec4(glm::dvec3(mesh.vertices[triangle.vertex[k]].position), 1.0);
        xyw[k] = {triangle.clip[k].x, triangle.clip[k].y, triangle.clip[k].w};
    }
    for (int k = 0; k < 3; ++k)
        triangle.edge[k] = glm::cross(xyw[(k + 1) % 3], xyw[(k + 2) % 3]);
    triangle.det = glm::dot(xyw[0], triangle.edge[0]);
    // Wholly behind the eye it covers nothing (its edge functions are those of its mirror image in front).
    const bool behind = triangle.clip[0].w <= 0.0 && triangle.clip[1].w <= 0.0 && triangle.clip[2].w <= 0.0;
    triangle.facesFront = triangle.det > 0.0;
    triangle.drawn = triangle.det != 0.0 && std::isfinite(triangle.det) && !behind &&
                     !(cull == CullMode::Back && !triangle.facesFront) &&
                     !(cull == CullMode::Front && triangle.facesFront);
    if (!triangle.drawn) return triangle;
    // A back face's edge functions are negative inside: turned around, everything below holds for both.
    if (!triangle.facesFront) {
        for (auto& edge : triangle.edge)
            edge = -edge;
        triangle.det = -triangle.det;
    }
    // d edge / d pixel: ndcX = 2 x / W - 1 and ndcY = 1 - 2 y / H.
    for (int k = 0; k < 3; ++k) {
        const double gx = triangle.edge[k].x * 2.0 / screen.width,
                     gy = -triangle.edge[k].y * 2.0 / screen.height;
        const double length = std::sqrt(gx * gx + gy * gy);
        triangle.edgeScale[k] = length > 0.0 ? 1.0 / length : std::numeric_limits<double>::infinity();
        // Vulkan requires a sample on an edge two triangles share to be covered by exactly one of them. The
        // neighbour's edge function is exactly the negation of this one (the cross product of the same two
        // vertices the other way round), so giving the centre to the side whose inside lies to the right
        // (or, for a horizontal edge, below) decides it once, as the device's top-left rule does.
        triangle.ownsEdge[k] = gx > 0.0 || (gx == 0.0 && gy > 0.0);
    }
    const bool inFront = triangle.clip[0].w > 0.0 && triangle.clip[1].w > 0.0 && triangle.clip[2].w > 0.0;
    if (!inFront) {
        // Crossing the eye plane: its screen image is unbounded, so look at every pixel.
        triangle.x0 = triangle.y0 = 0;
        triangle.x1 = static_cast<int>(screen.width) - 1;
        triangle.y1 = static_cast<int>(screen.height) - 1;
        return triangle;
    }
    std::array<glm::dvec2, 3> p;
    for (int k = 0; k < 3; ++k)
        p[k] = screen.pixel(triangle.clip[k]);
    // The smallest altitude is twice the area over the longest side.
    const glm::dvec2 a = p[1] - p[0], b = p[2] - p[0];
    const double twiceArea = std::abs(a.x * b.y - a.y * b.x);
    const double longest = std::max({glm::length(a), glm::length(b), glm::length(p[2] - p[1])});
    triangle.sliver = !(twiceArea / longest >= view.edgeTolerance);
    // Pixel centres at x + 0.5 within the tolerance of the projected triangle.
    const double margin = view.edgeTolerance + 1.0;
    const double minX = std::min({p[0].x, p[1].x, p[2].x}) - margin,
                 maxX = std::max({p[0].x, p[1].x, p[2].x}) + margin;
    const double minY = std::min({p[0].y, p[1].y, p[2].y}) - margin,
                 maxY = std::max({p[0].y, p[1].y, p[2].y}) + margin;
    triangle.x0 = static_cast<int>(std::max(0.0, std::floor(minX)));
    triangle.y0 = static_cast<int>(std::max(0.0, std::floor(minY)));
    triangle.x1 = static_cast<int>(std::min(screen.width - 1.0, std::ceil(maxX)));
    triangle.y1 = static_cast<int>(std::min(screen.height - 1.0, std::ceil(maxY)));
    return triangle;
}

// An edge is smooth when exactly one other triangle has it, running the other way (a consistently wound
// neighbour), and both are drawn, face the same way and are not slivers: then the two share the vertices,
// hence the values, along it, and which of them covers a pixel centre on it makes no difference. (Where a
// front face meets a back face the surface folds over: a silhouette.)
void findSmoothEdges(std::vector<Triangle>& triangles) {
    struct HalfEdge {
        std::uint64_t key;
        std::uint32_t triangle;
        int edge;
        bool forward; // from the smaller vertex index to the larger
    };
    std::vector<HalfEdge> halfEdges;
    halfEdges.reserve(triangles.size() * 3);
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t from = triangles[t].vertex[(k + 1) % 3],
                                to = triangles[t].vertex[(k + 2) % 3];
            const std::uint64_t low = std::min(from, to), high = std::max(from, to);
            halfEdges.push_back({(high << 32) | low, static_cast<std::uint32_t>(t), k, from < to});
        }
    std::sort(halfEdges.begin(), halfEdges.end(),
              [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key; });
    auto usable = [&](const HalfEdge& half) {
        const Triangle& triangle = triangles[half.triangle];
        return triangle.drawn && !triangle.sliver;
    };
    for (std::size_t begin = 0; begin < halfEdges.size();) {
        std::size_t end = begin;
        while (end < halfEdges.size() && halfEdges[end].key == halfEdges[begin].key)
            ++end;
        if (end - begin == 2) {
            const HalfEdge &a = halfEdges[begin], &b = halfEdges[begin + 1];
            const bool smooth = a.forward != b.forward && usable(a) && usable(b) &&
                                triangles[a.triangle].facesFront == triangles[b.triangle].facesFront;
            triangles[a.triangle].smoothEdge[a.edge] = smooth;
            triangles[b.triangle].smoothEdge[b.edge] = smooth;
        }
        begin = end;
    }
}

// A fragment with what the reliability checks need besides the public fields.
struct Candidate {
    RasterFragment fragment;
    glm::dvec2 depthGradient; // d depth / d pixel: NDC depth is linear on the screen
};

// Perspective-correct weights at an NDC point: the edge functions over det are the weights divided by the
// point's w; normalizing them to sum 1 divides that out.
glm::dvec3 weightsAt(const Triangle& triangle, const glm::dvec3& ndc) {
    const glm::dvec3 scaled{glm::dot(triangle.edge[0], ndc), glm::dot(triangle.edge[1], ndc),
                            glm::dot(triangle.edge[2], ndc)};
    return scaled / (scaled.x + scaled.y + scaled.z);
}

double depthAt(const Triangle& triangle, const glm::dvec3& weights) {
    double z = 0.0, w = 0.0;
    for (int k = 0; k < 3; ++k) {
        z += weights[k] * triangle.clip[k].z;
        w += weights[k] * triangle.clip[k].w;
    }
    return z / w;
}

bool shareAVertex(const Triangle& a, const Triangle& b) {
    for (std::uint32_t v : a.vertex)
        if (std::find(b.vertex.begin(), b.vertex.end(), v) != b.vertex.end()) return true;
    return false;
}

} // namespace

std::span<const RasterFragment> RasterCoverage::at(int x, int y) const {
    const std::size_t i = pixel(x, y);
    return std::span(fragments).subspan(firstFragment[i], firstFragment[i + 1] - firstFragment[i]);
}

std::size_t RasterCoverage::unreliableCount() const {
    return static_cast<std::size_t>(std::count(reliable.begin(), reliable.end(), std::uint8_t{0}));
}

RasterCoverage rasterizeReference(const MeshData& mesh, const MeshView& view, CullMode cull) {
    checkMesh(mesh, view);
    const Screen screen{static_cast<double>(view.width), static_cast<double>(view.height)};
    // The matrices the renderers hand the device (computed in float there), applied in double.
    const glm::dmat4 viewProjection(
        view.camera.viewProjection(static_cast<float>(view.width) / static_cast<float>(view.height)));
    const glm::dmat4 modelViewProjection = viewProjection * glm::dmat4(view.model);
    std::vector<Triangle> triangles;
    triangles.reserve(mesh.indices.size() / 3);
    for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t)
        triangles.push_back(setUp(mesh, t, modelViewProjection, screen, view, cull));
    findSmoothEdges(triangles);

    const std::size_t pixels = static_cast<std::size_t>(view.width) * view.height;
    RasterCoverage coverage;
    coverage.width = view.width;
    coverage.height = view.height;
    coverage.reliable.assign(pixels, 1);
    std::vector<std::vector<Candidate>> candidates(pixels);
    const double tolerance = view.edgeTolerance;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& triangle = triangles[t];
        if (!triangle.drawn) continue;
        for (int y = triangle.y0; y <= triangle.y1; ++y)
            for (int x = triangle.x0; x <= triangle.x1; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * view.width + static_cast<std::size_t>(x);
                const glm::dvec3 ndc = screen.ndc(x + 0.5, y + 0.5);
                std::array<double, 3> distance{};
                for (int k = 0; k < 3; ++k)
                    distance[k] = glm::dot(triangle.edge[k], ndc) * triangle.edgeScale[k];
                if (*std::min_element(distance.begin(), distance.end()) < -tolerance) continue;
                for (int k = 0; k < 3; ++k)
                    if (std::abs(distance[k]) <= tolerance && !triangle.smoothEdge[k])
                        coverage.reliable[i] = 0;
                bool inside = true;
                for (int k = 0; k < 3; ++k)
                    inside = inside && (distance[k] > 0.0 || (distance[k] == 0.0 && triangle.ownsEdge[k]));
                if (!inside) continue;
                Candidate candidate;
                candidate.fragment.triangle = static_cast<std::uint32_t>(t);
                candidate.fragment.frontFacing = triangle.facesFront;
                candidate.fragment.barycentric = weightsAt(triangle, ndc);
                candidate.fragment.barycentricRight = weightsAt(triangle, screen.ndc(x + 1.5, y + 0.5));
                candidate.fragment.barycentricBelow = weightsAt(triangle, screen.ndc(x + 0.5, y + 1.5));
                const double depth = depthAt(triangle, candidate.fragment.barycentric);
                candidate.fragment.depth = depth;
                candidate.depthGradient = {depthAt(triangle, candidate.fragment.barycentricRight) - depth,
                                           depthAt(triangle, candidate.fragment.barycentricBelow) - depth};
                // The near and far planes cut the triangle along a line where NDC depth is 0 or 1.
                const double band = tolerance * glm::length(candidate.depthGradient) + view.depthTolerance;
                if (std::abs(depth) <= band || std::abs(depth - 1.0) <= band) coverage.reliable[i] = 0;
                if (!(depth >= 0.0 && depth <= 1.0)) continue;
                candidates[i].push_back(candidate);
            }
    }

    coverage.firstFragment.reserve(pixels + 1);
    for (std::size_t i = 0; i < pixels; ++i) {
        coverage.firstFragment.push_back(coverage.fragments.size());
        const auto& list = candidates[i];
        // Two unconnected surfaces at this centre: their depth order changes where the difference of their
        // depths (linear on the screen) crosses zero, which is |difference| / |its gradient| pixels away.
        for (std::size_t a = 0; a < list.size(); ++a)
            for (std::size_t b = a + 1; b < list.size(); ++b) {
                const Triangle& ta = triangles[list[a].fragment.triangle];
                const Triangle& tb = triangles[list[b].fragment.triangle];
                if (shareAVertex(ta, tb)) continue;
                const double difference = std::abs(list[a].fragment.depth - list[b].fragment.depth);
                const double gradient = glm::length(list[a].depthGradient - list[b].depthGradient);
                if (difference <= tolerance * gradient + view.depthTolerance) coverage.reliable[i] = 0;
            }
        for (const auto& candidate : list)
            coverage.fragments.push_back(candidate.fragment);
    }
    coverage.firstFragment.push_back(coverage.fragments.size());
    return coverage;
}

} // namespace texgraph
