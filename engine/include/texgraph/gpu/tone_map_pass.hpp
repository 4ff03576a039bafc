// The tone curve as a pass (tone_map.hpp): one triangle over the picture that reads the scene's float
// target pixel for pixel and writes the curve of it. A pipeline per curve and picture format, made when
// first asked for.
#pragma once

#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/tone_map.hpp"

#include <map>
#include <memory>
#include <utility>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;
class RenderTarget;
class SamplerCache;
class ShaderCompiler;

class ToneMapPass {
public:
    ToneMapPass(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers);
    ~ToneMapPass();
    ToneMapPass(ToneMapPass&&) noexcept = default;
    ToneMapPass& operator=(ToneMapPass&&) noexcept = delete;

    // Compiles what record() needs for `mapper` onto targets like `picture`.
    void prepare(ToneMapper mapper, const RenderTarget& picture);
    // Records the curve of `scene` (its rendering ended: ready to be sampled, the picture's size) into
    // `picture`, whose colour is replaced.
    void record(const vk::raii::CommandBuffer& cmd, const RenderTarget& scene, const RenderTarget& picture,
                ToneMapper mapper);

private:
    const Context* context_;
    ShaderCompiler* shaders_;
    SamplerCache* samplers_;
    std::map<std::pair<int, int>, std::unique_ptr<GraphicsPipeline>> pipelines_; // (curve, format)
};

} // namespace texgraph
