#include "texgraph/gpu/gpu_mesh.hpp"

#include "texgraph/gpu/context.hpp"

#include <algorithm>
#include <cstddef>
#include <span>

namespace texgraph {

VertexLayout vertexLayout() {
    using F = vk::Format;
    return VertexLayout{
        .binding = {.binding = 0, .stride = sizeof(Vertex), .inputRate = vk::VertexInputRate::eVertex},
        .attributes = {{0, 0, F::eR32G32B32Sfloat, offsetof(Vertex, position)},
                       {1, 0, F::eR32G32B32Sfloat, offsetof(Vertex, normal)},
                       {2, 0, F::eR32G32B32A32Sfloat, offsetof(Vertex, tangent)},
                       {3, 0, F::eR32G32Sfloat, offsetof(Vertex, uv0)},
                       {4, 0, F::eR32G32Sfloat, offsetof(Vertex, uv1)},
                       {5, 0, F::eR32G32B32A32Sfloat, offsetof(Vertex, color)},
                       {6, 0, F::eR32G32B32Sfloat, offsetof(Vertex, dPdu)},
                       {7, 0, F::eR32G32B32Sfloat, offsetof(Vertex, dPdv)},
                       {8, 0, F::eR32G32Sfloat, offsetof(Vertex, uv2)},
                       {9, 0, F::eR32G32Sfloat, offsetof(Vertex, uv3)}}};
}

GpuMesh::GpuMesh(const Context& context, const MeshData& mesh)
    : vertices_(GpuBuffer::withData(context, std::as_bytes(std::span(mesh.vertices)),
                                    vk::BufferUsageFlagBits::eVertexBuffer)),
      indices_(GpuBuffer::withData(context, std::as_bytes(std::span(mesh.indices)),
                                   vk::BufferUsageFlagBits::eIndexBuffer)),
      indexCount_(static_cast<std::uint32_t>(mesh.indices.size())) {}

void GpuMesh::draw(const vk::raii::CommandBuffer& cmd, std::uint32_t trianglesPerDraw) const {
    cmd.bindVertexBuffers(0, *vertices_.buffer, vk::DeviceSize{0});
    cmd.bindIndexBuffer(*indices_.buffer, 0, vk::IndexType::eUint32);
    const std::uint32_t step = trianglesPerDraw > 0 ? 3 * trianglesPerDraw : indexCount_;
    for (std::uint32_t first = 0; first < indexCount_; first += step)
        cmd.drawIndexed(std::min(step, indexCount_ - first), 1, first, 0, 0);
}

} // namespace texgraph
