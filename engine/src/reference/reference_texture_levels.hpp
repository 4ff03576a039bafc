// The mip chains the CPU reference samples, made once per texture source of a technique and kept decoded to
// linear values, as the device filters them.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>
#include <map>
#include <vector>

namespace texgraph {

class ReferenceTextureLevels {
public:
    explicit ReferenceTextureLevels(std::filesystem::path baseDir) : baseDir_(std::move(baseDir)) {}

    // Level 0 first (only level 0 without mip maps). `source` must outlive this object: it is the key.
    const std::vector<Image>& levelsOf(const TextureSource& source);

private:
    std::filesystem::path baseDir_;
    std::map<const TextureSource*, std::vector<Image>> levels_;
};

} // namespace texgraph
