// Environment maps on the device, and the passes that make them from one another. A GpuEnvironment is a map
// that passes render into (a cube target with depth, for capturing a scene, or one colour target per layer
// of a 2D representation); an EnvironmentView is what a pass samples, whoever owns the images. The
// conversion pass makes any representation from any other, texel by texel, with environment_map.hpp's
// formulas (mirrored in shaders/include/environment_lookup.glsl): the GPU form of convertEnvironment.
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/texture.hpp"

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;
class SamplerCache;
class ShaderCompiler;
class GraphicsPipeline;

// The images of one environment map as a pass samples them: one cube view for CUBE, one 2D view per layer
// otherwise. Non-owning.
struct EnvironmentView {
    EnvironmentMapKind kind = EnvironmentMapKind::Cube;
    std::vector<vk::ImageView> layers;
};

// A map on the device that passes render into, linear float.
class GpuEnvironment {
public:
    GpuEnvironment(const Context& context, EnvironmentMapKind kind, int size,
                   TargetFormat format = TargetFormat::Rgba16F);

    EnvironmentMapKind kind() const { return kind_; }
    int size() const { return size_; }
    // CUBE: the one cube target (6 layers, with depth); otherwise the target of `layer`.
    const RenderTarget& target(int layer = 0) const;
    EnvironmentView view() const;
    // Every layer copied back to the CPU as RGBA float.
    EnvironmentImages readback(const Context& context) const;

private:
    EnvironmentMapKind kind_;
    int size_;
    std::vector<std::unique_ptr<RenderTarget>> targets_;
};

// A CPU map uploaded as textures (level 0 only), for sampling and for converting on the device.
class EnvironmentTextures {
public:
    EnvironmentTextures(const Context& context, const EnvironmentImages& map);
    EnvironmentView view() const;

private:
    EnvironmentMapKind kind_;
    std::vector<Texture> textures_;
};

// How a conversion reads its sources: in the direction itself, or warped for probes captured at other points
// (each probe looked up towards where the ray from `target` leaves the proxy box, the box of the scene that
// the probes saw: parallax-corrected probes).
struct ProbeWarp {
    glm::vec3 target{0.0f};
    glm::vec3 boxMin{-1.0f}, boxMax{1.0f};
    std::array<glm::vec3, 4> probes{};
};

// Up to four sources of one kind and their weights (a probe blend); one source of weight 1 is a conversion.
struct EnvironmentBlend {
    std::vector<EnvironmentView> sources;
    std::vector<float> weights;
    std::optional<ProbeWarp> warp;
};

class EnvironmentConverter {
public:
    EnvironmentConverter(const Context& context, ShaderCompiler& shaders, SamplerCache& samplers);
    ~EnvironmentConverter();

    // Renders every layer of `destination` from `source`: each texel the mean of samples x samples bilinear
    // lookups (seamless across cube faces, wrapping around lat/long's seam).
    void convert(const EnvironmentView& source, const GpuEnvironment& destination, int samples = 2);
    // The same from a weighted sum of sources of one kind, optionally warped.
    void blend(const EnvironmentBlend& blend, const GpuEnvironment& destination, int samples = 2);

private:
    const GraphicsPipeline& pipelineFor(EnvironmentMapKind from, EnvironmentMapKind to,
                                        const RenderTarget& target);

    const Context* context_;
    ShaderCompiler* shaders_;
    SamplerCache* samplers_;
    std::map<std::string, std::unique_ptr<GraphicsPipeline>> pipelines_;
};

} // namespace texgraph
