// Draws a glTF scene through the pass graph: every primitive's material lowered to a technique
// (material_technique.hpp), the distinct techniques compiled to plans in the form and intermediate asked
// for and run by one TechniqueRenderer, opaque and masked primitives first, blended ones back to front. Only
// the images the techniques read are uploaded, each once per colour space and mip choice.
#pragma once

#include "texgraph/gpu/image_lighting.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/gpu/tone_map_pass.hpp"
#include "texgraph/material_technique.hpp"
#include "texgraph/view_frame.hpp"

#include <map>
#include <memory>
#include <vector>

namespace texgraph {

struct SceneForm {
    Form form = Form::MultiTexture;
    IntermediatePrecision intermediate = IntermediatePrecision::Rgba16F;
    bool operator==(const SceneForm&) const = default;
};

struct SceneTechniqueStats {
    int techniques = 0;       // distinct techniques (primitives whose lowering is equal share one)
    int texturesUploaded = 0; // one per image, colour space and mip choice a technique reads
    int levelsUploaded = 0;
    TechniqueRendererCounters renderer; // plans prepared, variants, pipelines, intermediates
};

class SceneTechniqueRenderer {
public:
    // `lowering` says how materials become techniques: its look is the first one drawn (each frame's
    // settings choose theirs), its exposure is the frame's (ViewSettings::exposure).
    SceneTechniqueRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                           const ViewScene& scene, const PrefilteredEnvironment& environment,
                           const PipelineCache* pipelineCache = nullptr,
                           const LoadProgressCallback& progress = {},
                           const MaterialTechniqueOptions& lowering = {});
    ~SceneTechniqueRenderer();
    SceneTechniqueRenderer(const SceneTechniqueRenderer&) = delete;
    SceneTechniqueRenderer& operator=(const SceneTechniqueRenderer&) = delete;

    // The distinct techniques of the look last prepared (at first, the lowering's), in order of first use,
    // and which one each primitive is drawn with.
    const std::vector<MaterialTechnique>& techniques() const;
    const std::vector<int>& primitiveTechnique() const;
    // Each technique's plan for `form` on targets like `target`, for `look` (lowered, its images uploaded and
    // its techniques compiled now, with their shaders and pipelines; a look once prepared is kept): what
    // --explain prints and what the first frame would otherwise do. Form::Auto measures both forms of each
    // technique on its primitives, from the framed view, and notes the choice in the technique's notes.
    const std::vector<Plan>& prepare(const RenderTarget& target, const SceneForm& form, const ViewLook& look);
    const std::vector<Plan>& prepare(const RenderTarget& target, const SceneForm& form) {
        return prepare(target, form, lowering_.look);
    }
    // The same for settings' look with settings' values (exposure, the environment's turn and intensity)
    // lowered into its techniques: what record() needs. A value that changes a technique's stages (an
    // exposure stage, which an exposure of 1 needs none of) prepares its look again.
    const std::vector<Plan>& prepare(const RenderTarget& target, const SceneForm& form,
                                     const ViewSettings& settings);
    // One frame into `target` (cleared first) in settings' look, waited for. With a timer, every pass of
    // every technique is one scope (a frame's GPU time is their sum). A look of UNBOUNDED values on an 8-bit
    // target is drawn into a float target of its size and brought into the target by settings' tone curve
    // (ToneMapPass); on a float target its values are kept linear, untouched.
    void render(const RenderTarget& target, const ViewFrame& frame, const ViewSettings& settings,
                const SceneForm& form, GpuTimer* timer = nullptr);
    // The same frame recorded into `cmd` (a window's frame), after prepare() for that target, form and
    // settings; throws texgraph::Error otherwise. Its values live in the renderer until the next record.
    void record(const vk::raii::CommandBuffer& cmd, const RenderTarget& target, const ViewFrame& frame,
                const ViewSettings& settings, const SceneForm& form, GpuTimer* timer = nullptr);

    // After poseViewScene on the scene: the device copies of its skinned and morphed primitives made again
    // from their posed meshes (rigid ones move by their world matrices, which every frame reads).
    void updatePose();

    SceneTechniqueStats stats() const;

private:
    struct Look;
    Look& lookFor(const ViewLook& look, const LoadProgressCallback& progress = {});
    // Lowers the look's techniques again where settings' values differ from those they hold.
    void applyValues(Look& look, const ViewSettings& settings);
    Technique backgroundOf(const MaterialTechniqueOptions& lowering, ValueRange values) const;
    // Uploads and supplies the scene's images the techniques read that are not supplied yet.
    void supplyImagesOf(const std::vector<const Technique*>& techniques,
                        const LoadProgressCallback& progress);
    // What the technique renderer draws a frame of the scene with.
    TechniqueFrame techniqueFrameOf(const ViewFrame& frame, const ViewSettings& settings) const;
    // Where a look is drawn on `target`: the target, or the float target a tone curve reads (made to match).
    const RenderTarget& sceneTargetFor(const RenderTarget& target, const ViewLook& look);
    void recordScene(const vk::raii::CommandBuffer& cmd, const RenderTarget& target, const ViewFrame& frame,
                     const ViewSettings& settings, const SceneForm& form, GpuTimer* timer);
    // lowering.prelit: every light-mapped primitive's pre-lit texture, baked on the device.
    void bakePrelitTextures(const LoadProgressCallback& progress);
    const ViewScene* scene_;
    const Context* context_;
    ViewAnalysis analysis_;
    MaterialTechniqueOptions lowering_;
    std::vector<std::unique_ptr<GpuMesh>> meshes_; // per primitive
    std::unique_ptr<GpuMesh> sky_;                 // the environment background's sphere, where one is drawn
    std::vector<TextureSource> supplied_;          // the images supplied to the renderer so far
    GpuImageLighting lighting_;
    TechniqueRenderer renderer_;
    std::unique_ptr<RenderTarget> toneMapped_; // the float target tone-mapped looks are drawn into
    ToneMapPass toneMap_;
    std::map<ViewLook, std::unique_ptr<Look>> looks_;
    Look* current_ = nullptr;
    SceneTechniqueStats stats_;
};

} // namespace texgraph
