// A prefiltered environment kept on disk, so that a program started again with the same environment reads
// the filtered levels back (a few milliseconds) instead of filtering them again (about 0.4 s for a 128^2
// cube on two cores). Each file is named by a hash of everything the result depends on: the map's kind,
// sizes and pixels, the size, the sample count and the filter's version. A file that does not read back
// whole, or whose header disagrees, is ignored and written anew; the file is written beside its final name
// and renamed, so that two programs filling the cache at once never see half a file.
#pragma once

#include "texgraph/image_lighting.hpp"

#include <filesystem>
#include <optional>

namespace texgraph {

// prefilterEnvironment's result, from `cacheDir`/environments when it is there, else computed and stored
// there. No cacheDir: computed, nothing stored. A cache that cannot be written is skipped (the result is
// the same), never an error.
PrefilteredEnvironment prefilterEnvironmentCached(const EnvironmentImages& map, int size,
                                                  const std::optional<std::filesystem::path>& cacheDir,
                                                  int samples = 64);

// The file prefilterEnvironmentCached uses for these inputs (whether or not it exists).
std::filesystem::path environmentCacheFile(const EnvironmentImages& map, int size, int samples,
                                           const std::filesystem::path& cacheDir);

} // namespace texgraph
