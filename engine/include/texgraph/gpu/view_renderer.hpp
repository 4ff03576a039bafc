// Draws a ViewScene: uploads only what the analysis names (meshes, the used textures, each image once per
// colour space it is read in), compiles a pipeline per variant on first use, and renders a frame in two
// passes: opaque and masked primitives, then blended ones sorted back to front.
#pragma once

#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/gpu/gpu_mesh.hpp"
#include "texgraph/gpu/image_lighting.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/image_lighting.hpp"
#include "texgraph/view_analysis.hpp"
#include "texgraph/view_scene.hpp"

#include <array>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace texgraph {

class Context;
class GpuTimer;
class SamplerCache;
class ShaderCompiler;

// What a debug view shows instead of the shaded colour, in the order the shader numbers them.
enum class ViewDebug {
    None,
    BaseColor,
    Normal,
    Metallic,
    Roughness,
    Occlusion,
    Emissive,
    TexCoord0,
    TexCoord1
};
inline constexpr ViewDebug kViewDebugViews[] = {
    ViewDebug::None,     ViewDebug::BaseColor, ViewDebug::Normal,
    ViewDebug::Metallic, ViewDebug::Roughness, ViewDebug::Occlusion,
    ViewDebug::Emissive, ViewDebug::TexCoord0, ViewDebug::TexCoord1};
std::string_view viewDebugName(ViewDebug view); // "none", "base-color", "normal", ... "uv0", "uv1"
std::optional<ViewDebug> viewDebugFromName(std::string_view name);

// Where the camera is: view and projection matrices (the engine's clip convention, camera.hpp) and the eye.
struct ViewFrame {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
};
// Looks at the centre of the scene's bounds from `yawDegrees` about +y (0: from +z, glTF's front) and
// `pitchDegrees` above the horizon; `distance` 0: the nearest at which the whole bounding box is in view
// (45 degrees vertically), plus 5%.
// `pan` moves the point looked at (and the camera with it) from the bounds' centre.
ViewFrame orbitFrame(const ViewScene& scene, float aspect, float yawDegrees = 0.0f, float pitchDegrees = 0.0f,
                     float distance = 0.0f, glm::vec3 pan = glm::vec3(0.0f));
// The file's camera (its aspect ratio where it has one, else `aspect`; an infinite far plane is made finite
// at 1e4 times the near one, beyond any scene it was framed for).
ViewFrame cameraFrame(const ViewCamera& camera, float aspect);

struct ViewSettings {
    ViewShading shading = ViewShading::Pbr;
    ViewDebug debug = ViewDebug::None;
    float exposure = 1.0f;
    std::array<float, 4> clearColor{0.1f, 0.1f, 0.1f, 1.0f}; // linear
    // Classic shading's light, in glTF's frame (towards the light).
    glm::vec3 lightDirection{0.3f, 0.8f, 0.5f};
    glm::vec3 lightColor{1.0f};
    glm::vec3 ambient{0.25f};
};

struct ViewRendererStats {
    int pipelinesBuilt = 0;
    int texturesUploaded = 0; // one per image and colour space it is read in
    int levelsUploaded = 0;   // their mip levels: a full chain, or level 0 where no sampler reads the others
    int meshesUploaded = 0;
};

class ViewRenderer {
public:
    ViewRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                 const ViewScene& scene, const PrefilteredEnvironment& environment,
                 const PipelineCache* pipelineCache = nullptr, const LoadProgressCallback& progress = {});
    ~ViewRenderer();
    ViewRenderer(const ViewRenderer&) = delete;
    ViewRenderer& operator=(const ViewRenderer&) = delete;

    // The analysis for a shading (the same variants, shaded one way or the other).
    const ViewAnalysis& analysis(ViewShading shading) const;
    // Compiles every variant of `shading` for `target` now (a benchmark's cold and warm compile time).
    void prepare(const RenderTarget& target, ViewShading shading);
    // Renders one frame into `target` (layer 0), clearing it first, and waits for it. When `timer` is
    // given, the frame is timed as one scope named "view".
    void render(const RenderTarget& target, const ViewFrame& frame, const ViewSettings& settings,
                GpuTimer* timer = nullptr);
    // Records the same frame into `cmd`; `render` is this plus a submit. The uniform data lives in the
    // renderer until the next record.
    void record(const vk::raii::CommandBuffer& cmd, const RenderTarget& target, const ViewFrame& frame,
                const ViewSettings& settings);

    const ViewRendererStats& stats() const { return stats_; }

private:
    struct PipelineKey {
        ViewVariantKey variant;
        vk::Format color;
        vk::SampleCountFlagBits samples;
        auto operator<=>(const PipelineKey&) const = default;
    };
    const GraphicsPipeline& pipelineFor(const PipelineKey& key);
    const Texture* textureFor(int texture, MaterialSlot slot) const;

    const Context* context_;
    ShaderCompiler* shaders_;
    SamplerCache* samplers_;
    const PipelineCache* pipelineCache_;
    const ViewScene* scene_;
    std::array<ViewAnalysis, 2> analyses_;                 // by ViewShading
    std::vector<std::unique_ptr<GpuMesh>> meshes_;         // per primitive
    std::map<std::pair<int, ColorSpace>, Texture> images_; // per image and colour space read in
    std::optional<GpuImageLighting> lighting_;
    GpuBuffer materials_; // every material's block, one aligned slice each (the default material last)
    vk::DeviceSize materialStride_ = 0;
    GpuBuffer frameBlock_;
    std::map<PipelineKey, std::unique_ptr<GraphicsPipeline>> pipelines_;
    ViewRendererStats stats_;
};

} // namespace texgraph
