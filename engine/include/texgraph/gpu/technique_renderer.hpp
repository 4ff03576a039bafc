// Runs a plan the way a frame graph does: prepared once (the textures its technique names, the shaders and
// pipelines of each pass, the intermediate targets the plan describes, uniform and descriptor storage), then
// recorded per frame, writing only uniforms and commands.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/gpu/gpu_environment.hpp"
#include "texgraph/gpu/gpu_mesh.hpp"
#include "texgraph/gpu/image_lighting.hpp"
#include "texgraph/image_lighting.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"
#include "texgraph/texture_source_images.hpp"

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <string>

namespace texgraph {

class Context;
class GpuTimer;
class SamplerCache;
class ShaderCompiler;

struct TechniqueDraw {
    const GpuMesh* mesh = nullptr;
    glm::mat4 model{1.0f};
};

// One face of a cube map seen from `center` (cube_faces.hpp's 90-degree frustum), in place of the camera.
struct CubeFaceCamera {
    int face = 0; // Vulkan layer order +X, -X, +Y, -Y, +Z, -Z
    glm::vec3 center{0.0f};
    float nearPlane = 0.01f, farPlane = 1000.0f;
};

// What METALLIC_ROUGHNESS stages are lit by: image lighting on the device, the rotation from the
// technique's world to the map's frame (environment_map.hpp's, +z up; a glTF scene's world is +y up) and the
// exposure that scales the lit colour.
struct FrameImageLighting {
    const GpuImageLighting* lighting = nullptr;
    glm::mat3 environmentFromWorld{1.0f};
    float exposure = 1.0f;
    float environmentIntensity = 1.0f; // scales the environment's light (irradiance and prefiltered cube)
    // KHR_lights_punctual lights, world space, that techniques with LightModel::punctualLights add (the
    // first kMaxPunctualLights).
    std::vector<PunctualLight> punctual;
};

// A camera given by its matrices (a glTF file's camera, a viewer's orbit) and world position.
struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
};

struct TechniqueFrame {
    Camera camera;
    std::optional<CameraMatrices> cameraMatrices; // set: drawn with these instead of `camera`
    DirectionalLight light;
    std::array<float, 4> clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    bool clearOutput = true; // false: draw over what the output holds (several techniques in one image)
    // Set: the technique is drawn into this face of a cube output (a scene being captured), as seen from its
    // centre. Face views mirror the world, so these draws are not culled.
    std::optional<CubeFaceCamera> cubeFace;
    // What stages whose environment comes from SCENE sample: a map rendered from the scene (captured, and
    // converted where the stage reads another kind). Its kind must be the stage's.
    std::optional<EnvironmentView> sceneEnvironment;
    // What lit stages (METALLIC_ROUGHNESS) read; a technique with one needs it.
    std::optional<FrameImageLighting> imageLighting;
    // The caller has begun rendering into the output (layer 0) and will end it: the passes draw into it
    // without a render pass of their own (several techniques in one), and time nothing. Only for a plan
    // that draws into the output alone (PreparedTechnique::drawsOnlyIntoOutput).
    bool insideOutputRendering = false;
};

// The vertices the tessellator makes of one triangle patch at `level` on every edge and inside.
std::uint32_t tessellatedVerticesPerPatch(int level);

// How many triangle patches one tessellated draw may hold at `level` so that it makes at most 65,536
// vertices: lavapipe drops the patches past that silently (measured: at level 16, 302 patches draw whole
// and 303 lose some; at 32, 80 and 81; at 64, 20 and 21).
std::uint32_t tessellatedPatchesPerDraw(int level);

class TechniqueRenderer;

// Everything a frame of one plan needs, made once by TechniqueRenderer::prepare: the shader variants and
// pipelines of its passes, its textures, its intermediate targets, its uniform storage and the descriptors
// of every pass. A frame then only writes uniforms and records commands. Move-only; valid while the renderer
// that made it lives (its textures, pipelines and targets are the renderer's, shared with other plans).
class PreparedTechnique {
public:
    PreparedTechnique(PreparedTechnique&&) noexcept;
    PreparedTechnique& operator=(PreparedTechnique&&) noexcept;
    ~PreparedTechnique();

    const Plan& plan() const;
    // Every pass draws into the output (no intermediate, no cube map): it can share a render pass.
    bool drawsOnlyIntoOutput() const;
    // The output this was prepared for: a frame must render into a target of this description.
    const RenderTargetDesc& output() const;

private:
    friend class TechniqueRenderer;
    struct State;
    explicit PreparedTechnique(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

// What a renderer has made so far: in steady state, rendering the same plans again adds nothing.
struct TechniqueRendererCounters {
    std::size_t preparations = 0;    // plans prepared (each generates its passes' shaders once)
    std::size_t variants = 0;        // distinct shader variants compiled
    std::size_t pipelines = 0;       // graphics pipelines made
    std::size_t intermediates = 0;   // intermediate targets made (shared by every plan that fits them)
    std::size_t textures = 0;        // textures, bump maps and displacement heights uploaded
    std::size_t uniformBuffers = 0;  // uniform buffers made (by preparations only)
    bool operator==(const TechniqueRendererCounters&) const = default;
};

class TechniqueRenderer {
public:
    TechniqueRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                      const PipelineCache* pipelineCache = nullptr);
    ~TechniqueRenderer();
    TechniqueRenderer(TechniqueRenderer&&) noexcept;
    TechniqueRenderer& operator=(TechniqueRenderer&&) = delete;

    // Prepares `plan` of `technique` for outputs described by `output`. Everything that can fail (files,
    // shaders, pipelines, device limits) fails here, with a texgraph::Error.
    PreparedTechnique prepare(const Plan& plan, const Technique& technique, const RenderTargetDesc& output,
                              const std::filesystem::path& baseDir = {});

    // One frame of a prepared plan into `output` (of the prepared description). The uniforms come from
    // `technique`, which must be the prepared one or differ from it only in values the shaders read as
    // uniforms (texture matrices, constants, texgen planes, material, alpha reference, blend constants);
    // anything else needs a new preparation. With a timer, every pass is one scope.
    void render(PreparedTechnique& prepared, const Technique& technique, std::span<const TechniqueDraw> draws,
                const TechniqueFrame& frame, const RenderTarget& output, GpuTimer* timer = nullptr);

    // The same recorded into `cmd`, which the caller began and submits: a scene's techniques in one command
    // buffer. The uniforms are written now, into the preparation's storage, so a preparation recorded twice
    // before the submit must be recorded with the same technique values and frame both times (other draws
    // are fine). With a timer, reset on `cmd` by the caller, every pass is one scope.
    void record(PreparedTechnique& prepared, const Technique& technique, std::span<const TechniqueDraw> draws,
                const TechniqueFrame& frame, const RenderTarget& output, const vk::raii::CommandBuffer& cmd,
                GpuTimer* timer = nullptr);

    // The same through a cache of preparations, found by equal plan, technique, output description and base
    // directory (a comparison, no allocation): the first frame of a plan prepares it, later ones only record.
    // A technique whose values change every frame should be prepared once and rendered as above.
    void render(const Plan& plan, const Technique& technique, std::span<const TechniqueDraw> draws,
                const TechniqueFrame& frame, const RenderTarget& output, GpuTimer* timer = nullptr,
                const std::filesystem::path& baseDir = {});

    // Patches per tessellated draw: 0 (the default) splits as tessellatedPatchesPerDraw says; a larger
    // number splits less, which only shows what the split prevents.
    void setTessellatedPatchesPerDraw(std::uint32_t patches) { tessellatedPatchesPerDraw_ = patches; }

    // An image for SUPPLIED texture sources named `name` (a glTF file's decoded image): textures and bump
    // maps are made from it, in the colour space each source reads it in, when a preparation needs them. It
    // must outlive the renderer.
    void supplyImage(std::string name, const Image& image);
    // A texture the caller made for a SUPPLIED `source` (its colour space and mip levels as the source says),
    // used instead of one made from the supplied image: a scene's mip chains can be made on every core.
    void supplyTexture(const TextureSource& source, Texture texture);

    // Distinct shader variants (vertex + fragment pairs) this renderer has compiled.
    std::size_t variantCount() const;
    TechniqueRendererCounters counters() const;

    struct Resources; // what every preparation shares; defined by the renderer's sources

private:
    std::unique_ptr<Resources> resources_;
    std::uint32_t tessellatedPatchesPerDraw_ = 0;
};

} // namespace texgraph
