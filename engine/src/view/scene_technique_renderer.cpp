#include "texgraph/gpu/scene_technique_renderer.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/auto_form.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/gpu_timer.hpp"
#include "texgraph/gpu/prelight_render.hpp"
#include "view/view_textures.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace texgraph {
namespace {

constexpr std::string_view kAutoNote = "AUTO chose ";

std::vector<PunctualLight> punctualLightsOf(const ViewScene& scene) {
    std::vector<PunctualLight> lights;
    for (const ViewLight& light : scene.lights)
        lights.push_back(light.light);
    return lights;
}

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

// A look's techniques and, once prepared, their plans and passes for one target and form.
struct SceneTechniqueRenderer::Look {
    ViewLook look;
    std::vector<MaterialTechnique> techniques;
    std::vector<int> primitiveTechnique;
    std::vector<int> firstPrimitive; // per technique, a primitive it was lowered from (-1: the background)
    int background = -1;             // the environment background's technique, drawn first; -1: none
    struct Prepared {
        SceneForm form;
        RenderTargetDesc output;
        std::vector<Plan> plans;               // per technique
        std::vector<PreparedTechnique> passes; // per technique
    };
    std::optional<Prepared> prepared;
    // The values its techniques were lowered with last.
    struct Values {
        float exposure = 1.0f, environmentYawDegrees = 0.0f, environmentIntensity = 1.0f;
        bool operator==(const Values&) const = default;
        static Values of(const ViewSettings& settings) {
            return {settings.exposure, settings.environmentYawDegrees, settings.environmentIntensity};
        }
    } values;
    std::vector<Technique> valued; // per technique, with those values: what frames are drawn with
};

SceneTechniqueRenderer::SceneTechniqueRenderer(const Context& context, ShaderCompiler& shaders,
                                               SamplerCache& samplers, const ViewScene& scene,
                                               const PrefilteredEnvironment& environment,
                                               const PipelineCache* pipelineCache,
                                               const LoadProgressCallback& progress,
                                               const MaterialTechniqueOptions& lowering)
    : scene_(&scene), context_(&context), analysis_(analyseViewScene(scene, ViewShading::Pbr)),
      lowering_(lowering), lighting_(context, environment),
      renderer_(context, shaders, samplers, pipelineCache), toneMap_(context, shaders, samplers) {
    // The frame's values are lowered into the techniques when they differ (applyValues).
    lowering_.exposure = 1.0f;
    lowering_.environmentYawDegrees = 0.0f;
    lowering_.environmentIntensity = 1.0f;
    for (int p = 0; p < static_cast<int>(scene.primitives.size()); ++p)
        meshes_.push_back(std::make_unique<GpuMesh>(context, materialTechniqueMesh(scene, analysis_, p)));
    if (lowering_.background != MaterialTechniqueOptions::Background::Color && lowering_.reflection)
        sky_ = std::make_unique<GpuMesh>(context, makeUvSphere(1.0f, 64, 32));
    if (lowering_.prelit) bakePrelitTextures(progress);
    current_ = &lookFor(lowering_.look, progress);
}

void SceneTechniqueRenderer::updatePose() {
    for (std::size_t p = 0; p < scene_->primitives.size(); ++p)
        if (scene_->primitives[p].deformation)
            meshes_[p] = std::make_unique<GpuMesh>(
                *context_, materialTechniqueMesh(*scene_, analysis_, static_cast<int>(p)));
}

SceneTechniqueRenderer::~SceneTechniqueRenderer() {
    looks_.clear(); // their preparations point into the renderer
}

void SceneTechniqueRenderer::supplyImagesOf(const std::vector<const Technique*>& techniques,
                                            const LoadProgressCallback& progress) {
    // The images these read that nothing before them did.
    std::vector<TextureSource> sources;
    for (const Technique* t : techniques)
        collectSupplied(*t, sources);
    std::erase_if(sources, [&](const TextureSource& source) {
        return std::find(supplied_.begin(), supplied_.end(), source) != supplied_.end();
    });
    std::vector<ViewImageUse> uses;
    for (const TextureSource& source : sources) {
        const SuppliedImage image = suppliedImageOf(source.path);
        uses.push_back({.image = image.image,
                        .space = source.colorSpace,
                        .mipmaps = source.mipmaps,
                        .baseFormat = source.baseFormat,
                        .channel = image.channel});
    }
    ViewTextures textures = uploadViewImages(*context_, *scene_, uses, progress);
    for (std::size_t i = 0; i < sources.size(); ++i) {
        renderer_.supplyTexture(sources[i], std::move(textures.textures[i]));
        supplied_.push_back(sources[i]);
    }
    stats_.texturesUploaded += static_cast<int>(uses.size());
    stats_.levelsUploaded += textures.levels;
}

void SceneTechniqueRenderer::bakePrelitTextures(const LoadProgressCallback& progress) {
    for (int p = 0; p < static_cast<int>(scene_->primitives.size()); ++p) {
        const std::optional<Technique> chain = prelightChain(*scene_, analysis_, p);
        if (!chain) continue;
        supplyImagesOf({&*chain}, progress);
        const MaterialTexture& lightmap =
            scene_->materialOf(scene_->primitives[static_cast<std::size_t>(p)]).lightmap;
        const Image& lightmapImage =
            scene_
                ->images[static_cast<std::size_t>(
                    scene_->textures[static_cast<std::size_t>(lightmap.texture)].image)]
                .pixels;
        // At the light map's own resolution: its texel centres are the baked texels'.
        const Image prelit =
            renderPrelitTexture(*context_, renderer_, *chain, materialTechniqueMesh(*scene_, analysis_, p),
                                static_cast<std::uint32_t>(lightmapImage.width),
                                static_cast<std::uint32_t>(lightmapImage.height), lightmap.texCoord);
        const TextureSource source = prelitSource(*scene_, p);
        Texture texture =
            Texture::create2D(*context_, prelit, {.mipmaps = source.mipmaps, .name = chain->name});
        stats_.levelsUploaded += static_cast<int>(texture.mipLevels());
        ++stats_.texturesUploaded;
        renderer_.supplyTexture(source, std::move(texture));
        supplied_.push_back(source);
    }
}

SceneTechniqueRenderer::Look& SceneTechniqueRenderer::lookFor(const ViewLook& viewLook,
                                                              const LoadProgressCallback& progress) {
    if (const auto found = looks_.find(viewLook); found != looks_.end()) return *found->second;
    // Kept only once it is whole: a look whose lowering or upload throws leaves nothing behind.
    auto look = std::make_unique<Look>(Look{.look = viewLook});
    MaterialTechniqueOptions lowering = lowering_;
    lowering.look = viewLook;
    for (int p = 0; p < static_cast<int>(scene_->primitives.size()); ++p) {
        MaterialTechnique lowered = materialTechnique(*scene_, analysis_, p, lowering);
        const auto found =
            std::find_if(look->techniques.begin(), look->techniques.end(),
                         [&](const MaterialTechnique& t) { return t.technique == lowered.technique; });
        look->primitiveTechnique.push_back(static_cast<int>(found - look->techniques.begin()));
        if (found == look->techniques.end()) {
            look->techniques.push_back(std::move(lowered));
            look->firstPrimitive.push_back(p);
        }
    }
    // The environment behind the shaded looks (a debug view shows its input over the clear colour).
    if (sky_ && viewLook.debug == ViewDebug::None) {
        look->background = static_cast<int>(look->techniques.size());
        look->techniques.push_back(
            {.technique = backgroundOf(lowering_, viewLook.values),
             .baseDir = {},
             .notes = {"drawn first, on a sphere around the eye, behind the scene (--background)"}});
        look->firstPrimitive.push_back(-1);
    }
    for (const MaterialTechnique& t : look->techniques)
        look->valued.push_back(t.technique);
    std::vector<const Technique*> techniques;
    for (const MaterialTechnique& t : look->techniques)
        techniques.push_back(&t.technique);
    supplyImagesOf(techniques, progress);
    return *looks_.emplace(viewLook, std::move(look)).first->second;
}

const std::vector<MaterialTechnique>& SceneTechniqueRenderer::techniques() const {
    return current_->techniques;
}

const std::vector<int>& SceneTechniqueRenderer::primitiveTechnique() const {
    return current_->primitiveTechnique;
}

Technique SceneTechniqueRenderer::backgroundOf(const MaterialTechniqueOptions& lowering,
                                               ValueRange values) const {
    Technique sky = environmentBackground(
        *lowering.reflection, lowering.background == MaterialTechniqueOptions::Background::Blurred,
        lowering.environmentYawDegrees, lowering.exposure * lowering.environmentIntensity);
    sky.valueRange = values; // an HDR sky to the tone curve
    return sky;
}

namespace {

// Whether two lowerings of one technique differ in values only (what a preparation can take as uniforms).
bool sameShape(const Technique& a, const Technique& b) {
    if (a.stages.size() != b.stages.size() || a.passes.size() != b.passes.size()) return false;
    for (std::size_t p = 0; p < a.passes.size(); ++p)
        if (a.passes[p].stages.size() != b.passes[p].stages.size()) return false;
    return true;
}

} // namespace

void SceneTechniqueRenderer::applyValues(Look& look, const ViewSettings& settings) {
    const Look::Values values = Look::Values::of(settings);
    if (look.values == values) return;
    MaterialTechniqueOptions lowering = lowering_;
    lowering.look = look.look;
    lowering.exposure = values.exposure;
    lowering.environmentYawDegrees = values.environmentYawDegrees;
    lowering.environmentIntensity = values.environmentIntensity;
    bool reshaped = false;
    for (std::size_t t = 0; t < look.techniques.size(); ++t) { // a technique's primitives lower alike
        Technique valued =
            static_cast<int>(t) == look.background
                ? backgroundOf(lowering, look.look.values)
                : materialTechnique(*scene_, analysis_, look.firstPrimitive[t], lowering).technique;
        if (!sameShape(valued, look.techniques[t].technique)) {
            look.techniques[t].technique = valued;
            reshaped = true;
        }
        look.valued[t] = std::move(valued);
    }
    if (reshaped) look.prepared.reset(); // its plans are of the former stages
    look.values = values;
}

const std::vector<Plan>& SceneTechniqueRenderer::prepare(const RenderTarget& target, const SceneForm& form,
                                                         const ViewSettings& settings) {
    applyValues(lookFor(settings.look), settings);
    return prepare(target, form, settings.look);
}

const RenderTarget& SceneTechniqueRenderer::sceneTargetFor(const RenderTarget& target, const ViewLook& look) {
    const TargetFormat format = target.desc().format;
    const bool eightBit = format == TargetFormat::Rgba8Unorm || format == TargetFormat::Rgba8Srgb;
    if (look.values != ValueRange::Unbounded || !eightBit) return target;
    RenderTargetDesc desc = target.desc();
    desc.format = TargetFormat::Rgba16F; // 11 significant bits: finer than the 8-bit picture at every level
    if (!toneMapped_ || toneMapped_->desc() != desc)
        toneMapped_ = std::make_unique<RenderTarget>(*context_, desc);
    return *toneMapped_;
}

const std::vector<Plan>& SceneTechniqueRenderer::prepare(const RenderTarget& picture, const SceneForm& form,
                                                         const ViewLook& viewLook) {
    const RenderTarget& target = sceneTargetFor(picture, viewLook);
    Look& look = lookFor(viewLook);
    current_ = &look;
    if (look.prepared && look.prepared->form == form && look.prepared->output == target.desc())
        return look.prepared->plans;
    look.prepared.reset();
    Look::Prepared prepared{.form = form, .output = target.desc()};
    // AUTO: each technique's form measured on its own primitives, from the framed view
    // (chooseFormByMeasurement).
    const ViewFrame framed = orbitFrame(*scene_, static_cast<float>(target.desc().width) /
                                                     static_cast<float>(target.desc().height));
    for (std::size_t t = 0; t < look.techniques.size(); ++t) {
        MaterialTechnique& technique = look.techniques[t];
        Form chosen = form.form;
        if (static_cast<int>(t) == look.background && chosen == Form::Auto)
            chosen = Form::MultiTexture; // one stage
        // The multi-pass form's accumulation holds one sample per pixel: drawn into a multisampled target,
        // a covered sample of an edge pixel whose centre is not covered would take the accumulation's
        // background there (a dark fringe). AUTO then keeps the multi-texture form, without measuring the
        // other; MULTIPASS is refused.
        const bool multisampled = target.desc().samples > 1;
        const auto accumulates = [](const Plan& plan) {
            return plan.findTarget(PlanTarget::Kind::Accumulation).has_value();
        };
        if (multisampled && chosen == Form::Auto &&
            accumulates(compile(technique.technique,
                                {.form = Form::MultiPass, .intermediate = form.intermediate},
                                context_->capabilities()))) {
            chosen = Form::MultiTexture;
            technique.notes.push_back("multisampled: AUTO keeps the multi-texture form (the multi-pass "
                                      "form's accumulation has one sample per pixel)");
        }
        if (chosen == Form::Auto) {
            std::vector<TechniqueDraw> draws;
            for (std::size_t p = 0; p < scene_->primitives.size(); ++p)
                if (look.primitiveTechnique[p] == static_cast<int>(t))
                    draws.push_back({.mesh = meshes_[p].get(), .model = scene_->primitives[p].world});
            const AutoFormChoice choice = chooseFormByMeasurement(
                *context_, renderer_, technique.technique, draws, techniqueFrameOf(framed, ViewSettings{}),
                target, {.intermediate = form.intermediate, .baseDir = technique.baseDir});
            chosen = choice.form;
            // One such note, of the latest measurement: a look prepared again (a new size) measures again.
            std::erase_if(technique.notes,
                          [](const std::string& note) { return note.starts_with(kAutoNote); });
            technique.notes.push_back(std::string(kAutoNote) + std::string(formName(chosen)) + ": " +
                                      choice.why);
        }
        Plan plan = compile(technique.technique, {.form = chosen, .intermediate = form.intermediate},
                            context_->capabilities());
        if (multisampled && accumulates(plan))
            throw Error("technique \"" + technique.technique.name +
                        "\": its multi-pass form accumulates in a target of one sample per pixel, which " +
                        std::to_string(target.desc().samples) +
                        " samples per pixel cannot resolve; draw it multisampled in the multi-texture form");
        prepared.plans.push_back(std::move(plan));
        prepared.passes.push_back(
            renderer_.prepare(prepared.plans.back(), technique.technique, target.desc(), technique.baseDir));
    }
    look.prepared = std::move(prepared);
    return look.prepared->plans;
}

TechniqueFrame SceneTechniqueRenderer::techniqueFrameOf(const ViewFrame& frame,
                                                        const ViewSettings& settings) const {
    return {.cameraMatrices =
                CameraMatrices{.view = frame.view, .projection = frame.projection, .eye = frame.eye},
            // What classic shading and techniques from files are lit by (their lit primary colours), at the
            // exposure.
            .light = {.towardsLight = settings.lightDirection,
                      .color = settings.lightColor * settings.exposure,
                      .ambient = settings.ambient * settings.exposure},
            .clearColor = settings.clearColor,
            .imageLighting = FrameImageLighting{.lighting = &lighting_,
                                                .environmentFromWorld =
                                                    environmentFromWorld(settings.environmentYawDegrees),
                                                .exposure = settings.exposure,
                                                .environmentIntensity = settings.environmentIntensity,
                                                .punctual = punctualLightsOf(*scene_)}};
}

void SceneTechniqueRenderer::render(const RenderTarget& target, const ViewFrame& frame,
                                    const ViewSettings& settings, const SceneForm& form, GpuTimer* timer) {
    prepare(target, form, settings);
    context_->submitAndWait(
        [&](const vk::raii::CommandBuffer& cmd) { record(cmd, target, frame, settings, form, timer); });
}

void SceneTechniqueRenderer::record(const vk::raii::CommandBuffer& cmd, const RenderTarget& picture,
                                    const ViewFrame& frame, const ViewSettings& settings,
                                    const SceneForm& form, GpuTimer* timer) {
    const RenderTarget& target = sceneTargetFor(picture, settings.look);
    recordScene(cmd, target, frame, settings, form, timer);
    if (&target == &picture) return;
    const std::uint32_t scope = timer ? timer->begin(cmd, "tone curve") : 0;
    toneMap_.record(cmd, target, picture, settings.toneMapper);
    if (timer) timer->end(cmd, scope);
}

void SceneTechniqueRenderer::recordScene(const vk::raii::CommandBuffer& cmd, const RenderTarget& target,
                                         const ViewFrame& frame, const ViewSettings& settings,
                                         const SceneForm& form, GpuTimer* timer) {
    if (!target.desc().depth) throw Error("SceneTechniqueRenderer: the target needs a depth attachment");
    const auto found = looks_.find(settings.look);
    if (found == looks_.end() || !found->second->prepared || found->second->prepared->form != form ||
        found->second->prepared->output != target.desc())
        throw Error("SceneTechniqueRenderer::record: prepare() this target, form and look first");
    Look& look = *found->second;
    Look::Prepared& prepared = *look.prepared;
    if (look.values != Look::Values::of(settings))
        throw Error("SceneTechniqueRenderer::record: prepare() with these settings' values first");
    // Opaque and masked first in scene order, a technique's primitives in one draw list; blended ones after,
    // farthest first (by their bounds' centre), one at a time.
    std::vector<std::vector<TechniqueDraw>> opaque(look.techniques.size());
    std::vector<int> blended;
    for (std::size_t p = 0; p < scene_->primitives.size(); ++p) {
        const auto t = static_cast<std::size_t>(look.primitiveTechnique[p]);
        if (look.techniques[t].technique.blending.enable)
            blended.push_back(static_cast<int>(p));
        else
            opaque[t].push_back({.mesh = meshes_[p].get(), .model = scene_->primitives[p].world});
    }
    scene_->sortBackToFront(blended, frame.view);

    TechniqueFrame techniqueFrame = techniqueFrameOf(frame, settings);
    // A technique drawn again (blended primitives one at a time) is recorded with the same values and frame
    // each time, as recording into one buffer requires.
    std::vector<TechniqueDraw> blendedDraws;
    blendedDraws.reserve(blended.size());
    for (const int p : blended)
        blendedDraws.push_back({.mesh = meshes_[static_cast<std::size_t>(p)].get(),
                                .model = scene_->primitives[static_cast<std::size_t>(p)].world});
    // Techniques that draw into the output alone share one render pass on it (a render pass per technique
    // loads and stores the whole target each time); the others get their own passes between such runs.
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
        renderer_.record(prepared.passes[t], look.valued[t], draws, techniqueFrame, target, cmd, timer);
    };
    if (look.background >= 0) {
        // A sphere around the eye between the near and far planes (taken from the projection), where the
        // whole view sees its inside.
        const glm::mat4 inverse = glm::inverse(frame.projection);
        const auto depthAt = [&](float ndcZ) {
            const glm::vec4 p = inverse * glm::vec4(0.0f, 0.0f, ndcZ, 1.0f);
            return std::abs(p.z / p.w);
        };
        const float atZero = depthAt(0.0f), atOne = depthAt(1.0f);
        const float nearDistance = std::min(atZero, atOne), farDistance = std::max(atZero, atOne);
        const float radius = std::clamp(std::sqrt(nearDistance * farDistance), 4.0f * nearDistance,
                                        0.5f * std::max(farDistance, 8.0f * nearDistance));
        const TechniqueDraw sky{
            .mesh = sky_.get(),
            .model = glm::scale(glm::translate(glm::mat4(1.0f), frame.eye), glm::vec3(radius))};
        draw(static_cast<std::size_t>(look.background), std::span(&sky, 1));
    }
    for (std::size_t t = 0; t < look.techniques.size(); ++t)
        if (!opaque[t].empty()) draw(t, opaque[t]);
    for (std::size_t b = 0; b < blended.size(); ++b)
        draw(static_cast<std::size_t>(look.primitiveTechnique[static_cast<std::size_t>(blended[b])]),
             std::span(&blendedDraws[b], 1));
    close();
    if (first) { // nothing drawn: the frame is the clear colour
        target.beginRendering(cmd, 0, settings.clearColor);
        target.endRendering(cmd, 0);
    }
}

SceneTechniqueStats SceneTechniqueRenderer::stats() const {
    SceneTechniqueStats stats = stats_;
    stats.techniques = static_cast<int>(current_->techniques.size());
    stats.renderer = renderer_.counters();
    return stats;
}

} // namespace texgraph
