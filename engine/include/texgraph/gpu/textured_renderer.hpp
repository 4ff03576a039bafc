// The simplest renderer on the platform: meshes with one texture each, optionally lit by a directional
// light, drawn into a RenderTarget. It is what the demo scene and the platform's render tests use; the pass
// graph builds richer passes from the same pieces.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/gpu/gpu_mesh.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/sampler_desc.hpp"

#include <array>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <span>
#include <vector>

namespace texgraph {

class Context;
class GpuTimer;
class SamplerCache;
class ShaderCompiler;

struct TexturedDraw {
    const GpuMesh* mesh = nullptr;
    const Texture* texture = nullptr;
    SamplerDesc sampler;
    glm::mat4 model{1.0f};
    glm::vec2 uvScale{1.0f};
    glm::vec2 uvOffset{0.0f};
    float specular = 0.0f;
    float shininess = 32.0f;
    bool lit = true;
};

struct TexturedScene {
    Camera camera;
    DirectionalLight light;
    std::array<float, 4> clearColor{0.0f, 0.0f, 0.0f, 1.0f};
};

class TexturedRenderer {
public:
    TexturedRenderer(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers,
                     const PipelineCache* pipelineCache = nullptr);
    ~TexturedRenderer();

    // Renders every draw into `target` (layer 0), clearing it first. When `timer` is given, the pass is timed
    // as one scope named "textured".
    void render(const RenderTarget& target, const TexturedScene& scene, std::span<const TexturedDraw> draws,
                GpuTimer* timer = nullptr);

private:
    struct PipelineKey {
        vk::Format color;
        vk::SampleCountFlagBits samples;
        bool depth;
        bool lit;
        auto operator<=>(const PipelineKey&) const = default;
    };
    const GraphicsPipeline& pipelineFor(const PipelineKey& key);

    const Context* context_;
    ShaderCompiler* shaders_;
    SamplerCache* samplers_;
    const PipelineCache* pipelineCache_;
    std::map<PipelineKey, std::unique_ptr<GraphicsPipeline>>
        pipelines_; // built on first use: only what is drawn
};

} // namespace texgraph
