// Runs a plan: loads the textures its technique names (once), generates and compiles the shaders of each pass
// (once per distinct variant), makes the intermediate targets the plan asks for, and records every pass.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/gpu/gpu_environment.hpp"
#include "texgraph/gpu/gpu_mesh.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"
#include "texgraph/texture_source_images.hpp"

#include <filesystem>
#include <glm/glm.hpp>
#include <map>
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

struct TechniqueFrame {
    Camera camera;
    DirectionalLight light;
    std::array<float, 4> clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    bool clearOutput = true; // false: draw over what the output holds (several techniques in one image)
    // Set: the technique is drawn into this face of a cube output (a scene being captured), as seen from its
    // centre. Face views mirror the world, so these draws are not culled.
    std::optional<CubeFaceCamera> cubeFace;
    // What stages whose environment comes from SCENE sample: a map rendered from the scene (captured, and
    // converted where the stage reads another kind). Its kind must be the stage's.
    std::optional<EnvironmentView> sceneEnvironment;
};

// The vertices the tessellator makes of one triangle patch at `level` on every edge and inside.
std::uint32_t tessellatedVerticesPerPatch(int level);

// How many triangle patches one tessellated draw may hold at `level` so that it makes at most 65,536
// vertices: lavapipe drops the patches past that silently (measured: at level 16, 302 patches draw whole
// and 303 lose some; at 32, 80 and 81; at 64, 20 and 21).
std::uint32_t tessellatedPatchesPerDraw(int level);

class TechniqueRenderer {
public:
    TechniqueRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                      const PipelineCache* pipelineCache = nullptr);
    ~TechniqueRenderer();

    // Renders `technique` as lowered in `plan` into `output`. With a timer, every pass is one scope.
    void render(const Plan& plan, const Technique& technique, std::span<const TechniqueDraw> draws,
                const TechniqueFrame& frame, const RenderTarget& output, GpuTimer* timer = nullptr,
                const std::filesystem::path& baseDir = {});

    // Patches per tessellated draw: 0 (the default) splits as tessellatedPatchesPerDraw says; a larger
    // number splits less, which only shows what the split prevents.
    void setTessellatedPatchesPerDraw(std::uint32_t patches) { tessellatedPatchesPerDraw_ = patches; }

    // Distinct shader variants (vertex + fragment pairs) this renderer has compiled.
    std::size_t variantCount() const { return variants_.size(); }

private:
    struct Variant;
    struct Intermediates;
    struct BumpTexture {
        Texture texture;
        float range = 1.0f;
    };
    const Texture& textureFor(const TextureSource& source, const std::filesystem::path& baseDir);
    const BumpTexture& bumpTextureFor(const BumpMapping& bump, const std::filesystem::path& baseDir);
    const Variant& variantFor(const struct GeneratedPass& generated);
    const GraphicsPipeline& pipelineFor(const Variant& variant, const struct GeneratedPass& generated,
                                        const PlanPass& pass, const RenderTarget& target, bool mirrored,
                                        CullMode cull);

    const Context* context_;
    ShaderCompiler* shaders_;
    SamplerCache* samplers_;
    const PipelineCache* pipelineCache_;
    std::uint32_t tessellatedPatchesPerDraw_ = 0;
    std::map<std::string, std::unique_ptr<Texture>> textures_;
    std::map<std::string, std::unique_ptr<BumpTexture>> bumpTextures_;
    std::map<std::string, std::unique_ptr<Variant>> variants_;
    std::map<std::string, std::unique_ptr<GraphicsPipeline>> pipelines_;
    std::unique_ptr<GpuMesh> cubeBox_; // what cube-map passes draw, made on first use
};

} // namespace texgraph
