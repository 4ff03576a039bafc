// What a long load reports as it goes, so that a program can show progress: texgraph-view does once a load
// has taken a second.
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

namespace texgraph {

struct LoadProgress {
    std::string_view step; // what is being done: "decoding images", "uploading textures"
    std::size_t done = 0;  // of `total` items of this step
    std::size_t total = 0;
};

// Called on the loading thread, after each item and once with done == 0 when a step starts.
using LoadProgressCallback = std::function<void(const LoadProgress&)>;

} // namespace texgraph
