#include "texgraph/mesh.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/gtc/constants.hpp>
#include <span>
#include <string>
#include <vector>

namespace texgraph {

MeshData makeUvSphere(float radius, int segments, int rings) {
    MeshData mesh;
    for (int ring = 0; ring <= rings; ++ring) {
        const float t = static_cast<float>(ring) / static_cast<float>(rings);
        const float polar = (t - 0.5f) * glm::pi<float>(); // -pi/2 (south) .. pi/2 (north)
        const float v = 1.0f - t; // image rows run top to bottom: v = 0 at the north pole
        for (int segment = 0; segment <= segments; ++segment) {
            const float u = static_cast<float>(segment) / static_cast<float>(segments);
            const float azimuth = u * glm::two_pi<float>();
            const glm::vec3 normal{std::cos(polar) * std::cos(azimuth), std::cos(polar) * std::sin(azimuth),
                                   std::sin(polar)};
            Vertex vertex;
            vertex.position = radius * normal;
            vertex.normal = normal;
            // d(position)/du points along increasing azimuth (also at the poles, where it is the limit).
            // d(position)/dv points south, which is -(n x t): handedness -1.
            vertex.tangent = glm::vec4(-std::sin(azimuth), std::cos(azimuth), 0.0f, -1.0f);
            vertex.uv0 = {u, v};
            vertex.uv1 = {u, v};
            // azimuth = 2 pi u, polar = pi (1/2 - v): zero dPdu at the poles, where the map is singular.
            vertex.dPdu = radius * std::cos(polar) * glm::two_pi<float>() *
                          glm::vec3(-std::sin(azimuth), std::cos(azimuth), 0.0f);
            vertex.dPdv = -glm::pi<float>() * radius *
                          glm::vec3(-std::sin(polar) * std::cos(azimuth),
                                    -std::sin(polar) * std::sin(azimuth), std::cos(polar));
            mesh.vertices.push_back(vertex);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t ring = 0; ring < static_cast<std::uint32_t>(rings); ++ring)
        for (std::uint32_t segment = 0; segment < static_cast<std::uint32_t>(segments); ++segment) {
            const std::uint32_t a = ring * row + segment, b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    return mesh;
}

MeshData makePlane(float half, glm::vec2 uvMin, glm::vec2 uvMax) {
    MeshData mesh;
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& corner : corners) {
        Vertex vertex;
        vertex.position = glm::vec3((corner * 2.0f - 1.0f) * half, 0.0f);
        // v grows downwards, as image rows do, so an image appears upright on the plane.
        const glm::vec2 along{corner.x, 1.0f - corner.y};
        vertex.uv0 = glm::mix(uvMin, uvMax, along);
        vertex.uv1 = along;
        vertex.tangent = glm::vec4(1.0f, 0.0f, 0.0f, -1.0f); // +u is +x; +v is -y = -(n x t)
        const glm::vec2 span = uvMax - uvMin; // a plane with no span in u or v has no derivative there
        vertex.dPdu = span.x != 0.0f ? glm::vec3(2.0f * half / span.x, 0.0f, 0.0f) : glm::vec3(0.0f);
        vertex.dPdv = span.y != 0.0f ? glm::vec3(0.0f, -2.0f * half / span.y, 0.0f) : glm::vec3(0.0f);
        mesh.vertices.push_back(vertex);
    }
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

MeshData makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments) {
    if (!(minorRadius > 0.0f && minorRadius < majorRadius) || majorSegments < 3 || minorSegments < 3)
        throw Error("makeTorus: expected 0 < minorRadius < majorRadius and at least 3 segments each way, got "
                    "radii " +
                    std::to_string(majorRadius) + ", " + std::to_string(minorRadius) + " and segments " +
                    std::to_string(majorSegments) + " x " + std::to_string(minorSegments));
    MeshData mesh;
    for (int ring = 0; ring <= minorSegments; ++ring) {
        const float v = static_cast<float>(ring) / static_cast<float>(minorSegments);
        const float tube = glm::half_pi<float>() - v * glm::two_pi<float>(); // top, outside, bottom, inside
        for (int segment = 0; segment <= majorSegments; ++segment) {
            const float u = static_cast<float>(segment) / static_cast<float>(majorSegments);
            const float azimuth = u * glm::two_pi<float>();
            const glm::vec3 outward{std::cos(azimuth), std::sin(azimuth), 0.0f}; // from the axis to the tube
            const glm::vec3 normal = std::cos(tube) * outward + glm::vec3(0.0f, 0.0f, std::sin(tube));
            Vertex vertex;
            vertex.position = majorRadius * outward + minorRadius * normal;
            vertex.normal = normal;
            // d(position)/du is along increasing azimuth; d(position)/dv turns down the outside, which is
            // -(n x t): handedness -1, as on the sphere.
            vertex.tangent = glm::vec4(-std::sin(azimuth), std::cos(azimuth), 0.0f, -1.0f);
            vertex.uv0 = {u, v};
            vertex.uv1 = {u, v};
            // azimuth = 2 pi u, tube = pi/2 - 2 pi v.
            vertex.dPdu = (majorRadius + minorRadius * std::cos(tube)) * glm::two_pi<float>() *
                          glm::vec3(-std::sin(azimuth), std::cos(azimuth), 0.0f);
            vertex.dPdv = -glm::two_pi<float>() * minorRadius *
                          (-std::sin(tube) * outward + glm::vec3(0.0f, 0.0f, std::cos(tube)));
            mesh.vertices.push_back(vertex);
        }
    }
    // a -> b is +u (t), a -> c is +v (-(n x t)): (a, d, b) and (a, c, d) turn counter-clockwise about n.
    const auto row = static_cast<std::uint32_t>(majorSegments + 1);
    for (std::uint32_t ring = 0; ring < static_cast<std::uint32_t>(minorSegments); ++ring)
        for (std::uint32_t segment = 0; segment < static_cast<std::uint32_t>(majorSegments); ++segment) {
            const std::uint32_t a = ring * row + segment, b = a + 1, c = a + row, d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, d, b, a, c, d});
        }
    return mesh;
}

void computeSurfaceDerivatives(MeshData& mesh, bool keepTangents) {
    std::vector<glm::dvec3> du(mesh.vertices.size(), glm::dvec3(0.0)), dv = du;
    std::vector<double> weight(mesh.vertices.size(), 0.0);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t corner[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
        if (corner[0] >= mesh.vertices.size() || corner[1] >= mesh.vertices.size() ||
            corner[2] >= mesh.vertices.size())
            throw Error("computeSurfaceDerivatives: index beyond the vertices");
        const Vertex& a = mesh.vertices[corner[0]];
        const glm::dvec3 e1 = glm::dvec3(mesh.vertices[corner[1]].position) - glm::dvec3(a.position);
        const glm::dvec3 e2 = glm::dvec3(mesh.vertices[corner[2]].position) - glm::dvec3(a.position);
        const glm::dvec2 t1 = glm::dvec2(mesh.vertices[corner[1]].uv0) - glm::dvec2(a.uv0);
        const glm::dvec2 t2 = glm::dvec2(mesh.vertices[corner[2]].uv0) - glm::dvec2(a.uv0);
        const double det = t1.x * t2.y - t2.x * t1.y;
        const double area = 0.5 * glm::length(glm::cross(e1, e2));
        // Relative to the uv extent of the triangle, so tiny but sound triangles still count.
        const double scale = std::max({std::abs(t1.x), std::abs(t1.y), std::abs(t2.x), std::abs(t2.y)});
        if (!(std::abs(det) > 1e-12 * scale * scale) || !std::isfinite(area) || area <= 0.0) continue;
        const glm::dvec3 triangleDu = (e1 * t2.y - e2 * t1.y) / det;
        const glm::dvec3 triangleDv = (e2 * t1.x - e1 * t2.x) / det;
        if (!std::isfinite(glm::dot(triangleDu, triangleDu) + glm::dot(triangleDv, triangleDv))) continue;
        for (const std::uint32_t v : corner) {
            du[v] += area * triangleDu;
            dv[v] += area * triangleDv;
            weight[v] += area;
        }
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        Vertex& vertex = mesh.vertices[v];
        if (weight[v] <= 0.0) {
            vertex.dPdu = vertex.dPdv = glm::vec3(0.0f);
            continue;
        }
        vertex.dPdu = glm::vec3(du[v] / weight[v]);
        vertex.dPdv = glm::vec3(dv[v] / weight[v]);
        if (keepTangents) continue;
        const glm::dvec3 n = glm::dvec3(vertex.normal);
        const double nn = glm::dot(n, n);
        glm::dvec3 t = glm::dvec3(vertex.dPdu);
        if (nn > 0.0) t -= n * (glm::dot(n, t) / nn);
        if (!(glm::dot(t, t) > 0.0)) continue;
        t = glm::normalize(t);
        const double side = glm::dot(glm::cross(n, t), glm::dvec3(vertex.dPdv));
        vertex.tangent = glm::vec4(glm::vec3(t), side < 0.0 ? -1.0f : 1.0f);
    }
}

} // namespace texgraph
