// What a technique renderer makes once and shares between every plan it prepares: textures, shader
// variants, pipelines and intermediate targets, each found by a key struct of what it depends on, and the
// command buffer every frame is recorded into.
#pragma once

#include "frame_commands.hpp"
#include "shaders/shader_generator.hpp"
#include "texgraph/gpu/gpu_mesh.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/texture_source_images.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

namespace texgraph {

class Context;
class PipelineCache;
class SamplerCache;
class ShaderCompiler;

struct TextureKey {
    TextureSource source;
    std::filesystem::path baseDir;
    bool operator==(const TextureKey&) const = default;
};

// Everything a bump map depends on: the height (or supplied normal map) and how it becomes the variant's map.
struct BumpKey {
    TextureKey source;
    BumpVariant variant = BumpVariant::None;
    BumpStorage storage = BumpStorage::Rg16F;
    float scale = 1.0f;
    float normalMapUvLength = 1.0f;
    SamplerDesc sampler;
    bool operator==(const BumpKey&) const = default;
};

struct BumpTexture {
    Texture texture;
    float range = 1.0f;
};

struct ShaderVariant {
    std::vector<std::uint32_t> vertex;
    std::vector<std::uint32_t> tessControl; // both empty unless the pass tessellates
    std::vector<std::uint32_t> tessEvaluation;
    std::vector<std::uint32_t> fragment;
};

// What a pipeline depends on besides its shaders.
struct PipelineKey {
    const ShaderVariant* variant = nullptr;
    vk::Format colorFormat = vk::Format::eUndefined;
    std::uint32_t samples = 1;
    bool depth = false;
    PassBlend blend;
    DepthTest depthTest;
    bool mirrored = false;
    bool alphaToCoverage = false;
    CullMode cull = CullMode::Back;
    bool operator==(const PipelineKey&) const = default;
};

struct PipelineKeyHash {
    std::size_t operator()(const PipelineKey& key) const;
};

// An intermediate target of the renderer's pool: output-sized 2D targets are a family per size and format
// whose slot 0 owns the depth buffer the others share; cube maps are a family per face size and format.
struct IntermediateKey {
    std::uint32_t width = 0, height = 0;
    TargetFormat format = TargetFormat::Rgba16F;
    bool cube = false;
    std::uint32_t slot = 0;
    auto operator<=>(const IntermediateKey&) const = default;
};

struct TechniqueRenderer::Resources {
    const Context* context;
    ShaderCompiler* shaders;
    SamplerCache* samplers;
    const PipelineCache* pipelineCache;
    std::vector<std::pair<TextureKey, std::unique_ptr<Texture>>> textures;
    SuppliedImages supplied; // SUPPLIED sources' images, by name
    std::vector<std::pair<BumpKey, std::unique_ptr<BumpTexture>>> bumpTextures;
    // By the generated pass's key: the description of its shaders' sources, which are what a variant is.
    std::map<std::string, std::unique_ptr<ShaderVariant>> variants;
    std::unordered_map<PipelineKey, std::unique_ptr<GraphicsPipeline>, PipelineKeyHash> pipelines;
    std::map<IntermediateKey, std::unique_ptr<RenderTarget>> intermediates;
    std::unique_ptr<GpuMesh> cubeBox; // what cube-map passes draw, made on first use
    FrameCommands commands;
    std::vector<std::unique_ptr<PreparedTechnique>> prepared; // render(plan, ...)'s cache, most recent first
    TechniqueRendererCounters counters;

    const Texture& textureFor(const TextureSource& source, const std::filesystem::path& baseDir);
    // A texture's key: a supplied image is one whatever folder a technique was read from.
    static TextureKey keyOf(const TextureSource& source, const std::filesystem::path& baseDir) {
        return {source, source.kind == TextureSource::Kind::Supplied ? std::filesystem::path() : baseDir};
    }
    const BumpTexture& bumpTextureFor(const BumpMapping& bump, const std::filesystem::path& baseDir);
    const ShaderVariant& variantFor(const GeneratedPass& generated);
    const GraphicsPipeline& pipelineFor(const PipelineKey& key, const GeneratedPass& generated);
    const RenderTarget& intermediate(const IntermediateKey& key);
    const GpuMesh& cubeCaptureBox();
};

} // namespace texgraph
