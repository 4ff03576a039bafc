// texgraph-bench-view's outside view of texgraph-view: the whole process, start to exit.
#pragma once

#include <filesystem>
#include <string>

namespace texgraph {

// Runs texgraph-view (next to this program) on `scene` at `size`, writing its image, with its caches in
// `cacheDir`; returns the milliseconds from starting it to its exit. Throws texgraph::Error when it fails.
double timeViewProcess(const std::filesystem::path& scene, const std::string& size,
                       const std::filesystem::path& cacheDir);

} // namespace texgraph
