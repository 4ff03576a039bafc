// The CPU images a technique's texture sources stand for: what the renderer uploads and the reference
// samples.
#pragma once

#include "texgraph/environment_map.hpp"
#include "texgraph/image.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace texgraph {

// Images a program hands to the renderer by name, for SUPPLIED texture sources (a glTF file's decoded
// images). Not owned: they must outlive every use.
using SuppliedImages = std::map<std::string, const Image*, std::less<>>;

// The CPU image a stage's texture source stands for (procedural, a file relative to `baseDir`, one layer of
// a 2D environment map, or a supplied image read in the source's colour space).
Image loadTextureSourceImage(const TextureSource& source, const std::filesystem::path& baseDir,
                             const SuppliedImages* supplied = nullptr);

// Every layer of an environment texture source, made as it says (its files relative to `baseDir`).
EnvironmentImages environmentImagesOf(const TextureSource& source, const std::filesystem::path& baseDir);

} // namespace texgraph
