#include "texgraph/gpu/view_renderer.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/shader_compiler.hpp"
#include "view/view_interface.hpp"
#include "view/view_textures.hpp"

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

namespace texgraph {
namespace {

constexpr std::uint32_t kFrameBinding = 0, kMaterialBinding = 1, kFirstSlotBinding = 2,
                        kEnvironmentBinding = 7, kAlbedoBinding = 8;

constexpr std::string_view kDebugNames[] = {"none",      "base-color", "normal", "metallic", "roughness",
                                            "occlusion", "emissive",   "uv0",    "uv1"};

ViewMaterialBlock materialBlock(const ViewMaterial& material) {
    ViewMaterialBlock block{};
    block.baseColorFactor = material.baseColorFactor;
    block.emissive = glm::vec4(material.emissiveFactor, 0.0f);
    block.factors = {material.metallicFactor, material.roughnessFactor, material.normalScale,
                     material.occlusionStrength};
    block.alpha = {material.alphaCutoff, 0.0f, 0.0f, 0.0f};
    for (int s = 0; s < kMaterialSlotCount; ++s) {
        const MaterialTexture& texture = material.textures[static_cast<std::size_t>(s)];
        block.texCoordSets[static_cast<std::size_t>(s / 4)][s % 4] = static_cast<float>(texture.texCoord);
        const glm::mat3& m = texture.transform; // glm: m[column][row]
        block.transforms[static_cast<std::size_t>(2 * s)] = {m[0][0], m[1][0], m[2][0], 0.0f};
        block.transforms[static_cast<std::size_t>(2 * s + 1)] = {m[0][1], m[1][1], m[2][1], 0.0f};
    }
    return block;
}

vk::DescriptorSetLayoutBinding binding(std::uint32_t index, vk::DescriptorType type,
                                       vk::ShaderStageFlags stages) {
    return {.binding = index, .descriptorType = type, .descriptorCount = 1, .stageFlags = stages};
}

} // namespace

std::string_view viewDebugName(ViewDebug view) {
    return kDebugNames[static_cast<std::size_t>(view)];
}

std::optional<ViewDebug> viewDebugFromName(std::string_view name) {
    for (const ViewDebug view : kViewDebugViews)
        if (viewDebugName(view) == name) return view;
    return std::nullopt;
}

ViewFrame orbitFrame(const ViewScene& scene, float aspect, float yawDegrees, float pitchDegrees,
                     float distance, glm::vec3 pan) {
    const glm::vec3 centre = 0.5f * (scene.boundsMin + scene.boundsMax) + pan;
    const glm::vec3 half = glm::max(0.5f * (scene.boundsMax - scene.boundsMin), glm::vec3(1e-6f));
    const float radius = glm::length(half);
    const float fovY = glm::radians(45.0f);
    const float tanY = std::tan(fovY / 2.0f), tanX = tanY * aspect;
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(std::clamp(pitchDegrees, -89.0f, 89.0f));
    const glm::vec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back));
    const glm::vec3 up = glm::cross(back, right);
    if (distance <= 0.0f) {
        // The nearest distance at which every corner of the bounds is inside both fields of view.
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 offset(corner & 1 ? half.x : -half.x, corner & 2 ? half.y : -half.y,
                                   corner & 4 ? half.z : -half.z);
            const float towardsCamera = glm::dot(offset, back);
            distance = std::max({distance, towardsCamera + std::abs(glm::dot(offset, right)) / tanX,
                                 towardsCamera + std::abs(glm::dot(offset, up)) / tanY});
        }
        distance *= 1.05f;
    }
    ViewFrame frame;
    frame.eye = centre + distance * back;
    frame.view = glm::lookAtRH(frame.eye, centre, up);
    // The scene lies within radius of the bounds' centre, which is |pan| from the point looked at.
    const float reach = 2.0f * radius + glm::length(pan);
    const float nearPlane = std::max(distance - reach, distance * 1e-3f);
    const float farPlane = distance + reach;
    frame.projection = glm::perspectiveRH_ZO(fovY, aspect, nearPlane, farPlane);
    return frame;
}

ViewFrame cameraFrame(const ViewCamera& camera, float aspect) {
    ViewFrame frame;
    frame.eye = glm::vec3(camera.world[3]);
    frame.view = glm::inverse(camera.world);
    if (camera.orthographic) {
        frame.projection =
            glm::orthoRH_ZO(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, camera.znear, camera.zfar);
    } else {
        const float farPlane = camera.zfar > 0.0f ? camera.zfar : camera.znear * 1e4f;
        frame.projection =
            glm::perspectiveRH_ZO(camera.yfovRadians, camera.aspectRatio > 0.0f ? camera.aspectRatio : aspect,
                                  camera.znear, farPlane);
    }
    return frame;
}

ViewRenderer::ViewRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                           const ViewScene& scene, const PrefilteredEnvironment& environment,
                           const PipelineCache* pipelineCache, const LoadProgressCallback& progress)
    : context_(&context), shaders_(&shaders), samplers_(&samplers), pipelineCache_(pipelineCache),
      scene_(&scene) {
    analyses_[static_cast<std::size_t>(ViewShading::Pbr)] = analyseViewScene(scene, ViewShading::Pbr);
    analyses_[static_cast<std::size_t>(ViewShading::Classic)] = analyseViewScene(scene, ViewShading::Classic);
    const ViewAnalysis& analysis = analyses_[0];

    for (const auto& primitive : scene.primitives) {
        meshes_.push_back(std::make_unique<GpuMesh>(context, primitive.mesh));
        ++stats_.meshesUploaded;
    }
    // Each image once per colour space a drawn variant reads it in, with a mip chain only where a sampler
    // filters between levels.
    std::vector<ViewImageUse> uses;
    for (std::size_t i = 0; i < scene.images.size(); ++i)
        for (const ColorSpace space : {ColorSpace::Srgb, ColorSpace::Linear})
            if (space == ColorSpace::Srgb ? analysis.imagesAsColor[i] : analysis.imagesAsData[i])
                uses.push_back(
                    {.image = static_cast<int>(i), .space = space, .mipmaps = analysis.imagesMipmapped[i]});
    ViewTextures textures = uploadViewImages(context, scene, uses, progress);
    for (std::size_t u = 0; u < uses.size(); ++u)
        images_.emplace(std::pair(uses[u].image, uses[u].space), std::move(textures.textures[u]));
    stats_.texturesUploaded = static_cast<int>(uses.size());
    stats_.levelsUploaded = textures.levels;
    lighting_.emplace(context, environment);

    const vk::DeviceSize alignment =
        context.physicalDevice().getProperties().limits.minUniformBufferOffsetAlignment;
    materialStride_ = (sizeof(ViewMaterialBlock) + alignment - 1) / alignment * alignment;
    std::vector<std::byte> bytes((scene.materials.size() + 1) * materialStride_);
    for (std::size_t m = 0; m <= scene.materials.size(); ++m) {
        const ViewMaterial& material = m < scene.materials.size() ? scene.materials[m] : scene.materialOf({});
        const ViewMaterialBlock block = materialBlock(material);
        std::memcpy(bytes.data() + m * materialStride_, &block, sizeof block);
    }
    materials_ = GpuBuffer::withData(context, bytes, vk::BufferUsageFlagBits::eUniformBuffer);
    frameBlock_ =
        GpuBuffer::create(context, sizeof(ViewFrameBlock), vk::BufferUsageFlagBits::eUniformBuffer, true);
}

ViewRenderer::~ViewRenderer() = default;

const ViewAnalysis& ViewRenderer::analysis(ViewShading shading) const {
    return analyses_[static_cast<std::size_t>(shading)];
}

const Texture* ViewRenderer::textureFor(int texture, MaterialSlot slot) const {
    const int image = scene_->textures[static_cast<std::size_t>(texture)].image;
    const auto found = images_.find({image, materialSlotColorSpace(slot)});
    if (found == images_.end())
        throw Error("ViewRenderer: texture " + std::to_string(texture) + " was not uploaded");
    return &found->second;
}

const GraphicsPipeline& ViewRenderer::pipelineFor(const PipelineKey& key) {
    if (auto found = pipelines_.find(key); found != pipelines_.end()) return *found->second;
    const auto vertex = shaders_->compile({.file = "view.vert", .stage = ShaderStage::Vertex});
    const auto fragment = shaders_->compile(
        {.file = "view.frag", .stage = ShaderStage::Fragment, .defines = viewVariantDefines(key.variant)});
    const auto both = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
    const auto fragmentOnly = vk::ShaderStageFlags(vk::ShaderStageFlagBits::eFragment);
    std::vector<vk::DescriptorSetLayoutBinding> bindings{
        binding(kFrameBinding, vk::DescriptorType::eUniformBuffer, both),
        binding(kMaterialBinding, vk::DescriptorType::eUniformBuffer, fragmentOnly)};
    for (int s = 0; s < kMaterialSlotCount; ++s)
        if (key.variant.textures[static_cast<std::size_t>(s)])
            bindings.push_back(binding(kFirstSlotBinding + static_cast<std::uint32_t>(s),
                                       vk::DescriptorType::eCombinedImageSampler, fragmentOnly));
    if (!key.variant.unlit)
        bindings.push_back(
            binding(kEnvironmentBinding, vk::DescriptorType::eCombinedImageSampler, fragmentOnly));
    if (!key.variant.unlit && key.variant.shading == ViewShading::Pbr)
        bindings.push_back(binding(kAlbedoBinding, vk::DescriptorType::eCombinedImageSampler, fragmentOnly));
    const bool blend = key.variant.alphaMode == AlphaMode::Blend;
    GraphicsPipelineDesc desc{.stages = {{vk::ShaderStageFlagBits::eVertex, vertex.spirv},
                                         {vk::ShaderStageFlagBits::eFragment, fragment.spirv}},
                              .cull = key.variant.doubleSided ? vk::CullModeFlagBits::eNone
                                                              : vk::CullModeFlagBits::eBack,
                              .depth = {.test = true, .write = !blend},
                              .blend = blend ? BlendState{.enable = true,
                                                          .srcColor = vk::BlendFactor::eSrcAlpha,
                                                          .dstColor = vk::BlendFactor::eOneMinusSrcAlpha,
                                                          .srcAlpha = vk::BlendFactor::eOne,
                                                          .dstAlpha = vk::BlendFactor::eOneMinusSrcAlpha}
                                             : BlendState{},
                              .colorFormat = key.color,
                              .depthFormat = kDepthFormat,
                              .samples = key.samples,
                              .bindings = std::move(bindings),
                              .pushConstantBytes = sizeof(ViewDrawBlock),
                              .vertexLocations = {0, 1, 2, 3, 4, 5}};
    auto pipeline = std::make_unique<GraphicsPipeline>(*context_, desc, pipelineCache_);
    ++stats_.pipelinesBuilt;
    return *pipelines_.emplace(key, std::move(pipeline)).first->second;
}

void ViewRenderer::prepare(const RenderTarget& target, ViewShading shading) {
    for (const auto& variant : analysis(shading).variants)
        (void)pipelineFor({variant.key, target.colorFormat(), target.sampleCount()});
}

void ViewRenderer::render(const RenderTarget& target, const ViewFrame& frame, const ViewSettings& settings,
                          GpuTimer* timer) {
    prepare(target, settings.shading); // compile before recording: an error cannot leave a half-recorded pass
    context_->submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        std::uint32_t scope = 0;
        if (timer) {
            timer->reset(cmd);
            scope = timer->begin(cmd, "view");
        }
        record(cmd, target, frame, settings);
        if (timer) timer->end(cmd, scope);
    });
}

void ViewRenderer::record(const vk::raii::CommandBuffer& cmd, const RenderTarget& target,
                          const ViewFrame& frame, const ViewSettings& settings) {
    if (!target.desc().depth) throw Error("ViewRenderer: the target needs a depth attachment");
    const ViewAnalysis& analysis = this->analysis(settings.shading);
    ViewFrameBlock block{};
    block.viewProjection = frame.projection * frame.view;
    block.eyePosition = glm::vec4(frame.eye, 1.0f);
    for (std::size_t i = 0; i < 9; ++i)
        block.irradiance[i] = glm::vec4(lighting_->irradiance()[i], 0.0f);
    block.lightDirection = glm::vec4(glm::normalize(settings.lightDirection), 0.0f);
    block.lightColor = glm::vec4(settings.lightColor, 1.0f);
    block.ambientColor = glm::vec4(settings.ambient, 1.0f);
    block.params = {static_cast<float>(lighting_->levelCount() - 1), settings.exposure,
                    static_cast<float>(static_cast<int>(settings.debug)), 0.0f};
    std::memcpy(frameBlock_.mapped, &block, sizeof block);

    // Opaque and masked first in scene order; blended ones after, farthest first (by their bounds' centre).
    std::vector<int> order, blended;
    for (int p = 0; p < static_cast<int>(scene_->primitives.size()); ++p)
        (analysis.keyOf(static_cast<std::size_t>(p)).alphaMode == AlphaMode::Blend ? blended : order)
            .push_back(p);
    scene_->sortBackToFront(blended, frame.view);
    order.insert(order.end(), blended.begin(), blended.end());

    const vk::Sampler environmentSampler = *samplers_->get(SamplerDesc::trilinear(Wrap::ClampToEdge));
    const vk::Sampler tableSampler = *samplers_->get(SamplerDesc::bilinear(Wrap::ClampToEdge));
    target.beginRendering(cmd, 0, settings.clearColor);
    for (const int p : order) {
        const ViewPrimitive& primitive = scene_->primitives[static_cast<std::size_t>(p)];
        const ViewVariantKey& key = analysis.keyOf(static_cast<std::size_t>(p));
        const GraphicsPipeline& pipeline = pipelineFor({key, target.colorFormat(), target.sampleCount()});
        pipeline.bind(cmd);
        const std::size_t materialIndex =
            primitive.material >= 0 ? static_cast<std::size_t>(primitive.material) : scene_->materials.size();
        const ViewMaterial& material = scene_->materialOf(primitive);
        const vk::DescriptorBufferInfo frameInfo{
            .buffer = *frameBlock_.buffer, .offset = 0, .range = sizeof(ViewFrameBlock)};
        const vk::DescriptorBufferInfo materialInfo{.buffer = *materials_.buffer,
                                                    .offset = materialIndex * materialStride_,
                                                    .range = sizeof(ViewMaterialBlock)};
        std::vector<vk::DescriptorImageInfo> images;
        std::vector<std::uint32_t> imageBindings;
        images.reserve(kMaterialSlotCount + 2);
        for (int s = 0; s < kMaterialSlotCount; ++s) {
            if (!key.textures[static_cast<std::size_t>(s)]) continue;
            const MaterialTexture& slot = material.textures[static_cast<std::size_t>(s)];
            const Texture* texture = textureFor(slot.texture, static_cast<MaterialSlot>(s));
            images.push_back(
                {.sampler = *samplers_->get(scene_->textures[static_cast<std::size_t>(slot.texture)].sampler),
                 .imageView = *texture->view(),
                 .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
            imageBindings.push_back(kFirstSlotBinding + static_cast<std::uint32_t>(s));
        }
        if (!key.unlit) {
            images.push_back({.sampler = environmentSampler,
                              .imageView = *lighting_->prefiltered().view(),
                              .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
            imageBindings.push_back(kEnvironmentBinding);
        }
        if (!key.unlit && key.shading == ViewShading::Pbr) {
            images.push_back({.sampler = tableSampler,
                              .imageView = *lighting_->albedoTable().view(),
                              .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
            imageBindings.push_back(kAlbedoBinding);
        }
        std::vector<vk::WriteDescriptorSet> writes{{.dstBinding = kFrameBinding,
                                                    .descriptorCount = 1,
                                                    .descriptorType = vk::DescriptorType::eUniformBuffer,
                                                    .pBufferInfo = &frameInfo},
                                                   {.dstBinding = kMaterialBinding,
                                                    .descriptorCount = 1,
                                                    .descriptorType = vk::DescriptorType::eUniformBuffer,
                                                    .pBufferInfo = &materialInfo}};
        for (std::size_t i = 0; i < images.size(); ++i)
            writes.push_back({.dstBinding = imageBindings[i],
                              .descriptorCount = 1,
                              .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                              .pImageInfo = &images[i]});
        cmd.pushDescriptorSetKHR(vk::PipelineBindPoint::eGraphics, *pipeline.layout(), 0, writes);
        cmd.pushConstants<ViewDrawBlock>(*pipeline.layout(), vk::ShaderStageFlagBits::eAllGraphics, 0,
                                         ViewDrawBlock{.model = primitive.world});
        meshes_[static_cast<std::size_t>(p)]->draw(cmd);
    }
    target.endRendering(cmd, 0);
}

} // namespace texgraph
