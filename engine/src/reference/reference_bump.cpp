#include "texgraph/reference_bump.hpp"

#include "texgraph/error.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <optional>

namespace texgraph {
namespace {

// The largest, the mean and the RMS of a series of errors.
struct ErrorSeries {
    double max = 0.0, sum = 0.0, sumSquares = 0.0;
    std::size_t count = 0;
    void add(double error) {
        max = std::max(max, error);
        sum += error;
        sumSquares += error * error;
        ++count;
    }
    double mean() const { return count > 0 ? sum / static_cast<double>(count) : 0.0; }
    double rms() const { return count > 0 ? std::sqrt(sumSquares / static_cast<double>(count)) : 0.0; }
};

} // namespace

std::string_view analyticSurfaceName(AnalyticSurface kind) {
    switch (kind) {
    case AnalyticSurface::Plane:
        return "plane";
    case AnalyticSurface::Sphere:
        return "sphere";
    case AnalyticSurface::Torus:
        return "torus";
    }
    return "?";
}

glm::dvec3 surfacePoint(const SurfaceShape& shape, double u, double v) {
    const double azimuth = glm::two_pi<double>() * u;
    switch (shape.kind) {
    case AnalyticSurface::Plane:
        return {(2.0 * u - 1.0) * shape.size, (1.0 - 2.0 * v) * shape.size, 0.0};
    case AnalyticSurface::Sphere: {
        const double polar = glm::pi<double>() * (0.5 - v);
        return shape.size * glm::dvec3(std::cos(polar) * std::cos(azimuth),
                                       std::cos(polar) * std::sin(azimuth), std::sin(polar));
    }
    case AnalyticSurface::Torus: {
        const double tube = glm::half_pi<double>() - glm::two_pi<double>() * v;
        const glm::dvec3 outward(std::cos(azimuth), std::sin(azimuth), 0.0);
        return shape.size * outward +
               shape.minor * (std::cos(tube) * outward + glm::dvec3(0, 0, std::sin(tube)));
    }
    }
    return glm::dvec3(0.0);
}

glm::dvec3 surfaceNormal(const SurfaceShape& shape, double u, double v) {
    const double azimuth = glm::two_pi<double>() * u;
    switch (shape.kind) {
    case AnalyticSurface::Plane:
        return {0.0, 0.0, 1.0};
    case AnalyticSurface::Sphere:
        return surfacePoint(shape, u, v) / shape.size;
    case AnalyticSurface::Torus: {
        const double tube = glm::half_pi<double>() - glm::two_pi<double>() * v;
        const glm::dvec3 outward(std::cos(azimuth), std::sin(azimuth), 0.0);
        return std::cos(tube) * outward + glm::dvec3(0, 0, std::sin(tube));
    }
    }
    return {0.0, 0.0, 1.0};
}

MeshData surfaceMesh(const SurfaceShape& shape) {
    switch (shape.kind) {
    case AnalyticSurface::Plane:
        return makePlane(static_cast<float>(shape.size), glm::vec2(0.0f), glm::vec2(1.0f));
    case AnalyticSurface::Sphere:
        return makeUvSphere(static_cast<float>(shape.size), shape.segments, shape.segments / 2);
    case AnalyticSurface::Torus:
        return makeTorus(static_cast<float>(shape.size), static_cast<float>(shape.minor), shape.segments,
                         shape.segments / 2);
    }
    throw Error("surfaceMesh: unknown surface");
}

glm::dvec3 displacedNormal(const SurfaceShape& shape, const std::function<double(double, double)>& height,
                           double u, double v) {
    auto displaced = [&](double s, double t) {
        return surfacePoint(shape, s, t) + height(s, t) * surfaceNormal(shape, s, t);
    };
    constexpr double h = 1e-6;
    const glm::dvec3 du = (displaced(u + h, v) - displaced(u - h, v)) / (2.0 * h);
    const glm::dvec3 dv = (displaced(u, v + h) - displaced(u, v - h)) / (2.0 * h);
    const glm::dvec3 n = glm::cross(du, dv);
    const glm::dvec3 base = surfaceNormal(shape, u, v);
    const double length = glm::length(n);
    if (!(length > 0.0)) return base;
    return glm::dot(n, base) < 0.0 ? -n / length : n / length;
}

GeometricError displacedSurfaceError(const MeshData& displaced, const SurfaceShape& shape,
                                     const std::function<double(double, double)>& scaledHeight) {
    auto exact = [&](const glm::dvec2& uv) {
        return surfacePoint(shape, uv.x, uv.y) + scaledHeight(uv.x, uv.y) * surfaceNormal(shape, uv.x, uv.y);
    };
    GeometricError error;
    for (const auto& vertex : displaced.vertices)
        error.vertexMax =
            std::max(error.vertexMax, glm::length(glm::dvec3(vertex.position) - exact(vertex.uv0)));
    ErrorSeries centroids;
    for (std::size_t t = 0; t + 2 < displaced.indices.size(); t += 3) {
        glm::dvec3 centroid(0.0);
        glm::dvec2 uv(0.0);
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = displaced.vertices.at(displaced.indices[t + static_cast<std::size_t>(k)]);
            centroid += glm::dvec3(v.position) / 3.0;
            uv += glm::dvec2(v.uv0) / 3.0;
        }
        centroids.add(glm::length(centroid - exact(uv)));
    }
    error.centroidMax = centroids.max;
    error.centroidRms = centroids.rms();
    error.triangles = centroids.count;
    return error;
}

namespace {

// The interpolated uv0 of the nearest fragment at a pixel, where the reference raster is sure of it.
std::optional<glm::dvec2> nearestUv(const RasterCoverage& coverage, const MeshData& mesh, int x, int y) {
    const auto fragments = coverage.at(x, y);
    if (fragments.empty() || !coverage.isReliable(x, y)) return std::nullopt;
    const RasterFragment* nearest = &fragments.front();
    for (const auto& fragment : fragments)
        if (fragment.depth < nearest->depth) nearest = &fragment;
    glm::dvec2 uv(0.0);
    for (int corner = 0; corner < 3; ++corner)
        uv +=
            nearest->barycentric[corner] *
            glm::dvec2(
                mesh.vertices[mesh.indices[3 * nearest->triangle + static_cast<std::uint32_t>(corner)]].uv0);
    return uv;
}

void checkViewSize(const Image& rendered, const MeshView& view, const char* what) {
    if (rendered.width != static_cast<int>(view.width) || rendered.height != static_cast<int>(view.height))
        throw Error(std::string(what) + ": the render is not the view's size");
}

} // namespace

MeshView unitCubeView(const MeshView& view, float halfExtent) {
    const glm::mat4 toCube =
        glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)), glm::vec3(0.5f / halfExtent));
    MeshView moved = view;
    moved.model = toCube * view.model;
    moved.camera.eye = glm::vec3(toCube * glm::vec4(view.camera.eye, 1.0f));
    moved.camera.target = glm::vec3(toCube * glm::vec4(view.camera.target, 1.0f));
    moved.camera.nearPlane = view.camera.nearPlane * 0.5f / halfExtent;
    moved.camera.farPlane = view.camera.farPlane * 0.5f / halfExtent;
    moved.camera.orthographicHalfHeight = view.camera.orthographicHalfHeight * 0.5f / halfExtent;
    return moved;
}

SurfaceDistance renderedSurfaceDistance(const Image& rendered, const MeshData& proxy, const MeshView& view,
                                        const SurfaceShape& shape,
                                        const std::function<double(double, double)>& scaledHeight) {
    checkViewSize(rendered, view, "renderedSurfaceDistance");
    auto exact = [&](const glm::dvec2& uv) {
        return surfacePoint(shape, uv.x, uv.y) + scaledHeight(uv.x, uv.y) * surfaceNormal(shape, uv.x, uv.y);
    };
    const RasterCoverage coverage = rasterizeReference(proxy, view);
    const glm::dmat4 worldToModel = glm::inverse(glm::dmat4(view.model));
    SurfaceDistance distance;
    ErrorSeries series;
    for (int y = 0; y < rendered.height; ++y)
        for (int x = 0; x < rendered.width; ++x) {
            const auto start = nearestUv(coverage, proxy, x, y);
            if (!start || rendered.at(x, y, 3) < 0.5f) continue;
            const glm::dvec3 world(rendered.at(x, y, 0), rendered.at(x, y, 1), rendered.at(x, y, 2));
            if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z)) {
                ++distance.nonFinite;
                continue;
            }
            const glm::dvec3 p = glm::dvec3(worldToModel * glm::dvec4(world, 1.0));
            // Gauss-Newton on |S(u, v) - p|^2 from the proxy's uv: the nearest point of the exact surface.
            glm::dvec2 uv = *start;
            for (int iteration = 0; iteration < 12; ++iteration) {
                constexpr double h = 1e-6;
                const glm::dvec3 residual = p - exact(uv);
                const glm::dvec3 su = (exact(uv + glm::dvec2(h, 0)) - exact(uv - glm::dvec2(h, 0))) / (2 * h);
                const glm::dvec3 sv = (exact(uv + glm::dvec2(0, h)) - exact(uv - glm::dvec2(0, h))) / (2 * h);
                const double a = glm::dot(su, su), b = glm::dot(su, sv), c = glm::dot(sv, sv);
                const double determinant = a * c - b * b;
                if (!(std::abs(determinant) > 1e-30)) break;
                const double ru = glm::dot(su, residual), rv = glm::dot(sv, residual);
                const glm::dvec2 step((c * ru - b * rv) / determinant, (a * rv - b * ru) / determinant);
                uv += glm::clamp(step, glm::dvec2(-0.05), glm::dvec2(0.05)); // stay near the proxy's answer
                if (glm::length(step) < 1e-12) break;
            }
            series.add(glm::length(p - exact(uv)));
        }
    distance.max = series.max;
    distance.mean = series.mean();
    distance.rms = series.rms();
    distance.compared = series.count;
    return distance;
}

NormalError compareNormals(const Image& rendered, const MeshData& mesh, const MeshView& view,
                           const std::function<glm::dvec3(double u, double v)>& expected) {
    checkViewSize(rendered, view, "compareNormals");
    const RasterCoverage coverage = rasterizeReference(mesh, view);
    NormalError error;
    ErrorSeries series;
    for (int y = 0; y < rendered.height; ++y)
        for (int x = 0; x < rendered.width; ++x) {
            const auto found = nearestUv(coverage, mesh, x, y);
            if (!found) continue;
            const glm::dvec2 uv = *found;
            const glm::dvec3 decoded =
                2.0 * glm::dvec3(rendered.at(x, y, 0), rendered.at(x, y, 1), rendered.at(x, y, 2)) - 1.0;
            if (!std::isfinite(decoded.x) || !std::isfinite(decoded.y) || !std::isfinite(decoded.z)) {
                ++error.nonFinite;
                continue;
            }
            const glm::dvec3 want = expected(uv.x, uv.y);
            const double length = glm::length(decoded);
            const double cosine =
                length > 0.0 ? glm::clamp(glm::dot(decoded / length, want), -1.0, 1.0) : -1.0;
            series.add(glm::degrees(std::acos(cosine)));
        }
    error.maxDegrees = series.max;
    error.meanDegrees = series.mean();
    error.rmsDegrees = series.rms();
    error.compared = series.count;
    return error;
}

} // namespace texgraph
