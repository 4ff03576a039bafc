#include "texgraph/gpu/gpu_environment.hpp"

#include "texgraph/cube_faces.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/shader_compiler.hpp"

#include <algorithm>
#include <string>

namespace texgraph {

namespace {

// The mirror of environment_convert.frag's ConvertBlock (vec4 members only: std140 needs no padding).
struct ConvertBlock {
    glm::vec4 weights{0.0f};
    glm::vec4 probes[4]{};
    glm::vec4 target{0.0f};
    glm::vec4 boxMin{0.0f}, boxMax{0.0f};
    glm::vec4 faceMajor{0.0f}, faceS{0.0f}, faceT{0.0f};
    glm::ivec4 layout{0};
};
static_assert(sizeof(ConvertBlock) == 16 * 12);

constexpr std::uint32_t kSourceSlots = 4;

int kindIndex(EnvironmentMapKind kind) {
    return static_cast<int>(kind);
}

} // namespace

GpuEnvironment::GpuEnvironment(const Context& context, EnvironmentMapKind kind, int size, TargetFormat format)
    : kind_(kind), size_(size) {
    if (size < 1 || size > 8192)
        throw Error("environment map: size " + std::to_string(size) + " out of 1 to 8192");
    const glm::ivec2 extent = environmentLayerSize(kind, size);
    if (kind == EnvironmentMapKind::Cube) {
        targets_.push_back(std::make_unique<RenderTarget>(
            context, RenderTargetDesc{.width = static_cast<std::uint32_t>(size),
                                      .height = static_cast<std::uint32_t>(size),
                                      .format = format,
                                      .depth = true,
                                      .cube = true}));
        return;
    }
    for (int layer = 0; layer < environmentLayerCount(kind); ++layer)
        targets_.push_back(std::make_unique<RenderTarget>(
            context, RenderTargetDesc{.width = static_cast<std::uint32_t>(extent.x),
                                      .height = static_cast<std::uint32_t>(extent.y),
                                      .format = format,
                                      .depth = false}));
}

const RenderTarget& GpuEnvironment::target(int layer) const {
    return *targets_.at(kind_ == EnvironmentMapKind::Cube ? 0 : static_cast<std::size_t>(layer));
}

EnvironmentView GpuEnvironment::view() const {
    EnvironmentView view{.kind = kind_, .layers = {}};
    for (const auto& target : targets_)
        view.layers.push_back(*target->sampledView());
    return view;
}

EnvironmentImages GpuEnvironment::readback(const Context& context) const {
    EnvironmentImages map{.kind = kind_, .layers = {}};
    for (int layer = 0; layer < environmentLayerCount(kind_); ++layer) {
        const bool cube = kind_ == EnvironmentMapKind::Cube;
        Image image =
            texgraph::readback(context, target(layer), cube ? static_cast<std::uint32_t>(layer) : 0u);
        image.precision = Precision::F32; // the values are the target's; only the label says float
        map.layers.push_back(std::move(image));
    }
    return map;
}

EnvironmentTextures::EnvironmentTextures(const Context& context, const EnvironmentImages& map)
    : kind_(map.kind) {
    if (static_cast<int>(map.layers.size()) != environmentLayerCount(map.kind))
        throw Error("environment map: " + std::string(environmentMapKindName(map.kind)) + " needs " +
                    std::to_string(environmentLayerCount(map.kind)) + " layers, not " +
                    std::to_string(map.layers.size()));
    const TextureDesc desc{.baseFormat = BaseFormat::Rgba, .mipmaps = false, .name = "environment map"};
    if (map.kind == EnvironmentMapKind::Cube)
        textures_.push_back(
            Texture::createCube(context, std::span<const Image, 6>(map.layers.data(), 6), desc));
    else
        for (const Image& layer : map.layers)
            textures_.push_back(Texture::create2D(context, layer, desc));
}

EnvironmentView EnvironmentTextures::view() const {
    EnvironmentView view{.kind = kind_, .layers = {}};
    for (const Texture& texture : textures_)
        view.layers.push_back(*texture.view());
    return view;
}

EnvironmentConverter::EnvironmentConverter(const Context& context, ShaderCompiler& shaders,
                                           SamplerCache& samplers)
    : context_(&context), shaders_(&shaders), samplers_(&samplers) {}

EnvironmentConverter::~EnvironmentConverter() = default;

const GraphicsPipeline& EnvironmentConverter::pipelineFor(EnvironmentMapKind from, EnvironmentMapKind to,
                                                          const RenderTarget& target) {
    const std::string key = std::to_string(kindIndex(from)) + "|" + std::to_string(kindIndex(to)) + "|" +
                            std::to_string(static_cast<int>(target.colorFormat()));
    if (auto found = pipelines_.find(key); found != pipelines_.end()) return *found->second;
    const std::vector<ShaderDefine> defines{{"FROM_KIND", std::to_string(kindIndex(from))},
                                            {"TO_KIND", std::to_string(kindIndex(to))}};
    const auto vertex =
        shaders_->compile({.file = "full_screen_triangle.vert", .stage = ShaderStage::Vertex});
    const auto fragment = shaders_->compile(
        {.file = "environment_convert.frag", .stage = ShaderStage::Fragment, .defines = defines});
    const auto fragmentStage = vk::ShaderStageFlagBits::eFragment;
    std::vector<vk::DescriptorSetLayoutBinding> bindings{
        {.binding = 0,
         .descriptorType = vk::DescriptorType::eUniformBuffer,
         .descriptorCount = 1,
         .stageFlags = fragmentStage},
        {.binding = 1,
         .descriptorType = vk::DescriptorType::eCombinedImageSampler,
         .descriptorCount = kSourceSlots,
         .stageFlags = fragmentStage}};
    if (from != EnvironmentMapKind::Cube)
        bindings.push_back({.binding = 1 + kSourceSlots,
                            .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                            .descriptorCount = kSourceSlots,
                            .stageFlags = fragmentStage});
    const GraphicsPipelineDesc desc{
        .stages = {{vk::ShaderStageFlagBits::eVertex, vertex.spirv}, {fragmentStage, fragment.spirv}},
        .cull = vk::CullModeFlags{},
        .depth = {.test = false, .write = false},
        .colorFormat = target.colorFormat(),
        .depthFormat = target.desc().depth ? std::optional(kDepthFormat) : std::nullopt,
        .bindings = bindings,
        .vertexLocations = {}};
    auto pipeline = std::make_unique<GraphicsPipeline>(*context_, desc);
    return *pipelines_.emplace(key, std::move(pipeline)).first->second;
}

void EnvironmentConverter::convert(const EnvironmentView& source, const GpuEnvironment& destination,
                                   int samples) {
    blend({.sources = {source}, .weights = {1.0f}, .warp = std::nullopt}, destination, samples);
}

void EnvironmentConverter::blend(const EnvironmentBlend& blend, const GpuEnvironment& destination,
                                 int samples) {
    if (blend.sources.empty() || blend.sources.size() > kSourceSlots ||
        blend.weights.size() != blend.sources.size())
        throw Error("environment blend: 1 to 4 sources, each with a weight");
    const EnvironmentMapKind from = blend.sources.front().kind;
    for (const auto& source : blend.sources)
        if (source.kind != from || static_cast<int>(source.layers.size()) !=
                                       (from == EnvironmentMapKind::Cube ? 1 : environmentLayerCount(from)))
            throw Error("environment blend: every source must be one complete map of one kind");
    if (samples < 1 || samples > 8) throw Error("environment conversion: 1 to 8 samples per texel side");

    // Bilinear, seamless across cube faces (the device's cube sampling), wrapping in lat/long's azimuth.
    SamplerDesc samplerDesc = SamplerDesc::bilinear(Wrap::ClampToEdge);
    if (from == EnvironmentMapKind::LatLong) samplerDesc.wrapU = Wrap::Repeat;
    const vk::Sampler sampler = *samplers_->get(samplerDesc);

    // Unused slots repeat source 0 with weight 0: every binding holds a valid image.
    std::vector<vk::DescriptorImageInfo> front, back;
    for (std::uint32_t i = 0; i < kSourceSlots; ++i) {
        const EnvironmentView& source = blend.sources[std::min<std::size_t>(i, blend.sources.size() - 1)];
        front.push_back({.sampler = sampler,
                         .imageView = source.layers[0],
                         .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
        back.push_back({.sampler = sampler,
                        .imageView = source.layers.size() > 1 ? source.layers[1] : source.layers[0],
                        .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
    }

    const EnvironmentMapKind to = destination.kind();
    const int layers = environmentLayerCount(to);
    const glm::ivec2 extent = environmentLayerSize(to, destination.size());
    std::vector<GpuBuffer> uniforms;
    for (int layer = 0; layer < layers; ++layer) {
        ConvertBlock block;
        for (std::size_t i = 0; i < blend.weights.size(); ++i)
            block.weights[static_cast<int>(i)] = blend.weights[i];
        if (blend.warp) {
            for (std::size_t i = 0; i < 4; ++i)
                block.probes[i] = glm::vec4(blend.warp->probes[i], 1.0f);
            block.target = glm::vec4(blend.warp->target, 1.0f);
            block.boxMin = glm::vec4(blend.warp->boxMin, 0.0f);
            block.boxMax = glm::vec4(blend.warp->boxMax, 0.0f);
        }
        if (to == EnvironmentMapKind::Cube) {
            const auto& axes = cubeFaceAxes()[static_cast<std::size_t>(layer)];
            block.faceMajor = glm::vec4(glm::vec3(axes.major), 0.0f);
            block.faceS = glm::vec4(glm::vec3(axes.s), 0.0f);
            block.faceT = glm::vec4(glm::vec3(axes.t), 0.0f);
        }
        block.layout = glm::ivec4(layer, samples, extent.x, extent.y);
        uniforms.push_back(GpuBuffer::withData(*context_, std::as_bytes(std::span(&block, 1)),
                                               vk::BufferUsageFlagBits::eUniformBuffer));
    }
    const GraphicsPipeline& pipeline = pipelineFor(from, to, destination.target(0));

    context_->submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        for (int layer = 0; layer < layers; ++layer) {
            const bool cube = to == EnvironmentMapKind::Cube;
            const RenderTarget& target = destination.target(layer);
            const auto attachmentLayer = cube ? static_cast<std::uint32_t>(layer) : 0u;
            target.beginRendering(cmd, attachmentLayer, {0.0f, 0.0f, 0.0f, 0.0f});
            pipeline.bind(cmd);
            const vk::DescriptorBufferInfo info{.buffer = *uniforms[static_cast<std::size_t>(layer)].buffer,
                                                .range = sizeof(ConvertBlock)};
            std::vector<vk::WriteDescriptorSet> writes{
                {.dstBinding = 0,
                 .descriptorCount = 1,
                 .descriptorType = vk::DescriptorType::eUniformBuffer,
                 .pBufferInfo = &info},
                {.dstBinding = 1,
                 .descriptorCount = kSourceSlots,
                 .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                 .pImageInfo = front.data()}};
            if (from != EnvironmentMapKind::Cube)
                writes.push_back({.dstBinding = 1 + kSourceSlots,
                                  .descriptorCount = kSourceSlots,
                                  .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                  .pImageInfo = back.data()});
            cmd.pushDescriptorSetKHR(vk::PipelineBindPoint::eGraphics, *pipeline.layout(), 0, writes);
            cmd.draw(3, 1, 0, 0);
            target.endRendering(cmd, attachmentLayer);
        }
    });
}

} // namespace texgraph
