// What TinyGLTF (built without Draco or meshopt) would refuse in a file that uses the compression
// extensions, given placeholders so that it reads the rest; the decoders (gltf_draco.hpp,
// gltf_meshopt.hpp) then fill in the real data before anything reads an accessor.
#pragma once

#include <optional>
#include <string>

namespace texgraph {

// For a file (`bytes`: a .gltf's JSON or a whole .glb) with
// - KHR_draco_mesh_compression indices accessors that have no buffer view: the compressed view named in
//   them (the decoder points them at the decoded indices);
// - EXT_meshopt_compression fallback buffers without a URI: a data URI of as many zero bytes (the decoder
//   writes the decoded views into them);
// the same file with those placeholders. Nothing for any other file, or one TinyGLTF should judge as it is.
std::optional<std::string> withCompressionPlaceholders(const std::string& bytes, bool binary);

} // namespace texgraph
