// KHR_draco_mesh_compression: the compressed primitives of a model decoded in place (gltf_draco.cpp).
#pragma once

#include <string>
#include <tiny_gltf.h>

namespace texgraph {

// Decodes every primitive that carries KHR_draco_mesh_compression and points its accessors at the decoded
// values (a buffer added to the model). Throws texgraph::Error naming `source` and the JSON path of what
// cannot be decoded. A model without the extension is left as it is.
void decodeDracoPrimitives(tinygltf::Model& model, const std::string& source);

} // namespace texgraph
