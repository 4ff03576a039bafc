// A mesh's device copy, and the vertex input that reads texgraph::Vertex.
#pragma once

#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/mesh.hpp"

#include <cstdint>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

// The vertex input description matching Vertex: locations 0..9 = position, normal, tangent, uv0, uv1, color,
// dPdu, dPdv, uv2, uv3.
struct VertexLayout {
    vk::VertexInputBindingDescription binding;
    std::vector<vk::VertexInputAttributeDescription> attributes;
};
VertexLayout vertexLayout();

class GpuMesh {
public:
    GpuMesh(const Context& context, const MeshData& mesh);
    // All triangles in one draw, or, with trianglesPerDraw > 0, in draws of at most that many.
    void draw(const vk::raii::CommandBuffer& cmd, std::uint32_t trianglesPerDraw = 0) const;
    std::uint32_t indexCount() const { return indexCount_; }

private:
    GpuBuffer vertices_;
    GpuBuffer indices_;
    std::uint32_t indexCount_ = 0;
};

} // namespace texgraph
