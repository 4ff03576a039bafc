// The files a glTF document names, checked before any of them is read: a model from a stranger may point
// its buffers and images anywhere, so only relative URIs that stay inside the model's folder (after links are
// followed) and data URIs are accepted, and each named file must exist. Errors name the document and the
// JSON path: "scene.gltf: buffers[0].uri: \"../secret.bin\" leads outside the model's folder".
#pragma once
#include <filesystem>

namespace texgraph {

// Throws texgraph::Error for the first URI that is refused or names no file. A document whose JSON cannot be
// read here is left to the glTF parser, which reports it.
void checkExternalUris(const std::filesystem::path& document);

} // namespace texgraph
