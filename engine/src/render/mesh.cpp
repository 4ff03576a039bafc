#include "texgraph/mesh.hpp"

#include "texgraph/context.hpp"
#include "texgraph/error.hpp"

#include <cmath>
#include <cstddef>
#include <glm/gtc/constants.hpp>
#include <span>
#include <string>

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

VertexLayout vertexLayout() {
    using F = vk::Format;
    return VertexLayout{
        .binding = {.binding = 0, .stride = sizeof(Vertex), .inputRate = vk::VertexInputRate::eVertex},
        .attributes = {{0, 0, F::eR32G32B32Sfloat, offsetof(Vertex, position)},
                       {1, 0, F::eR32G32B32Sfloat, offsetof(Vertex, normal)},
                       {2, 0, F::eR32G32B32A32Sfloat, offsetof(Vertex, tangent)},
                       {3, 0, F::eR32G32Sfloat, offsetof(Vertex, uv0)},
                       {4, 0, F::eR32G32Sfloat, offsetof(Vertex, uv1)},
                       {5, 0, F::eR32G32B32A32Sfloat, offsetof(Vertex, color)}}};
}

GpuMesh::GpuMesh(const Context& context, const MeshData& mesh)
    : vertices_(GpuBuffer::withData(context, std::as_bytes(std::span(mesh.vertices)),
                                    vk::BufferUsageFlagBits::eVertexBuffer)),
      indices_(GpuBuffer::withData(context, std::as_bytes(std::span(mesh.indices)),
                                   vk::BufferUsageFlagBits::eIndexBuffer)),
      indexCount_(static_cast<std::uint32_t>(mesh.indices.size())) {}

void GpuMesh::draw(const vk::raii::CommandBuffer& cmd) const {
    cmd.bindVertexBuffers(0, *vertices_.buffer, vk::DeviceSize{0});
    cmd.bindIndexBuffer(*indices_.buffer, 0, vk::IndexType::eUint32);
    cmd.drawIndexed(indexCount_, 1, 0, 0, 0);
}

} // namespace texgraph
