#include "technique_resources.hpp"

#include "shaders/technique_interface.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/shader_compiler.hpp"
#include "texgraph/texture_source_images.hpp"
#include "vulkan_state.hpp"

#include <algorithm>
#include <functional>

namespace texgraph {
namespace {

template <typename Key, typename Value>
Value* findByKey(std::vector<std::pair<Key, std::unique_ptr<Value>>>& entries, const Key& key) {
    const auto found =
        std::find_if(entries.begin(), entries.end(), [&](const auto& entry) { return entry.first == key; });
    return found == entries.end() ? nullptr : found->second.get();
}

std::string_view textureName(const TextureSource& source, std::string_view otherwise) {
    return source.kind == TextureSource::Kind::File || source.kind == TextureSource::Kind::Supplied
               ? std::string_view(source.path)
               : otherwise;
}

} // namespace

std::size_t PipelineKeyHash::operator()(const PipelineKey& key) const {
    // The fields that differ most between a renderer's pipelines; equal keys still compare whole.
    std::size_t hash = std::hash<const void*>{}(key.variant);
    const auto mix = [&](std::size_t value) {
        hash ^= value + 0x9e3779b97f4a7c15ull + (hash << 6) + (hash >> 2);
    };
    mix(static_cast<std::size_t>(key.colorFormat));
    mix(key.samples);
    mix(static_cast<std::size_t>(key.blend.enable) << 8 | static_cast<std::size_t>(key.blend.srcColor) << 4 |
        static_cast<std::size_t>(key.blend.dstColor));
    mix(static_cast<std::size_t>(key.depthTest.function) << 2 | std::size_t{key.depthTest.test} << 1 |
        std::size_t{key.depthTest.write});
    mix(std::size_t{key.mirrored} << 3 | std::size_t{key.alphaToCoverage} << 2 |
        static_cast<std::size_t>(key.cull));
    return hash;
}

const Texture& TechniqueRenderer::Resources::textureFor(const TextureSource& source,
                                                        const std::filesystem::path& baseDir) {
    const TextureKey key = keyOf(source, baseDir);
    if (Texture* found = findByKey(textures, key)) return *found;
    std::unique_ptr<Texture> texture;
    if (source.kind == TextureSource::Kind::Environment &&
        source.environment.map == EnvironmentMapKind::Cube) {
        const EnvironmentImages cube = environmentImagesOf(source, baseDir);
        texture = std::make_unique<Texture>(Texture::createCube(
            *context, std::span<const Image, 6>(cube.layers.data(), 6),
            {.baseFormat = source.baseFormat, .mipmaps = source.mipmaps, .name = "environment cube map"}));
    } else {
        const Image image = loadTextureSourceImage(source, baseDir, &supplied);
        texture = std::make_unique<Texture>(
            Texture::create2D(*context, image,
                              {.baseFormat = source.baseFormat,
                               .mipmaps = source.mipmaps,
                               .mipOptions = source.mipOptions,
                               .name = std::string(textureName(source, "procedural texture"))}));
    }
    ++counters.textures;
    return *textures.emplace_back(key, std::move(texture)).second;
}

const BumpTexture& TechniqueRenderer::Resources::bumpTextureFor(const BumpMapping& bump,
                                                                const std::filesystem::path& baseDir) {
    const TextureSource& source =
        bump.variant == BumpVariant::SuppliedNormalMap ? bump.normalMap : bump.height;
    const BumpKey key{.source = keyOf(source, baseDir),
                      .variant = bump.variant,
                      .storage = bump.storage,
                      .scale = bump.scale,
                      .normalMapUvLength = bump.normalMapUvLength,
                      .sampler = bump.sampler};
    if (BumpTexture* found = findByKey(bumpTextures, key)) return *found;
    const BumpMap map = makeBumpMap(bump, loadTextureSourceImage(source, baseDir, &supplied));
    auto texture = std::make_unique<BumpTexture>(
        BumpTexture{.texture = Texture::create2D(*context, map.image,
                                                 {.baseFormat = map.baseFormat,
                                                  .mipmaps = source.mipmaps,
                                                  .name = std::string(textureName(source, "bump map"))}),
                    .range = map.range});
    ++counters.textures;
    return *bumpTextures.emplace_back(key, std::move(texture)).second;
}

const ShaderVariant& TechniqueRenderer::Resources::variantFor(const GeneratedPass& generated) {
    const std::string& key = generated.key;
    if (auto found = variants.find(key); found != variants.end()) return *found->second;
    // The name only labels messages; the on-disk cache is keyed by the source itself.
    const std::string name = "technique-" + std::to_string(std::hash<std::string>{}(key) % 1000000007u);
    auto variant = std::make_unique<ShaderVariant>();
    auto compile = [&](const char* extension, ShaderStage stage, const std::string& source) {
        return shaders->compile({.file = name + extension, .stage = stage, .generatedSource = source}).spirv;
    };
    variant->vertex = compile(".vert", ShaderStage::Vertex, generated.vertexSource);
    if (!generated.tessEvaluationSource.empty()) {
        variant->tessControl = compile(".tesc", ShaderStage::TessControl, generated.tessControlSource);
        variant->tessEvaluation =
            compile(".tese", ShaderStage::TessEvaluation, generated.tessEvaluationSource);
    }
    variant->fragment = compile(".frag", ShaderStage::Fragment, generated.fragmentSource);
    ++counters.variants;
    return *variants.emplace(key, std::move(variant)).first->second;
}

const GraphicsPipeline& TechniqueRenderer::Resources::pipelineFor(const PipelineKey& key,
                                                                  const GeneratedPass& generated) {
    if (auto found = pipelines.find(key); found != pipelines.end()) return *found->second;
    const ShaderVariant& variant = *key.variant;
    std::vector<vk::DescriptorSetLayoutBinding> bindings;
    // Every graphics stage: with tessellation the evaluation shader reads the frame and pass blocks.
    const auto allGraphics = vk::ShaderStageFlagBits::eAllGraphics;
    for (std::uint32_t block = 0; block < 2; ++block)
        bindings.push_back({.binding = block,
                            .descriptorType = vk::DescriptorType::eUniformBuffer,
                            .descriptorCount = 1,
                            .stageFlags = allGraphics});
    const auto images = static_cast<std::uint32_t>(
        generated.unitSlots.size() + generated.reads.size() + (generated.readsBumpMap ? 1 : 0) +
        (generated.readsDisplacementMap ? 1 : 0) + (generated.readsImageLighting ? 2 : 0));
    for (std::uint32_t b = kFirstUnitBinding; b < kFirstUnitBinding + images; ++b)
        bindings.push_back({.binding = b,
                            .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                            .descriptorCount = 1,
                            .stageFlags = allGraphics}); // the evaluation shader reads the height
    const bool tessellates = !variant.tessEvaluation.empty();
    std::vector<ShaderStageCode> stages{{vk::ShaderStageFlagBits::eVertex, variant.vertex}};
    if (tessellates) {
        stages.push_back({vk::ShaderStageFlagBits::eTessellationControl, variant.tessControl});
        stages.push_back({vk::ShaderStageFlagBits::eTessellationEvaluation, variant.tessEvaluation});
    }
    stages.push_back({vk::ShaderStageFlagBits::eFragment, variant.fragment});
    const PassBlend& blend = key.blend;
    const GraphicsPipelineDesc desc{
        .stages = stages,
        .topology = tessellates ? vk::PrimitiveTopology::ePatchList : vk::PrimitiveTopology::eTriangleList,
        .patchControlPoints = tessellates ? 3u : 0u,
        // A cube face's eye space mirrors world space (cube_faces.hpp), which flips front faces; otherwise
        // the technique's choice, OpenGL's glCullFace.
        .cull = key.mirrored ? vk::CullModeFlags{} : toVk(key.cull),
        .depth = {.test = key.depthTest.test,
                  .write = key.depthTest.write,
                  .compare = toVk(key.depthTest.function)},
        .blend = {.enable = blend.enable,
                  .srcColor = toVk(blend.srcColor),
                  .dstColor = toVk(blend.dstColor),
                  .colorOp = toVk(blend.colorOp),
                  .srcAlpha = toVk(blend.srcAlpha),
                  .dstAlpha = toVk(blend.dstAlpha),
                  .alphaOp = toVk(blend.alphaOp)},
        .colorFormat = key.colorFormat,
        .depthFormat = key.depth ? std::optional(kDepthFormat) : std::nullopt,
        .samples = static_cast<vk::SampleCountFlagBits>(key.samples),
        .alphaToCoverage = key.alphaToCoverage,
        .bindings = bindings,
        .pushConstantBytes = sizeof(TechniqueDrawBlock),
        .vertexLocations = generated.vertexLocations,
        .dynamicBlendConstants = blend.usesConstant};
    auto pipeline = std::make_unique<GraphicsPipeline>(*context, desc, pipelineCache);
    ++counters.pipelines;
    return *pipelines.emplace(key, std::move(pipeline)).first->second;
}

const RenderTarget& TechniqueRenderer::Resources::intermediate(const IntermediateKey& key) {
    if (auto found = intermediates.find(key); found != intermediates.end()) return *found->second;
    const RenderTargetDesc desc{
        .width = key.width, .height = key.height, .format = key.format, .depth = !key.cube, .cube = key.cube};
    std::unique_ptr<RenderTarget> target;
    if (key.cube || key.slot == 0)
        target = std::make_unique<RenderTarget>(*context, desc);
    else {
        IntermediateKey owner = key;
        owner.slot = 0;
        target = std::make_unique<RenderTarget>(*context, desc, intermediate(owner));
    }
    ++counters.intermediates;
    return *intermediates.emplace(key, std::move(target)).first->second;
}

const GpuMesh& TechniqueRenderer::Resources::cubeCaptureBox() {
    if (!cubeBox) cubeBox = std::make_unique<GpuMesh>(*context, makeCubeCaptureBox());
    return *cubeBox;
}

} // namespace texgraph
