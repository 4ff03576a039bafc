// Compiled SPIR-V on disk, one <key>.spv file per shader variant, shared by every process of the user.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace texgraph::shader {

class SpirvDiskCache {
public:
    explicit SpirvDiskCache(std::filesystem::path directory);

    const std::filesystem::path& directory() const { return directory_; }

    // The cached SPIR-V, or nullopt when there is none or the file is not SPIR-V (truncated, or written by
    // something else): the caller then compiles again and store() replaces the file.
    std::optional<std::vector<std::uint32_t>> load(const std::string& key) const;

    // Creates the directory if needed and replaces the file atomically. Throws texgraph::Error naming
    // the path.
    void store(const std::string& key, const std::vector<std::uint32_t>& spirv) const;

private:
    std::filesystem::path pathOf(const std::string& key) const;

    std::filesystem::path directory_;
};

} // namespace texgraph::shader
