// A file dropped on the window, read on a thread of its own so that the window keeps drawing and answering
// while it loads: a scene (.gltf, .glb) or an environment (an image file or a folder of cube faces,
// prefiltered as --env's is). Its progress goes to the terminal and, for the panel, to progress().
#pragma once

#include "progress_line.hpp"
#include "texgraph/environment_map.hpp"
#include "texgraph/image_lighting.hpp"
#include "texgraph/technique.hpp"
#include "texgraph/view_scene.hpp"

#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>

namespace texview {

class DroppedLoad {
public:
    struct Result {
        std::optional<texgraph::ViewScene> scene;                 // a scene file's
        std::optional<texgraph::TextureSource> environmentSource; // an environment's, with:
        std::unique_ptr<texgraph::PrefilteredEnvironment> environment;
    };

    // Starts reading `path`; `wake` is called (on the loading thread) after each step and at the end, to wake
    // the window's loop.
    DroppedLoad(std::filesystem::path path, int environmentSize,
                std::optional<std::filesystem::path> cacheDirectory, std::function<void()> wake);
    ~DroppedLoad(); // waits for the thread
    DroppedLoad(const DroppedLoad&) = delete;
    DroppedLoad& operator=(const DroppedLoad&) = delete;

    const std::filesystem::path& path() const { return path_; }
    bool ready() const;
    // What the panel shows while it runs (empty in its first second, as on the terminal).
    std::string progress() const { return progress_->text(); }
    // Once ready: what was read, or the texgraph::Error that says why it could not be.
    Result take();

private:
    std::filesystem::path path_;
    std::unique_ptr<ProgressLine> progress_;
    std::future<Result> result_; // last: its thread reads the members above
};

} // namespace texview
