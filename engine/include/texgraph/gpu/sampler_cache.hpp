// Vulkan samplers made once per distinct SamplerDesc and shared: a scene with a hundred textures and three
// sampling settings holds three samplers.
#pragma once

#include "texgraph/sampler_desc.hpp"

#include <memory>
#include <unordered_map>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

class SamplerCache {
public:
    explicit SamplerCache(const Context& context) : context_(&context) {}

    // The sampler for `desc`; throws texgraph::Error for a description the device cannot honour (anisotropy
    // above its limit, a border colour without VK_EXT_custom_border_color, minLod > maxLod).
    const vk::raii::Sampler& get(const SamplerDesc& desc);
    std::size_t size() const { return samplers_.size(); }
    // Destroys every sampler (references handed out dangle).
    void clear() { samplers_.clear(); }

private:
    struct DescHash {
        std::size_t operator()(const SamplerDesc& desc) const { return hashSamplerDesc(desc); }
    };
    const Context* context_;
    // unique_ptr: references handed out stay valid when the map rehashes.
    std::unordered_map<SamplerDesc, std::unique_ptr<vk::raii::Sampler>, DescHash> samplers_;
};

} // namespace texgraph
