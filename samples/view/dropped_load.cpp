#include "dropped_load.hpp"

#include "options.hpp"
#include "texgraph/environment_cache.hpp"

#include <chrono>

namespace texview {

DroppedLoad::DroppedLoad(std::filesystem::path path, int environmentSize,
                         std::optional<std::filesystem::path> cacheDirectory, std::function<void()> wake)
    : path_(std::move(path)),
      progress_(std::make_unique<ProgressLine>(path_.filename().string(), std::chrono::seconds(1))) {
    result_ = std::async(std::launch::async, [this, environmentSize, cacheDirectory, wake] {
        const auto progress = [this, wake](const texgraph::LoadProgress& step) {
            progress_->update(step);
            wake();
        };
        Result result;
        const std::string extension = path_.extension().string();
        try {
            if (extension == ".gltf" || extension == ".glb") {
                result.scene = texgraph::loadViewScene(path_, progress, {.everyVariant = true});
            } else {
                progress({.step = "reading the environment"});
                result.environmentSource = environmentSource(path_.string(), environmentSize);
                const texgraph::EnvironmentImages images = loadEnvironment(*result.environmentSource);
                progress({.step = "prefiltering the environment"});
                result.environment = std::make_unique<texgraph::PrefilteredEnvironment>(
                    texgraph::prefilterEnvironmentCached(images, environmentSize, cacheDirectory));
            }
        } catch (...) {
            wake();
            throw;
        }
        progress_->finish();
        wake();
        return result;
    });
}

DroppedLoad::~DroppedLoad() {
    if (result_.valid()) result_.wait();
}

bool DroppedLoad::ready() const {
    return result_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

DroppedLoad::Result DroppedLoad::take() {
    return result_.get();
}

} // namespace texview
