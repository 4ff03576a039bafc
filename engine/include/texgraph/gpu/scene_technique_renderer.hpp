// Draws a glTF scene through the pass graph: every primitive's material lowered to a technique
// (material_technique.hpp), the distinct techniques compiled to plans in the form and intermediate asked
// for and run by one TechniqueRenderer, opaque and masked primitives first, blended ones back to front. Only
// the images the techniques read are uploaded, each once per colour space and mip choice.
#pragma once

#include "texgraph/gpu/image_lighting.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/gpu/view_renderer.hpp"
#include "texgraph/material_technique.hpp"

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
    // `lowering` says how materials become techniques (its exposure is the frame's, ViewSettings::exposure).
    SceneTechniqueRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                           const ViewScene& scene, const PrefilteredEnvironment& environment,
                           const PipelineCache* pipelineCache = nullptr,
                           const LoadProgressCallback& progress = {},
                           const MaterialTechniqueOptions& lowering = {});
    ~SceneTechniqueRenderer();
    SceneTechniqueRenderer(const SceneTechniqueRenderer&) = delete;
    SceneTechniqueRenderer& operator=(const SceneTechniqueRenderer&) = delete;

    // The distinct techniques, in order of first use, and which one each primitive is drawn with.
    const std::vector<MaterialTechnique>& techniques() const { return techniques_; }
    const std::vector<int>& primitiveTechnique() const { return primitiveTechnique_; }
    // Each technique's plan for `form` on targets like `target` (compiled now, with its shaders and
    // pipelines): what --explain prints and the first frame would otherwise do.
    const std::vector<Plan>& prepare(const RenderTarget& target, const SceneForm& form);
    // One frame into `target` (cleared first), waited for. Debug views other than none and classic shading
    // are the glTF viewer's own shader's (ViewRenderer); this draws settings' exposure and clear colour.
    // With a timer, every pass of every technique is one scope (a frame's GPU time is their sum).
    void render(const RenderTarget& target, const ViewFrame& frame, const ViewSettings& settings,
                const SceneForm& form, GpuTimer* timer = nullptr);

    SceneTechniqueStats stats() const;

private:
    struct Prepared;
    const ViewScene* scene_;
    const Context* context_;
    ViewAnalysis analysis_;
    MaterialTechniqueOptions lowering_;
    std::vector<MaterialTechnique> techniques_;
    std::vector<int> primitiveTechnique_;
    std::vector<int> firstPrimitive_;              // per technique, a primitive it was lowered from
    std::vector<std::unique_ptr<GpuMesh>> meshes_; // per primitive
    GpuImageLighting lighting_;
    TechniqueRenderer renderer_;
    std::unique_ptr<Prepared> prepared_;
    SceneTechniqueStats stats_;
};

} // namespace texgraph
