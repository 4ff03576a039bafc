#include "texgraph/gpu/engine.hpp"

#include <cctype>
#include <string>

namespace texgraph {
namespace {

// One pipeline cache file per device and driver: the driver would reject another's data anyway.
std::filesystem::path pipelineCacheFile(const Context& context, const std::filesystem::path& cacheDir) {
    const auto& caps = context.capabilities();
    std::string tag = caps.deviceName + "-" + caps.driverInfo;
    for (char& c : tag)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return cacheDir / ("pipelines-" + tag + ".bin");
}

} // namespace

std::filesystem::path cacheDirectoryOf(const EngineOptions& options) {
    return options.cacheDir.empty() ? defaultCacheDirectory() : options.cacheDir;
}

Engine::Engine(const EngineOptions& options)
    : context_(options.context), shaders_({.shaderDir = options.shaderDir,
                                           .cacheDir = cacheDirectoryOf(options),
                                           .useCache = options.useCache}),
      samplers_(context_),
      pipelineCache_(std::make_unique<PipelineCache>(
          context_, options.useCache ? pipelineCacheFile(context_, cacheDirectoryOf(options))
                                     : std::filesystem::path())) {}

Engine::~Engine() = default;

TechniqueRenderer Engine::techniqueRenderer() {
    return TechniqueRenderer(context_, shaders_, samplers_, pipelineCache_.get());
}

TexturedRenderer Engine::texturedRenderer() {
    return TexturedRenderer(context_, shaders_, samplers_, pipelineCache_.get());
}

void Engine::destroyDevice() {
    pipelineCache_.reset();
    samplers_.clear();
    context_.destroyDevice();
}

SceneTechniqueRenderer Engine::sceneTechniqueRenderer(const ViewScene& scene,
                                                      const PrefilteredEnvironment& environment,
                                                      const LoadProgressCallback& progress,
                                                      const MaterialTechniqueOptions& lowering) {
    return SceneTechniqueRenderer(context_, shaders_, samplers_, scene, environment, pipelineCache_.get(),
                                  progress, lowering);
}

} // namespace texgraph
