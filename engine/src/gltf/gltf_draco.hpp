// KHR_draco_mesh_compression: the compressed primitives of a model decoded in place (gltf_draco.cpp).
#pragma once

#include <optional>
#include <string>
#include <tiny_gltf.h>

namespace texgraph {

// Decodes every primitive that carries KHR_draco_mesh_compression and points its accessors at the decoded
// values (a buffer added to the model). Throws texgraph::Error naming `source` and the JSON path of what
// cannot be decoded. A model without the extension is left as it is.
void decodeDracoPrimitives(tinygltf::Model& model, const std::string& source);

// TinyGLTF (built without Draco) refuses a primitive's indices accessor without a buffer view, which is how
// KHR_draco_mesh_compression stores them. For a file (`bytes`, a .gltf's JSON or a whole .glb) that has
// such accessors: the same file with the compressed buffer view named in them as a placeholder, which
// decodeDracoPrimitives replaces before anything reads it. Nothing for any other file.
std::optional<std::string> withDracoPlaceholders(const std::string& bytes, bool binary);

} // namespace texgraph
