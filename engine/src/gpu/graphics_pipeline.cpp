#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_mesh.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/mesh.hpp"

namespace texgraph {

GraphicsPipeline::GraphicsPipeline(const Context& context, const GraphicsPipelineDesc& desc,
                                   const PipelineCache* cache) {
    const auto& device = context.device();
    if (desc.pushConstantBytes > context.capabilities().maxPushConstantsSize)
        throw Error("pipeline: " + std::to_string(desc.pushConstantBytes) +
                    " bytes of push constants exceed the "
                    "device's " +
                    std::to_string(context.capabilities().maxPushConstantsSize));
    setLayout_ = vk::raii::DescriptorSetLayout(
        device,
        vk::DescriptorSetLayoutCreateInfo{.flags = vk::DescriptorSetLayoutCreateFlagBits::ePushDescriptorKHR,
                                          .bindingCount = static_cast<std::uint32_t>(desc.bindings.size()),
                                          .pBindings = desc.bindings.data()});
    const vk::PushConstantRange pushRange{
        .stageFlags = vk::ShaderStageFlagBits::eAllGraphics, .offset = 0, .size = desc.pushConstantBytes};
    const vk::DescriptorSetLayout setLayout = *setLayout_;
    layout_ = vk::raii::PipelineLayout(
        device, vk::PipelineLayoutCreateInfo{.setLayoutCount = 1,
                                             .pSetLayouts = &setLayout,
                                             .pushConstantRangeCount = desc.pushConstantBytes ? 1u : 0u,
                                             .pPushConstantRanges = &pushRange});

    std::vector<vk::raii::ShaderModule> modules;
    std::vector<vk::PipelineShaderStageCreateInfo> stages;
    for (const auto& stage : desc.stages) {
        modules.emplace_back(
            device, vk::ShaderModuleCreateInfo{.codeSize = stage.spirv.size() * sizeof(std::uint32_t),
                                               .pCode = stage.spirv.data()});
        stages.push_back(vk::PipelineShaderStageCreateInfo{
            .stage = stage.stage, .module = *modules.back(), .pName = "main"});
    }

    const auto layout = vertexLayout();
    std::vector<vk::VertexInputAttributeDescription> attributes;
    for (std::uint32_t location : desc.vertexLocations) {
        if (location >= layout.attributes.size())
            throw Error("pipeline: vertex location " + std::to_string(location) +
                        " is not part of the vertex layout");
        attributes.push_back(layout.attributes[location]);
    }
    const vk::PipelineVertexInputStateCreateInfo vertexInput{
        .vertexBindingDescriptionCount = attributes.empty() ? 0u : 1u,
        .pVertexBindingDescriptions = &layout.binding,
        .vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size()),
        .pVertexAttributeDescriptions = attributes.data()};
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly{.topology = desc.topology};
    const vk::PipelineTessellationStateCreateInfo tessellation{.patchControlPoints = desc.patchControlPoints};
    const vk::PipelineViewportStateCreateInfo viewport{.viewportCount = 1, .scissorCount = 1};
    // The viewport is flipped (negative height), which turns the winding around: counter-clockwise in
    // object space stays the front face with FrontFace::eCounterClockwise.
    const vk::PipelineRasterizationStateCreateInfo raster{.polygonMode = desc.polygonMode,
                                                          .cullMode = desc.cull,
                                                          .frontFace = vk::FrontFace::eCounterClockwise,
                                                          .lineWidth = 1.0f};
    const vk::PipelineMultisampleStateCreateInfo multisample{.rasterizationSamples = desc.samples,
                                                             .alphaToCoverageEnable = desc.alphaToCoverage};
    const vk::PipelineDepthStencilStateCreateInfo depthStencil{.depthTestEnable = desc.depth.test,
                                                               .depthWriteEnable = desc.depth.write,
                                                               .depthCompareOp = desc.depth.compare};
    const vk::PipelineColorBlendAttachmentState blend{
        .blendEnable = desc.blend.enable,
        .srcColorBlendFactor = desc.blend.srcColor,
        .dstColorBlendFactor = desc.blend.dstColor,
        .colorBlendOp = desc.blend.colorOp,
        .srcAlphaBlendFactor = desc.blend.srcAlpha,
        .dstAlphaBlendFactor = desc.blend.dstAlpha,
        .alphaBlendOp = desc.blend.alphaOp,
        .colorWriteMask = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
                          vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA};
    const vk::PipelineColorBlendStateCreateInfo colorBlend{.attachmentCount = 1, .pAttachments = &blend};
    const vk::DynamicState dynamicStates[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor,
                                              vk::DynamicState::eBlendConstants};
    const vk::PipelineDynamicStateCreateInfo dynamic{.dynamicStateCount = desc.dynamicBlendConstants ? 3u : 2u,
                                                     .pDynamicStates = dynamicStates};
    const vk::PipelineRenderingCreateInfo rendering{.colorAttachmentCount = 1,
                                                    .pColorAttachmentFormats = &desc.colorFormat,
                                                    .depthAttachmentFormat =
                                                        desc.depthFormat.value_or(vk::Format::eUndefined)};
    const vk::GraphicsPipelineCreateInfo info{.pNext = &rendering,
                                              .stageCount = static_cast<std::uint32_t>(stages.size()),
                                              .pStages = stages.data(),
                                              .pVertexInputState = &vertexInput,
                                              .pInputAssemblyState = &inputAssembly,
                                              .pTessellationState =
                                                  desc.patchControlPoints ? &tessellation : nullptr,
                                              .pViewportState = &viewport,
                                              .pRasterizationState = &raster,
                                              .pMultisampleState = &multisample,
                                              .pDepthStencilState = &depthStencil,
                                              .pColorBlendState = &colorBlend,
                                              .pDynamicState = &dynamic,
                                              .layout = *layout_};
    pipeline_ = vk::raii::Pipeline(device, cache ? &cache->handle() : nullptr, info);
}

void GraphicsPipeline::bind(const vk::raii::CommandBuffer& cmd) const {
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
}

} // namespace texgraph
