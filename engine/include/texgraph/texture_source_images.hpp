// The CPU images a technique's texture sources stand for: what the renderer uploads and the reference
// samples.
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/image.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>

namespace texgraph {

// The CPU image a stage's texture source stands for (procedural, a file relative to `baseDir`, or one layer
// of a 2D environment map).
Image loadTextureSourceImage(const TextureSource& source, const std::filesystem::path& baseDir);

// Every layer of an environment texture source, made as it says (its files relative to `baseDir`).
EnvironmentImages environmentImagesOf(const TextureSource& source, const std::filesystem::path& baseDir);

} // namespace texgraph
