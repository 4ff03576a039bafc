// texgraph's entry point on a device: the context, the shader compiler, the sampler cache and the driver's
// pipeline cache, made once and shared by every renderer the engine hands out. A program makes one Engine and
// asks it for renderers; the parts stay reachable for what renderers do not cover (textures, targets,
// readback).
#pragma once

#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/pipeline.hpp"
#include "texgraph/gpu/sampler_cache.hpp"
#include "texgraph/gpu/scene_technique_renderer.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/gpu/textured_renderer.hpp"
#include "texgraph/shader_compiler.hpp"

#include <filesystem>
#include <memory>

namespace texgraph {

struct EngineOptions {
    ContextOptions context; // the device (lavapipe by default), validation, window-system extensions
    // Where compiled shaders and the pipeline cache are kept; empty: defaultCacheDirectory().
    std::filesystem::path cacheDir;
    // False: neither cache is read or written (every shader and pipeline is compiled afresh).
    bool useCache = true;
    std::filesystem::path shaderDir; // empty: defaultShaderDirectory()
};

// The folder the engine keeps its caches in (shaders, pipelines; programs keep theirs beside them, such as
// prefiltered environments): options.cacheDir, or defaultCacheDirectory() when that is empty.
std::filesystem::path cacheDirectoryOf(const EngineOptions& options);

class Engine {
public:
    explicit Engine(const EngineOptions& options = {});
    ~Engine();
    // Renderers and samplers keep the engine's address.
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    const Context& context() const { return context_; }
    Context& context() { return context_; }
    ShaderCompiler& shaders() { return shaders_; }
    SamplerCache& samplers() { return samplers_; }
    // The driver's pipeline cache, one file per device and driver under the cache directory (in memory only
    // without the cache).
    const PipelineCache& pipelineCache() const { return *pipelineCache_; }

    // Renderers over the engine's shared parts; each keeps its own shader variants, pipelines and textures.
    TechniqueRenderer techniqueRenderer();
    TexturedRenderer texturedRenderer();
    SceneTechniqueRenderer sceneTechniqueRenderer(const ViewScene& scene,
                                                  const PrefilteredEnvironment& environment,
                                                  const LoadProgressCallback& progress = {},
                                                  const MaterialTechniqueOptions& lowering = {});

    // Destroys what the engine made (pipeline cache, saved first; samplers) and then the device, keeping the
    // instance and its validation counter, so that a caller can check that nothing leaked. Every renderer,
    // texture and target made from the engine must be gone; the engine is unusable after.
    void destroyDevice();

private:
    // Destroyed in reverse: the pipeline cache first (it saves itself), the context last.
    Context context_;
    ShaderCompiler shaders_;
    SamplerCache samplers_;
    std::unique_ptr<PipelineCache> pipelineCache_;
};

} // namespace texgraph
