// EXT_meshopt_compression: the compressed buffer views of a model decoded in place (gltf_meshopt.cpp).
#pragma once

#include <string>
#include <tiny_gltf.h>

namespace texgraph {

// Decodes every buffer view that carries EXT_meshopt_compression (ATTRIBUTES, TRIANGLES or INDICES, with
// its NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL filter) into the bytes the view stands for, in its own
// (fallback) buffer. Throws texgraph::Error naming `source` and the view's JSON path when a view cannot
// be decoded. A model without the extension is left as it is.
void decodeMeshoptViews(tinygltf::Model& model, const std::string& source);

} // namespace texgraph
