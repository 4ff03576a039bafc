#include "texgraph/gpu/technique_renderer.hpp"

#include "shaders/shader_generator.hpp"
#include "shaders/technique_interface.hpp"
#include "technique/eye_planes.hpp"
#include "texgraph/bump.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/shader_compiler.hpp"
#include "texgraph/technique_json.hpp"
#include "texgraph/technique_names.hpp"

#include <algorithm>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

namespace texgraph {

struct TechniqueRenderer::Variant {
    std::vector<std::uint32_t> vertex;
    std::vector<std::uint32_t> tessControl; // both empty unless the pass tessellates
    std::vector<std::uint32_t> tessEvaluation;
    std::vector<std::uint32_t> fragment;
    std::string key;
};

namespace {

vk::BlendFactor toVk(BlendFactor factor) {
    switch (factor) {
    case BlendFactor::Zero:
        return vk::BlendFactor::eZero;
    case BlendFactor::One:
        return vk::BlendFactor::eOne;
    case BlendFactor::SrcColor:
        return vk::BlendFactor::eSrcColor;
    case BlendFactor::OneMinusSrcColor:
        return vk::BlendFactor::eOneMinusSrcColor;
    case BlendFactor::DstColor:
        return vk::BlendFactor::eDstColor;
    case BlendFactor::OneMinusDstColor:
        return vk::BlendFactor::eOneMinusDstColor;
    case BlendFactor::SrcAlpha:
        return vk::BlendFactor::eSrcAlpha;
    case BlendFactor::OneMinusSrcAlpha:
        return vk::BlendFactor::eOneMinusSrcAlpha;
    case BlendFactor::DstAlpha:
        return vk::BlendFactor::eDstAlpha;
    case BlendFactor::OneMinusDstAlpha:
        return vk::BlendFactor::eOneMinusDstAlpha;
    case BlendFactor::ConstantColor:
        return vk::BlendFactor::eConstantColor;
    case BlendFactor::OneMinusConstantColor:
        return vk::BlendFactor::eOneMinusConstantColor;
    }
    return vk::BlendFactor::eOne;
}

vk::BlendOp toVk(BlendOp op) {
    switch (op) {
    case BlendOp::Add:
        return vk::BlendOp::eAdd;
    case BlendOp::Subtract:
        return vk::BlendOp::eSubtract;
    case BlendOp::ReverseSubtract:
        return vk::BlendOp::eReverseSubtract;
    }
    return vk::BlendOp::eAdd;
}

vk::CullModeFlags toVk(CullMode cull) {
    switch (cull) {
    case CullMode::None:
        return vk::CullModeFlagBits::eNone;
    case CullMode::Back:
        return vk::CullModeFlagBits::eBack;
    case CullMode::Front:
        return vk::CullModeFlagBits::eFront;
    }
    return vk::CullModeFlagBits::eBack;
}

vk::CompareOp toVk(CompareFunction function) {
    switch (function) {
    case CompareFunction::Never:
        return vk::CompareOp::eNever;
    case CompareFunction::Less:
        return vk::CompareOp::eLess;
    case CompareFunction::Equal:
        return vk::CompareOp::eEqual;
    case CompareFunction::LessOrEqual:
        return vk::CompareOp::eLessOrEqual;
    case CompareFunction::Greater:
        return vk::CompareOp::eGreater;
    case CompareFunction::NotEqual:
        return vk::CompareOp::eNotEqual;
    case CompareFunction::GreaterOrEqual:
        return vk::CompareOp::eGreaterOrEqual;
    case CompareFunction::Always:
        return vk::CompareOp::eAlways;
    }
    return vk::CompareOp::eLess;
}

TargetFormat targetFormatFor(IntermediatePrecision precision) {
    switch (precision) {
    case IntermediatePrecision::Rgba8:
        return TargetFormat::Rgba8Unorm;
    case IntermediatePrecision::Rgba16F:
        return TargetFormat::Rgba16F;
    case IntermediatePrecision::Rgba32F:
        return TargetFormat::Rgba32F;
    }
    return TargetFormat::Rgba16F;
}

std::string textureKey(const TextureSource& source, const std::filesystem::path& baseDir) {
    // The texture-only part of a technique, serialized: equal sources share one Texture.
    Technique holder;
    holder.stages.push_back(Stage{.texture = source});
    return serializeTechnique(holder) + "|" + baseDir.string();
}

// Texgen planes as the shader uses them: EYE_LINEAR planes are given under `eyePlaneModelView`.
std::array<glm::vec4, 4> shaderPlanes(const TexCoordDesc& texCoord) {
    std::array<glm::vec4, 4> planes = texCoord.planes;
    if (texCoord.source != TexCoordSource::EyeLinear) return planes;
    const glm::dmat4 inverse = eyePlaneTransform(texCoord.eyePlaneModelView);
    for (auto& plane : planes)
        plane = glm::vec4(glm::dvec4(plane) * inverse); // row vector times matrix
    return planes;
}

const ExtraPass& cubePass(const Technique& technique, const PlanPass& pass) {
    for (const auto& extra : technique.passes)
        if (extra.name == pass.targetName && extra.target == PassTarget::CubeMap) return extra;
    throw Error("plan: \"" + pass.targetName + "\" is not a cube-map pass of technique \"" + technique.name +
                "\"");
}

struct PassTargets {
    std::unique_ptr<RenderTarget> accumulation;
    std::unique_ptr<RenderTarget> scratch;
    std::map<std::string, std::unique_ptr<RenderTarget>> extra;
};

void copyWholeImage(const vk::raii::CommandBuffer& cmd, const RenderTarget& from, const RenderTarget& to) {
    const auto source = *from.colorImage().image, destination = *to.colorImage().image;
    transitionImage(cmd, source, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eShaderReadOnlyOptimal,
                    vk::ImageLayout::eTransferSrcOptimal);
    transitionImage(cmd, destination, vk::ImageAspectFlagBits::eColor,
                    vk::ImageLayout::eShaderReadOnlyOptimal, vk::ImageLayout::eTransferDstOptimal);
    const vk::ImageSubresourceLayers layers{.aspectMask = vk::ImageAspectFlagBits::eColor, .layerCount = 1};
    cmd.copyImage(source, vk::ImageLayout::eTransferSrcOptimal, destination,
                  vk::ImageLayout::eTransferDstOptimal,
                  vk::ImageCopy{.srcSubresource = layers,
                                .dstSubresource = layers,
                                .extent = {from.desc().width, from.desc().height, 1}});
    transitionImage(cmd, source, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferSrcOptimal,
                    vk::ImageLayout::eShaderReadOnlyOptimal);
    transitionImage(cmd, destination, vk::ImageAspectFlagBits::eColor, vk::ImageLayout::eTransferDstOptimal,
                    vk::ImageLayout::eShaderReadOnlyOptimal);
}

bool readsSceneEnvironment(const TextureSource& source) {
    return source.kind == TextureSource::Kind::Environment &&
           source.environment.from == EnvironmentOrigin::Scene;
}

// The frame's scene environment for a stage that reads it, checked against what the stage asks for.
vk::ImageView sceneEnvironmentView(const Technique& technique, const TextureSource& source,
                                   const TechniqueFrame& frame) {
    const EnvironmentSource& wanted = source.environment;
    const std::string what = "technique \"" + technique.name + "\": a stage reads the scene's " +
                             std::string(environmentMapKindName(wanted.map)) + " environment map";
    if (!frame.sceneEnvironment) throw Error(what + ", and the frame supplies none");
    const EnvironmentView& supplied = *frame.sceneEnvironment;
    if (supplied.kind != wanted.map)
        throw Error(what + ", and the frame supplies a " +
                    std::string(environmentMapKindName(supplied.kind)) + " map");
    const std::size_t layer =
        wanted.map == EnvironmentMapKind::Cube ? 0 : static_cast<std::size_t>(wanted.layer);
    if (layer >= supplied.layers.size()) throw Error(what + ", and the frame's map lacks that layer");
    return supplied.layers[layer];
}

} // namespace

TechniqueRenderer::TechniqueRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                                     const PipelineCache* pipelineCache)
    : context_(&context), shaders_(&shaders), samplers_(&samplers), pipelineCache_(pipelineCache) {}

TechniqueRenderer::~TechniqueRenderer() = default;

const Texture& TechniqueRenderer::textureFor(const TextureSource& source,
                                             const std::filesystem::path& baseDir) {
    const std::string key = textureKey(source, baseDir);
    if (auto found = textures_.find(key); found != textures_.end()) return *found->second;
    if (source.kind == TextureSource::Kind::Environment &&
        source.environment.map == EnvironmentMapKind::Cube) {
        const EnvironmentImages cube = environmentImagesOf(source, baseDir);
        auto texture = std::make_unique<Texture>(Texture::createCube(
            *context_, std::span<const Image, 6>(cube.layers.data(), 6),
            {.baseFormat = source.baseFormat, .mipmaps = source.mipmaps, .name = "environment cube map"}));
        return *textures_.emplace(key, std::move(texture)).first->second;
    }
    const Image image = loadTextureSourceImage(source, baseDir);
    auto texture = std::make_unique<Texture>(Texture::create2D(
        *context_, image,
        {.baseFormat = source.baseFormat,
         .mipmaps = source.mipmaps,
         .mipOptions = source.mipOptions,
         .name = source.kind == TextureSource::Kind::File ? source.path : "procedural texture"}));
    return *textures_.emplace(key, std::move(texture)).first->second;
}

std::uint32_t tessellatedVerticesPerPatch(int level) {
    // The tessellator cuts a triangle into concentric rings whose sides have L, L - 2, L - 4, ... segments; a
    // ring of side n has 3n points, and an even level ends in one centre point. Not the (L + 1)(L + 2) / 2
    // points of a barycentric grid: level 16 makes 217, not 153.
    const auto l = static_cast<std::uint32_t>(std::clamp(level, 1, 64));
    const std::uint32_t half = (l + 1) / 2;
    return l % 2 == 0 ? 3 * half * (half + 1) + 1 : 3 * half * half;
}

std::uint32_t tessellatedPatchesPerDraw(int level) {
    return std::max(1u, 65536u / tessellatedVerticesPerPatch(level));
}

const TechniqueRenderer::BumpTexture&
TechniqueRenderer::bumpTextureFor(const BumpMapping& bump, const std::filesystem::path& baseDir) {
    // Keyed by everything the map depends on: the height and how it is turned into the variant's map.
    const TextureSource& source =
        bump.variant == BumpVariant::SuppliedNormalMap ? bump.normalMap : bump.height;
    const std::string key =
        "bump|" + textureKey(source, baseDir) + "|" + std::string(bumpVariantName(bump.variant)) + "|" +
        std::string(bumpStorageName(bump.storage)) + "|" + std::to_string(bump.scale) + "|" +
        std::to_string(bump.normalMapUvLength) + "|" + std::to_string(hashSamplerDesc(bump.sampler));
    if (auto found = bumpTextures_.find(key); found != bumpTextures_.end()) return *found->second;
    const BumpMap map = makeBumpMap(bump, loadTextureSourceImage(source, baseDir));
    auto texture = std::make_unique<BumpTexture>(BumpTexture{
        .texture =
            Texture::create2D(*context_, map.image,
                              {.baseFormat = map.baseFormat,
                               .mipmaps = source.mipmaps,
                               .name = source.kind == TextureSource::Kind::File ? source.path : "bump map"}),
        .range = map.range});
    return *bumpTextures_.emplace(key, std::move(texture)).first->second;
}

const TechniqueRenderer::Variant& TechniqueRenderer::variantFor(const GeneratedPass& generated) {
    const std::string& key = generated.key;
    if (auto found = variants_.find(key); found != variants_.end()) return *found->second;
    // The name only labels messages; the on-disk cache is keyed by the source itself.
    const std::string name = "technique-" + std::to_string(std::hash<std::string>{}(key) % 1000000007u);
    auto variant = std::make_unique<Variant>();
    auto compile = [&](const char* extension, ShaderStage stage, const std::string& source) {
        return shaders_->compile({.file = name + extension, .stage = stage, .generatedSource = source}).spirv;
    };
    variant->vertex = compile(".vert", ShaderStage::Vertex, generated.vertexSource);
    if (!generated.tessEvaluationSource.empty()) {
        variant->tessControl = compile(".tesc", ShaderStage::TessControl, generated.tessControlSource);
        variant->tessEvaluation =
            compile(".tese", ShaderStage::TessEvaluation, generated.tessEvaluationSource);
    }
    variant->fragment = compile(".frag", ShaderStage::Fragment, generated.fragmentSource);
    variant->key = key;
    return *variants_.emplace(key, std::move(variant)).first->second;
}

const GraphicsPipeline& TechniqueRenderer::pipelineFor(const Variant& variant, const GeneratedPass& generated,
                                                       const PlanPass& pass, const RenderTarget& target,
                                                       bool mirrored, CullMode cull) {
    const std::string key =
        variant.key + "|" + std::to_string(static_cast<int>(target.colorFormat())) + "|" +
        std::to_string(target.desc().samples) + "|" + std::to_string(target.desc().depth) + "|" +
        std::to_string(pass.blend.enable) + std::to_string(static_cast<int>(pass.blend.srcColor)) +
        std::to_string(static_cast<int>(pass.blend.dstColor)) +
        std::to_string(static_cast<int>(pass.blend.colorOp)) +
        std::to_string(static_cast<int>(pass.blend.srcAlpha)) +
        std::to_string(static_cast<int>(pass.blend.dstAlpha)) +
        std::to_string(static_cast<int>(pass.blend.alphaOp)) + "|" + std::to_string(pass.depth.test) +
        std::to_string(pass.depth.write) + std::to_string(static_cast<int>(pass.depth.function)) + "|" +
        std::to_string(mirrored) + std::to_string(pass.alphaToCoverage) +
        std::to_string(static_cast<int>(cull));
    if (auto found = pipelines_.find(key); found != pipelines_.end()) return *found->second;
    std::vector<vk::DescriptorSetLayoutBinding> bindings;
    // Every graphics stage: with tessellation the evaluation shader reads the frame and pass blocks.
    const auto allGraphics = vk::ShaderStageFlagBits::eAllGraphics;
    bindings.push_back({.binding = 0,
                        .descriptorType = vk::DescriptorType::eUniformBuffer,
                        .descriptorCount = 1,
                        .stageFlags = allGraphics});
    bindings.push_back({.binding = 1,
                        .descriptorType = vk::DescriptorType::eUniformBuffer,
                        .descriptorCount = 1,
                        .stageFlags = allGraphics});
    const auto images = static_cast<std::uint32_t>(generated.unitSlots.size() + generated.reads.size() +
                                                   (generated.readsBumpMap ? 1 : 0) +
                                                   (generated.readsDisplacementMap ? 1 : 0));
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
    const GraphicsPipelineDesc desc{
        .stages = stages,
        .topology = tessellates ? vk::PrimitiveTopology::ePatchList : vk::PrimitiveTopology::eTriangleList,
        .patchControlPoints = tessellates ? 3u : 0u,
        // A cube face's eye space mirrors world space (cube_faces.hpp), which flips front faces; otherwise
        // the technique's choice, OpenGL's glCullFace.
        .cull = mirrored ? vk::CullModeFlags{} : toVk(cull),
        .depth = {.test = pass.depth.test, .write = pass.depth.write, .compare = toVk(pass.depth.function)},
        .blend = {.enable = pass.blend.enable,
                  .srcColor = toVk(pass.blend.srcColor),
                  .dstColor = toVk(pass.blend.dstColor),
                  .colorOp = toVk(pass.blend.colorOp),
                  .srcAlpha = toVk(pass.blend.srcAlpha),
                  .dstAlpha = toVk(pass.blend.dstAlpha),
                  .alphaOp = toVk(pass.blend.alphaOp)},
        .colorFormat = target.colorFormat(),
        .depthFormat = target.desc().depth ? std::optional(kDepthFormat) : std::nullopt,
        .samples = target.sampleCount(),
        .alphaToCoverage = pass.alphaToCoverage,
        .bindings = bindings,
        .pushConstantBytes = sizeof(TechniqueDrawBlock),
        .vertexLocations = generated.vertexLocations,
        .dynamicBlendConstants = pass.blend.usesConstant};
    auto pipeline = std::make_unique<GraphicsPipeline>(*context_, desc, pipelineCache_);
    return *pipelines_.emplace(key, std::move(pipeline)).first->second;
}

void TechniqueRenderer::render(const Plan& plan, const Technique& technique,
                               std::span<const TechniqueDraw> draws, const TechniqueFrame& frame,
                               const RenderTarget& output, GpuTimer* timer,
                               const std::filesystem::path& baseDir) {
    const auto& outDesc = output.desc();
    // Intermediate targets: same size as the output, one depth buffer shared by every multi-pass target.
    PassTargets targets;
    auto intermediate = [&](const RenderTarget* depthOwner) {
        const RenderTargetDesc desc{.width = outDesc.width,
                                    .height = outDesc.height,
                                    .format = targetFormatFor(plan.intermediate),
                                    .depth = true};
        return depthOwner ? std::make_unique<RenderTarget>(*context_, desc, *depthOwner)
                          : std::make_unique<RenderTarget>(*context_, desc);
    };
    for (const auto& pass : plan.passes) {
        const bool needsAccumulation =
            (pass.target != PlanPass::Target::Output && pass.target != PlanPass::Target::CubeMap) ||
            std::find(pass.reads.begin(), pass.reads.end(), "accumulation") != pass.reads.end();
        if (needsAccumulation && !targets.accumulation) targets.accumulation = intermediate(nullptr);
        if (pass.target == PlanPass::Target::Scratch && !targets.scratch)
            targets.scratch = intermediate(targets.accumulation.get());
        if (pass.target == PlanPass::Target::ExtraPass && !targets.extra.count(pass.targetName))
            targets.extra[pass.targetName] = intermediate(targets.accumulation.get());
        if (pass.target == PlanPass::Target::CubeMap && !targets.extra.count(pass.targetName)) {
            const auto size = cubePass(technique, pass).cube.size;
            targets.extra[pass.targetName] = std::make_unique<RenderTarget>(
                *context_, RenderTargetDesc{.width = size,
                                            .height = size,
                                            .format = targetFormatFor(plan.intermediate),
                                            .depth = false,
                                            .cube = true});
        }
    }
    auto targetOf = [&](const PlanPass& pass) -> const RenderTarget& {
        switch (pass.target) {
        case PlanPass::Target::Output:
            return output;
        case PlanPass::Target::Accumulation:
            return *targets.accumulation;
        case PlanPass::Target::Scratch:
            return *targets.scratch;
        case PlanPass::Target::ExtraPass:
        case PlanPass::Target::CubeMap:
            return *targets.extra.at(pass.targetName);
        }
        return output;
    };
    auto readTarget = [&](const std::string& name) -> const RenderTarget& {
        if (name == "accumulation") return *targets.accumulation;
        const auto found = targets.extra.find(name);
        if (found == targets.extra.end())
            throw Error("plan: pass result \"" + name + "\" is read before it is made");
        return *found->second;
    };

    const bool drawsCubes = std::any_of(plan.passes.begin(), plan.passes.end(), [](const PlanPass& pass) {
        return pass.target == PlanPass::Target::CubeMap;
    });
    if (drawsCubes && !cubeBox_) cubeBox_ = std::make_unique<GpuMesh>(*context_, makeCubeCaptureBox());

    // Everything that can fail (files, shaders, pipelines) happens before recording.
    struct PreparedPass {
        const PlanPass* pass;
        GeneratedPass generated;
        const GraphicsPipeline* pipeline;
        GpuBuffer uniforms;
        std::vector<vk::DescriptorImageInfo> images; // units, then reads
        std::vector<GpuBuffer> faceFrames;           // cube-map passes: the frame block of each face
    };
    const Light light = techniqueLight(technique, frame.light);
    // A direction is normalized once here; a position stays as given (w = 1).
    const glm::vec4 lightPosition = light.position.w == 0.0f
                                        ? glm::vec4(glm::normalize(glm::vec3(light.position)), 0.0f)
                                        : glm::vec4(glm::vec3(light.position), 1.0f);
    auto frameBuffer = [&](const glm::mat4& view, const glm::mat4& projection, const glm::vec3& eye) {
        const FrameBlock block{.viewProjection = projection * view,
                               .view = view,
                               .eyePosition = glm::vec4(eye, 1.0f),
                               .lightDirection = lightPosition,
                               .lightColor = glm::vec4(light.diffuse, 1.0f),
                               .ambientColor = glm::vec4(light.ambient, 1.0f),
                               .lightSpecular = glm::vec4(light.specular, 1.0f)};
        return GpuBuffer::withData(*context_, std::as_bytes(std::span(&block, 1)),
                                   vk::BufferUsageFlagBits::eUniformBuffer);
    };
    if (frame.cubeFace && (!output.desc().cube || frame.cubeFace->face < 0 || frame.cubeFace->face > 5))
        throw Error("technique \"" + technique.name +
                    "\": a cube-face frame needs a cube output and a face 0 to 5");
    const auto frameUniforms =
        frame.cubeFace ? frameBuffer(cubeFaceView(frame.cubeFace->face, frame.cubeFace->center),
                                     cubeFaceProjection(frame.cubeFace->nearPlane, frame.cubeFace->farPlane),
                                     frame.cubeFace->center)
                       : frameBuffer(frame.camera.view(),
                                     frame.camera.projection(static_cast<float>(outDesc.width) /
                                                             static_cast<float>(outDesc.height)),
                                     frame.camera.eye);
    const vk::Sampler readSampler = *samplers_->get(SamplerDesc::nearest(Wrap::ClampToEdge));
    std::vector<PreparedPass> prepared;
    for (const auto& pass : plan.passes) {
        PreparedPass p{.pass = &pass,
                       .generated = generatePass(technique, plan, pass),
                       .pipeline = nullptr,
                       .uniforms = {},
                       .images = {}};
        const auto& variant = variantFor(p.generated);
        p.pipeline = &pipelineFor(variant, p.generated, pass, targetOf(pass),
                                  pass.target == PlanPass::Target::CubeMap || frame.cubeFace.has_value(),
                                  technique.cull);
        auto block = std::make_unique<PassBlock>();
        for (std::size_t s = 0; s < p.generated.slots.size(); ++s) {
            const auto& slot = p.generated.slots[s];
            const auto& stage = chainStages(technique, slot.chain)[static_cast<std::size_t>(slot.stage)];
            block->stages[s] = StageUniforms{.textureMatrix = stage.textureMatrix,
                                             .constant = glm::clamp(stage.constant, 0.0f, 1.0f),
                                             .planes = shaderPlanes(stage.texCoord)};
        }
        block->materialDiffuse = technique.material.diffuse;
        block->materialSpecular = glm::vec4(technique.material.specular, technique.material.shininess);
        block->alphaTest = glm::vec4(chainAlphaTest(technique, pass.program.chain).reference, 0, 0, 0);
        const BumpTexture* bump =
            p.generated.readsBumpMap ? &bumpTextureFor(technique.bump, baseDir) : nullptr;
        if (bump) block->bump = glm::vec4(bump->range, 0, 0, 0);
        if (p.generated.readsDisplacementMap) {
            if (!context_->capabilities().tessellation)
                throw Error("technique \"" + technique.name +
                            "\": displacement by tessellation, which the device " +
                            context_->capabilities().deviceName + " does not have");
            block->displacement =
                glm::vec4(technique.displacement.scale,
                          static_cast<float>(technique.displacement.tessellationLevel), 0, 0);
        }
        p.uniforms = GpuBuffer::withData(*context_, std::as_bytes(std::span(block.get(), 1)),
                                         vk::BufferUsageFlagBits::eUniformBuffer);
        for (int slot : p.generated.unitSlots) {
            const auto& stageSlot = p.generated.slots[static_cast<std::size_t>(slot)];
            const auto& stage =
                chainStages(technique, stageSlot.chain)[static_cast<std::size_t>(stageSlot.stage)];
            SamplerDesc sampler = stage.sampler;
            vk::ImageView view;
            if (readsCubeMap(technique, stage.texture))
                view = *readTarget(stage.texture.pass).sampledView();
            else if (readsSceneEnvironment(stage.texture))
                view = sceneEnvironmentView(technique, stage.texture, frame);
            else {
                const Texture& texture = textureFor(stage.texture, baseDir);
                view = *texture.view();
                // The border as OpenGL converts it to the base format, in the channels the view reads.
                sampler.borderColor = texture.borderColorForView(sampler.borderColor);
            }
            p.images.push_back({.sampler = *samplers_->get(sampler),
                                .imageView = view,
                                .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
        }
        if (pass.target == PlanPass::Target::CubeMap) {
            const glm::vec3 center = cubePass(technique, pass).cube.center;
            for (int face = 0; face < 6; ++face)
                p.faceFrames.push_back(frameBuffer(cubeFaceView(face, center), cubeFaceProjection(), center));
        }
        for (const auto& read : p.generated.reads)
            p.images.push_back({.sampler = readSampler,
                                .imageView = *readTarget(read).sampledView(),
                                .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
        if (bump)
            p.images.push_back({.sampler = *samplers_->get(technique.bump.sampler),
                                .imageView = *bump->texture.view(),
                                .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
        if (p.generated.readsDisplacementMap) {
            TextureSource height = technique.displacement.height;
            height.baseFormat = BaseFormat::Luminance; // the height in the first channel, as stored
            height.mipmaps = false;                    // the evaluation shader reads level 0
            p.images.push_back({.sampler = *samplers_->get(technique.displacement.sampler),
                                .imageView = *textureFor(height, baseDir).view(),
                                .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
        }
        prepared.push_back(std::move(p));
    }

    context_->submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        if (timer) timer->reset(cmd);
        bool outputCleared = !frame.clearOutput;
        for (const auto& p : prepared) {
            const auto& pass = *p.pass;
            const RenderTarget& target = targetOf(pass);
            const std::uint32_t scope = timer ? timer->begin(cmd, pass.name) : 0;
            bool clearColor = pass.clear, clearDepth = pass.clear;
            if (pass.target == PlanPass::Target::Output) {
                clearColor = clearDepth = !outputCleared;
                outputCleared = true;
            }
            const bool cube = pass.target == PlanPass::Target::CubeMap;
            const glm::mat4 boxModel =
                cube ? glm::translate(glm::mat4(1.0f), cubePass(technique, pass).cube.center)
                     : glm::mat4(1.0f);
            // A cube-map pass draws all six faces; the output of a cube-face frame only its face.
            const bool outputFace = frame.cubeFace && &target == &output;
            const std::uint32_t firstLayer =
                outputFace ? static_cast<std::uint32_t>(frame.cubeFace->face) : 0u;
            const std::uint32_t endLayer = cube ? target.layerCount() : firstLayer + 1;
            for (std::uint32_t layer = firstLayer; layer < endLayer; ++layer) {
                target.beginRendering(cmd, layer, frame.clearColor, clearColor, clearDepth);
                p.pipeline->bind(cmd);
                std::vector<vk::WriteDescriptorSet> writes;
                const vk::DescriptorBufferInfo frameInfo{.buffer = cube ? *p.faceFrames[layer].buffer
                                                                        : *frameUniforms.buffer,
                                                         .range = sizeof(FrameBlock)};
                const vk::DescriptorBufferInfo passInfo{.buffer = *p.uniforms.buffer,
                                                        .range = sizeof(PassBlock)};
                writes.push_back({.dstBinding = 0,
                                  .descriptorCount = 1,
                                  .descriptorType = vk::DescriptorType::eUniformBuffer,
                                  .pBufferInfo = &frameInfo});
                writes.push_back({.dstBinding = 1,
                                  .descriptorCount = 1,
                                  .descriptorType = vk::DescriptorType::eUniformBuffer,
                                  .pBufferInfo = &passInfo});
                for (std::size_t i = 0; i < p.images.size(); ++i) {
                    const auto binding = static_cast<std::uint32_t>(kFirstUnitBinding + static_cast<int>(i));
                    writes.push_back({.dstBinding = binding,
                                      .descriptorCount = 1,
                                      .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                      .pImageInfo = &p.images[i]});
                }
                cmd.pushDescriptorSetKHR(vk::PipelineBindPoint::eGraphics, *p.pipeline->layout(), 0, writes);
                if (pass.blend.usesConstant) {
                    const glm::vec4 constant = glm::clamp(
                        pass.blend.constantStage < 0
                            ? chainBlending(technique, pass.program.chain).constant
                            : chainStages(
                                  technique,
                                  pass.program.chain)[static_cast<std::size_t>(pass.blend.constantStage)]
                                  .constant,
                        0.0f, 1.0f);
                    cmd.setBlendConstants(
                        std::array<float, 4>{constant.r, constant.g, constant.b, constant.a}.data());
                }
                // Tessellated draws are split so that none makes more than 65,536 vertices: lavapipe drops
                // patches past about that, silently.
                const std::uint32_t patchesPerDraw =
                    !p.generated.readsDisplacementMap ? 0
                    : tessellatedPatchesPerDraw_ > 0
                        ? tessellatedPatchesPerDraw_
                        : tessellatedPatchesPerDraw(technique.displacement.tessellationLevel);
                auto drawMesh = [&](const GpuMesh& mesh, const glm::mat4& model) {
                    cmd.pushConstants<TechniqueDrawBlock>(*p.pipeline->layout(),
                                                          vk::ShaderStageFlagBits::eAllGraphics, 0,
                                                          TechniqueDrawBlock{model});
                    mesh.draw(cmd, patchesPerDraw);
                };
                if (cube)
                    drawMesh(*cubeBox_, boxModel);
                else
                    for (const auto& draw : draws)
                        drawMesh(*draw.mesh, draw.model);
                target.endRendering(cmd, layer);
            }
            if (!pass.copyScratchTo.empty())
                copyWholeImage(cmd, *targets.scratch, readTarget(pass.copyScratchTo));
            if (timer) timer->end(cmd, scope);
        }
    });
}

} // namespace texgraph
