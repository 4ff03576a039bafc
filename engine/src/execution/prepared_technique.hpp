// A prepared plan: every pass with its shaders, pipelines, target, descriptors and uniform storage resolved,
// so that a frame writes uniforms and records, and nothing else.
#pragma once

#include "shaders/shader_generator.hpp"
#include "technique_resources.hpp"
#include "texgraph/gpu/gpu_memory.hpp"

#include <array>
#include <optional>
#include <vector>

namespace texgraph {

struct PreparedPass {
    const PlanPass* pass = nullptr; // in State::plan
    GeneratedPass generated; // its slots, units and reads say how the uniforms and descriptors are laid out
    const ShaderVariant* variant = nullptr;
    PipelineKey pipelineKey;                            // mirrored or not is the frame's
    std::array<const GraphicsPipeline*, 2> pipelines{}; // [mirrored], made on the first frame that needs it
    const RenderTarget* target = nullptr;               // nullptr: the frame's output
    GpuBuffer uniforms;                                 // the pass block, host-visible and mapped
    float bumpRange = 1.0f;
    std::vector<vk::DescriptorImageInfo> images; // units, reads, bump map, displacement height
    std::vector<std::pair<std::size_t, const TextureSource*>>
        sceneImages; // images[i] is the frame's environment
    // images[i] and [i + 1] are the frame's prefiltered cube and albedo table (METALLIC_ROUGHNESS).
    std::optional<std::size_t> imageLightingImages;
    std::vector<vk::DescriptorBufferInfo> frameInfos; // per layer drawn: the frame block it reads
    vk::DescriptorBufferInfo passInfo;
    std::vector<vk::WriteDescriptorSet> writes; // [0] frame block, [1] pass block, then images
    bool cube = false;                          // draws the capture box into six faces
    int cubeFrames = -1;                        // first of its six face frame blocks in State
    glm::vec3 cubeCenter{0.0f};
};

struct PreparedTechnique::State {
    Plan plan;
    Technique technique; // as prepared: the cache's key, and what the frame's technique must match in shape
    RenderTargetDesc output;
    std::filesystem::path baseDir;
    // Frame blocks: [0] the camera's (or the cube face's), then six per cube-map pass.
    std::vector<GpuBuffer> frameBlocks;
    std::vector<PreparedPass> passes;
};

} // namespace texgraph
