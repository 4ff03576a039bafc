// The tone curve's pass: full_screen_triangle.vert and tone_map.frag, one pipeline per curve and format.
#include "texgraph/gpu/tone_map_pass.hpp"

#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/shader_compiler.hpp"

#include <string>

namespace texgraph {

ToneMapPass::ToneMapPass(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers)
    : context_(&context), shaders_(&shaders), samplers_(&samplers) {}

ToneMapPass::~ToneMapPass() = default;

void ToneMapPass::prepare(ToneMapper mapper, const RenderTarget& picture) {
    const int curve = toneMapperInfo(mapper).glslIndex;
    const auto key = std::pair(curve, static_cast<int>(picture.colorFormat()));
    if (pipelines_.count(key)) return;
    const auto vertex =
        shaders_->compile({.file = "full_screen_triangle.vert", .stage = ShaderStage::Vertex});
    const auto fragment = shaders_->compile({.file = "tone_map.frag",
                                             .stage = ShaderStage::Fragment,
                                             .defines = {{"TONE_MAPPER", std::to_string(curve)}}});
    const auto fragmentStage = vk::ShaderStageFlagBits::eFragment;
    const GraphicsPipelineDesc desc{
        .stages = {{vk::ShaderStageFlagBits::eVertex, vertex.spirv}, {fragmentStage, fragment.spirv}},
        .cull = vk::CullModeFlags{},
        .depth = {.test = false, .write = false},
        .colorFormat = picture.colorFormat(),
        .depthFormat = picture.desc().depth ? std::optional(kDepthFormat) : std::nullopt,
        .samples = picture.sampleCount(),
        .bindings = {{.binding = 0,
                      .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                      .descriptorCount = 1,
                      .stageFlags = fragmentStage}},
        .vertexLocations = {}};
    pipelines_.emplace(key, std::make_unique<GraphicsPipeline>(*context_, desc));
}

void ToneMapPass::record(const vk::raii::CommandBuffer& cmd, const RenderTarget& scene,
                         const RenderTarget& picture, ToneMapper mapper) {
    prepare(mapper, picture);
    const GraphicsPipeline& pipeline =
        *pipelines_.at(std::pair(toneMapperInfo(mapper).glslIndex, static_cast<int>(picture.colorFormat())));
    const vk::DescriptorImageInfo image{.sampler = *samplers_->get(SamplerDesc::nearest(Wrap::ClampToEdge)),
                                        .imageView = *scene.sampledView(),
                                        .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    picture.beginRendering(cmd, 0, {0.0f, 0.0f, 0.0f, 1.0f});
    pipeline.bind(cmd);
    cmd.pushDescriptorSetKHR(
        vk::PipelineBindPoint::eGraphics, *pipeline.layout(), 0,
        vk::WriteDescriptorSet{.dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                               .pImageInfo = &image});
    cmd.draw(3, 1, 0, 0);
    picture.endRendering(cmd, 0);
}

} // namespace texgraph
