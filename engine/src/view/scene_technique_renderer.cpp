#include "texgraph/gpu/scene_technique_renderer.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "view/view_textures.hpp"

#include <algorithm>
#include <string>

namespace texgraph {
namespace {

// Every SUPPLIED texture source a technique reads: its stages' and its supplied normal map.
void collectSupplied(const Technique& technique, std::vector<TextureSource>& sources) {
    auto add = [&](const std::vector<Stage>& stages) {
        for (const Stage& stage : stages)
            if (stage.texture.kind == TextureSource::Kind::Supplied &&
                std::find(sources.begin(), sources.end(), stage.texture) == sources.end())
                sources.push_back(stage.texture);
    };
    add(technique.stages);
    for (const ExtraPass& pass : technique.passes)
        add(pass.stages);
    // A supplied normal map is sampled as it is stored (the bump stage decodes it).
    if (technique.bump.variant == BumpVariant::SuppliedNormalMap &&
        technique.bump.normalMap.kind == TextureSource::Kind::Supplied &&
        std::find(sources.begin(), sources.end(), technique.bump.normalMap) == sources.end())
        sources.push_back(technique.bump.normalMap);
}

} // namespace

struct SceneTechniqueRenderer::Prepared {
    SceneForm form;
    RenderTargetDesc output;
    std::vector<Plan> plans;               // per technique
    std::vector<PreparedTechnique> passes; // per technique
    float exposure = 1.0f;
    std::vector<Technique> valued; // per technique, with the exposure's values: what frames are drawn with
};

SceneTechniqueRenderer::SceneTechniqueRenderer(const Context& context, ShaderCompiler& shaders,
                                               SamplerCache& samplers, const ViewScene& scene,
                                               const PrefilteredEnvironment& environment,
                                               const PipelineCache* pipelineCache,
                                               const LoadProgressCallback& progress,
                                               const MaterialTechniqueOptions& lowering)
    : scene_(&scene), context_(&context), analysis_(analyseViewScene(scene, ViewShading::Pbr)),
      lowering_(lowering), lighting_(context, environment),
      renderer_(context, shaders, samplers, pipelineCache) {
    lowering_.exposure = 1.0f; // the frame's exposure is applied to values when it differs
    for (int p = 0; p < static_cast<int>(scene.primitives.size()); ++p) {
        MaterialTechnique lowered = materialTechnique(scene, analysis_, p, lowering_);
        const auto found =
            std::find_if(techniques_.begin(), techniques_.end(),
                         [&](const MaterialTechnique& t) { return t.technique == lowered.technique; });
        primitiveTechnique_.push_back(static_cast<int>(found - techniques_.begin()));
        if (found == techniques_.end()) {
            techniques_.push_back(std::move(lowered));
            firstPrimitive_.push_back(p);
        }
        meshes_.push_back(std::make_unique<GpuMesh>(context, materialTechniqueMesh(scene, analysis_, p)));
    }
    std::vector<TextureSource> sources;
    for (const MaterialTechnique& t : techniques_)
        collectSupplied(t.technique, sources);
    std::vector<ViewImageUse> uses;
    for (const TextureSource& source : sources)
        uses.push_back({.image = suppliedImageIndex(source.path),
                        .space = source.colorSpace,
                        .mipmaps = source.mipmaps,
                        .baseFormat = source.baseFormat});
    ViewTextures textures = uploadViewImages(context, scene, uses, progress);
    for (std::size_t i = 0; i < sources.size(); ++i)
        renderer_.supplyTexture(sources[i], std::move(textures.textures[i]));
    stats_.techniques = static_cast<int>(techniques_.size());
    stats_.texturesUploaded = static_cast<int>(uses.size());
    stats_.levelsUploaded = textures.levels;
}

SceneTechniqueRenderer::~SceneTechniqueRenderer() {
    prepared_.reset(); // its preparations point into the renderer
}

const std::vector<Plan>& SceneTechniqueRenderer::prepare(const RenderTarget& target, const SceneForm& form) {
    if (prepared_ && prepared_->form == form && prepared_->output == target.desc()) return prepared_->plans;
    if (form.form == Form::Auto)
        throw Error(
            "texgraph-view: the AUTO form is chosen per technique by measuring; ask for MULTITEXTURE or "
            "MULTIPASS");
    prepared_.reset();
    auto prepared = std::make_unique<Prepared>(Prepared{.form = form, .output = target.desc()});
    for (const MaterialTechnique& t : techniques_) {
        prepared->plans.push_back(compile(t.technique, {.form = form.form, .intermediate = form.intermediate},
                                          context_->capabilities()));
        prepared->passes.push_back(
            renderer_.prepare(prepared->plans.back(), t.technique, target.desc(), t.baseDir));
        prepared->valued.push_back(t.technique);
    }
    prepared_ = std::move(prepared);
    return prepared_->plans;
}

void SceneTechniqueRenderer::render(const RenderTarget& target, const ViewFrame& frame,
                                    const ViewSettings& settings, const SceneForm& form, GpuTimer* timer) {
    if (!target.desc().depth) throw Error("SceneTechniqueRenderer: the target needs a depth attachment");
    prepare(target, form);
    Prepared& prepared = *prepared_;
    if (prepared.exposure != settings.exposure) { // values only: the preparations stay
        MaterialTechniqueOptions lowering = lowering_;
        lowering.exposure = settings.exposure;
        for (std::size_t t = 0; t < techniques_.size(); ++t) // a technique's primitives lower alike
            prepared.valued[t] =
                materialTechnique(*scene_, analysis_, firstPrimitive_[t], lowering).technique;
        prepared.exposure = settings.exposure;
    }
    // Opaque and masked first in scene order, a technique's primitives in one draw list; blended ones after,
    // farthest first (by their bounds' centre), one at a time.
    std::vector<std::vector<TechniqueDraw>> opaque(techniques_.size());
    std::vector<int> blended;
    for (std::size_t p = 0; p < scene_->primitives.size(); ++p) {
        const auto t = static_cast<std::size_t>(primitiveTechnique_[p]);
        if (techniques_[t].technique.blending.enable)
            blended.push_back(static_cast<int>(p));
        else
            opaque[t].push_back({.mesh = meshes_[p].get(), .model = scene_->primitives[p].world});
    }
    scene_->sortBackToFront(blended, frame.view);

    TechniqueFrame techniqueFrame{
        .cameraMatrices =
            CameraMatrices{.view = frame.view, .projection = frame.projection, .eye = frame.eye},
        // What techniques from files are lit by (their lit primary colours), as classic shading is.
        .light = {.towardsLight = settings.lightDirection,
                  .color = settings.lightColor,
                  .ambient = settings.ambient},
        .clearColor = settings.clearColor,
        .imageLighting = FrameImageLighting{.lighting = &lighting_,
                                            .environmentFromWorld = environmentFromGltfWorld(),
                                            .exposure = settings.exposure}};
    // One command buffer for the whole frame. A technique drawn again (blended primitives one at a time) is
    // recorded with the same values and frame each time, as recording into one buffer requires.
    std::vector<TechniqueDraw> blendedDraws;
    blendedDraws.reserve(blended.size());
    for (const int p : blended)
        blendedDraws.push_back({.mesh = meshes_[static_cast<std::size_t>(p)].get(),
                                .model = scene_->primitives[static_cast<std::size_t>(p)].world});
    // Techniques that draw into the output alone share one render pass on it (a render pass per technique
    // loads and stores the whole target each time); the others get their own passes between such runs.
    context_->submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        if (timer) timer->reset(cmd);
        bool first = true, open = false;
        std::uint32_t scope = 0;
        const auto close = [&] {
            if (!open) return;
            target.endRendering(cmd, 0);
            if (timer) timer->end(cmd, scope);
            open = false;
        };
        auto draw = [&](std::size_t t, std::span<const TechniqueDraw> draws) {
            const bool shared = prepared.passes[t].drawsOnlyIntoOutput();
            if (shared && !open) {
                if (timer) scope = timer->begin(cmd, "output");
                target.beginRendering(cmd, 0, settings.clearColor, first, first);
                open = true;
                first = false;
            } else if (!shared) {
                close();
            }
            techniqueFrame.insideOutputRendering = shared;
            techniqueFrame.clearOutput = first;
            first = false;
            renderer_.record(prepared.passes[t], prepared.valued[t], draws, techniqueFrame, target, cmd,
                             timer);
        };
        for (std::size_t t = 0; t < techniques_.size(); ++t)
            if (!opaque[t].empty()) draw(t, opaque[t]);
        for (std::size_t b = 0; b < blended.size(); ++b)
            draw(static_cast<std::size_t>(primitiveTechnique_[static_cast<std::size_t>(blended[b])]),
                 std::span(&blendedDraws[b], 1));
        close();
        if (first) { // nothing drawn: the frame is the clear colour
            target.beginRendering(cmd, 0, settings.clearColor);
            target.endRendering(cmd, 0);
        }
    });
}

SceneTechniqueStats SceneTechniqueRenderer::stats() const {
    SceneTechniqueStats stats = stats_;
    stats.renderer = renderer_.counters();
    return stats;
}

} // namespace texgraph
