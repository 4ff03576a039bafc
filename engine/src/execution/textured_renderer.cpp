#include "texgraph/gpu/textured_renderer.hpp"

#include "execution/scene_interface.hpp"
#include "shaders/renderer_shaders.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/shader_compiler.hpp"

#include <cstring>

namespace texgraph {

TexturedRenderer::TexturedRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                                   const PipelineCache* pipelineCache)
    : context_(&context), shaders_(&shaders), samplers_(&samplers), pipelineCache_(pipelineCache) {}

TexturedRenderer::~TexturedRenderer() = default;

const GraphicsPipeline& TexturedRenderer::pipelineFor(const PipelineKey& key) {
    if (auto found = pipelines_.find(key); found != pipelines_.end()) return *found->second;
    const auto vertex = shaders_->compile(texturedVertexRequest());
    const auto fragment = shaders_->compile(texturedFragmentRequest(key.lit));
    GraphicsPipelineDesc desc{
        .stages = {{vk::ShaderStageFlagBits::eVertex, vertex.spirv},
                   {vk::ShaderStageFlagBits::eFragment, fragment.spirv}},
        .depth = {.test = key.depth, .write = key.depth},
        .colorFormat = key.color,
        .depthFormat = key.depth ? std::optional(kDepthFormat) : std::nullopt,
        .samples = key.samples,
        .bindings = {{.binding = 0,
                      .descriptorType = vk::DescriptorType::eUniformBuffer,
                      .descriptorCount = 1,
                      .stageFlags = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment},
                     {.binding = 1,
                      .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                      .descriptorCount = 1,
                      .stageFlags = vk::ShaderStageFlagBits::eFragment}},
        .pushConstantBytes = sizeof(DrawBlock),
        .vertexLocations = {0, 1, 3}}; // mesh.vert reads position, normal and uv0
    auto pipeline = std::make_unique<GraphicsPipeline>(*context_, desc, pipelineCache_);
    return *pipelines_.emplace(key, std::move(pipeline)).first->second;
}

void TexturedRenderer::render(const RenderTarget& target, const TexturedScene& scene,
                              std::span<const TexturedDraw> draws, GpuTimer* timer) {
    const auto& desc = target.desc();
    const SceneBlock sceneBlock{.viewProjection = scene.camera.viewProjection(
                                    static_cast<float>(desc.width) / static_cast<float>(desc.height)),
                                .eyePosition = glm::vec4(scene.camera.eye, 1.0f),
                                .lightDirection = glm::vec4(glm::normalize(scene.light.towardsLight), 0.0f),
                                .lightColor = glm::vec4(scene.light.color, 1.0f),
                                .ambientColor = glm::vec4(scene.light.ambient, 1.0f)};
    const auto uniforms = GpuBuffer::withData(*context_, std::as_bytes(std::span(&sceneBlock, 1)),
                                              vk::BufferUsageFlagBits::eUniformBuffer);

    // Resolve pipelines and samplers before recording, so that a compile error cannot leave a half-recorded
    // pass.
    std::vector<const GraphicsPipeline*> pipelines;
    std::vector<vk::Sampler> samplers;
    for (const auto& draw : draws) {
        if (!draw.mesh || !draw.texture) throw Error("TexturedRenderer: a draw without a mesh or texture");
        pipelines.push_back(&pipelineFor({target.colorFormat(), target.sampleCount(), desc.depth, draw.lit}));
        // The border as OpenGL converts it to the texture's base format, in the channels its view reads.
        SamplerDesc sampler = draw.sampler;
        sampler.borderColor = draw.texture->borderColorForView(sampler.borderColor);
        samplers.push_back(*samplers_->get(sampler));
    }

    context_->submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        std::uint32_t scope = 0;
        if (timer) {
            timer->reset(cmd);
            scope = timer->begin(cmd, "textured");
        }
        target.beginRendering(cmd, 0, scene.clearColor);
        for (std::size_t i = 0; i < draws.size(); ++i) {
            const auto& draw = draws[i];
            const auto& pipeline = *pipelines[i];
            pipeline.bind(cmd);
            const vk::DescriptorBufferInfo uniformInfo{
                .buffer = *uniforms.buffer, .offset = 0, .range = sizeof(SceneBlock)};
            const vk::DescriptorImageInfo imageInfo{.sampler = samplers[i],
                                                    .imageView = *draw.texture->view(),
                                                    .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
            const vk::WriteDescriptorSet writes[] = {
                {.dstBinding = 0,
                 .descriptorCount = 1,
                 .descriptorType = vk::DescriptorType::eUniformBuffer,
                 .pBufferInfo = &uniformInfo},
                {.dstBinding = 1,
                 .descriptorCount = 1,
                 .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                 .pImageInfo = &imageInfo}};
            cmd.pushDescriptorSetKHR(vk::PipelineBindPoint::eGraphics, *pipeline.layout(), 0, writes);
            const DrawBlock block{.model = draw.model,
                                  .uvTransform = glm::vec4(draw.uvScale, draw.uvOffset),
                                  .material = glm::vec4(draw.specular, draw.shininess, 0.0f, 0.0f)};
            cmd.pushConstants<DrawBlock>(*pipeline.layout(), vk::ShaderStageFlagBits::eAllGraphics, 0, block);
            draw.mesh->draw(cmd);
        }
        target.endRendering(cmd, 0);
        if (timer) timer->end(cmd, scope);
    });
}

} // namespace texgraph
