// Writing outputs so that readers see either the old file or the whole new one, never a truncated one: the
// data goes to a uniquely named temporary file in the destination's folder (same file system, so the final
// rename is atomic), which is renamed over the destination only once it is complete.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>

namespace texgraph {

// Calls `writeTemporary(temporaryPath)` and renames the result over `destination`. If the writer throws, the
// temporary is removed and the exception propagates; the destination is untouched. Parent folders are
// created.
void replaceFileAtomically(const std::filesystem::path& destination,
                           const std::function<void(const std::filesystem::path& temporary)>& writeTemporary);

// The common case: the whole content is in memory.
void writeFileAtomically(const std::filesystem::path& destination, std::span<const std::byte> bytes);

} // namespace texgraph
