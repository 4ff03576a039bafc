// Graphics pipelines for dynamic rendering, described as data. Descriptors are push descriptors (one set,
// written per draw), which suits a renderer whose passes bind a handful of textures each.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

struct BlendState {
    bool enable = false;
    vk::BlendFactor srcColor = vk::BlendFactor::eOne;
    vk::BlendFactor dstColor = vk::BlendFactor::eZero;
    vk::BlendOp colorOp = vk::BlendOp::eAdd;
    vk::BlendFactor srcAlpha = vk::BlendFactor::eOne;
    vk::BlendFactor dstAlpha = vk::BlendFactor::eZero;
    vk::BlendOp alphaOp = vk::BlendOp::eAdd;
    bool operator==(const BlendState&) const = default;
};

struct DepthState {
    bool test = true;
    bool write = true;
    vk::CompareOp compare = vk::CompareOp::eLess;
};

struct ShaderStageCode {
    vk::ShaderStageFlagBits stage;
    std::vector<std::uint32_t> spirv;
};

struct GraphicsPipelineDesc {
    std::vector<ShaderStageCode> stages; // vertex and fragment at least
    vk::PrimitiveTopology topology = vk::PrimitiveTopology::eTriangleList;
    std::uint32_t patchControlPoints = 0; // > 0 with tessellation stages
    vk::CullModeFlags cull = vk::CullModeFlagBits::eBack;
    vk::PolygonMode polygonMode = vk::PolygonMode::eFill;
    DepthState depth;
    BlendState blend;
    vk::Format colorFormat = vk::Format::eR8G8B8A8Srgb;
    std::optional<vk::Format> depthFormat = vk::Format::eD32Sfloat;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    // The fragment's alpha also masks the samples it covers (alpha-to-coverage): with 4 samples alpha 0.5
    // covers 2 of them (the exact mapping is the driver's), so the resolve blends by alpha without sorting.
    bool alphaToCoverage = false;
    std::vector<vk::DescriptorSetLayoutBinding> bindings; // set 0, pushed per draw
    std::uint32_t pushConstantBytes = 0;                  // vertex + fragment stages
    // The Vertex attribute locations the vertex shader reads (see vertexLayout()); empty: no vertex input
    // (full-screen passes). Only these are bound, since the validation layer flags unconsumed attributes.
    std::vector<std::uint32_t> vertexLocations{0, 1, 2, 3, 4, 5};
    bool dynamicBlendConstants = false; // set with vkCmdSetBlendConstants before drawing
};

// The driver's pipeline cache, loaded from and saved to a file so that a second run skips the backend
// compile.
class PipelineCache {
public:
    // `file` empty: an in-memory cache only.
    PipelineCache(const Context& context, std::filesystem::path file);
    ~PipelineCache();
    PipelineCache(PipelineCache&&) noexcept = default;
    PipelineCache& operator=(PipelineCache&&) noexcept = delete;

    const vk::raii::PipelineCache& handle() const { return cache_; }
    bool loadedFromDisk() const { return loadedFromDisk_; }
    // Writes the cache atomically; also done by the destructor (errors there are reported, not thrown).
    void save() const;

private:
    vk::raii::PipelineCache cache_{nullptr};
    std::filesystem::path file_;
    bool loadedFromDisk_ = false;
};

class GraphicsPipeline {
public:
    GraphicsPipeline(const Context& context, const GraphicsPipelineDesc& desc,
                     const PipelineCache* cache = nullptr);

    const vk::raii::Pipeline& pipeline() const { return pipeline_; }
    const vk::raii::PipelineLayout& layout() const { return layout_; }
    void bind(const vk::raii::CommandBuffer& cmd) const;

private:
    vk::raii::DescriptorSetLayout setLayout_{nullptr};
    vk::raii::PipelineLayout layout_{nullptr};
    vk::raii::Pipeline pipeline_{nullptr};
};

} // namespace texgraph
