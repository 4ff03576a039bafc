// Writing a bake's results as one set: the light maps as linear float EXR, a PNG preview of each, each as
// the PNG texture MOZ_lightmap names ("<stem>_lightmap_texture.png"), and the model with its light-map UV set
// and MOZ_lightmap materials as .gltf + .bin. Each file is written atomically, and a failure removes
// the files of the set already written, so an error leaves nothing partial behind.
#pragma once

#include "texgraph/gltf_mesh_io.hpp"
#include "texgraph/lightmap_bake.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace texgraph::lightmap {

// "<stem>_lightmap.exr" for one atlas, "<stem>_lightmap_<k>.exr" for several (with ".png" for previews).
std::vector<std::string> lightmapFileNames(const std::string& stem, int atlasCount,
                                           const std::string& extension);

// Writes the set into `folder` (created if missing) and returns the paths written. Refuses (before writing
// anything) to replace any of `document`'s input files.
std::vector<std::filesystem::path> writeBakeOutputs(const std::filesystem::path& folder,
                                                    const std::string& stem, const BakeResult& result,
                                                    const GltfDocument& document);

} // namespace texgraph::lightmap
