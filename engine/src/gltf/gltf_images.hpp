// TinyGLTF's image callbacks. Reading decodes every image through OpenImageIO (never TinyGLTF's own stb
// decoder), so that a broken image is reported, and keeps its encoded bytes; writing puts those bytes back
// unchanged (an external file keeps its URI, an embedded one its data URI), never re-encoding pixels.
#pragma once

#include "texgraph/image.hpp"

#include <cstddef>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace texgraph {

struct GltfImageReader {
    std::string source;                                         // the document, for messages
    std::vector<std::vector<unsigned char>>* encoded = nullptr; // filled per image index
    std::string error;                                          // the first failure, already naming the image
    // false: keep the encoded bytes only, for a reader that decodes just the images it uses, when it uses
    // them (the viewer); a broken image is then reported by that decode.
    bool decode = true;
};

// Decodes one image's encoded bytes through OpenImageIO, choosing the decoder by the bytes' signature, then
// the MIME type and the URI's extension. The values are tagged `space` (they are not converted). Throws
// texgraph::Error naming `label`.
Image decodeGltfImage(const tinygltf::Image& image, const unsigned char* bytes, std::size_t size,
                      const std::string& label, ColorSpace space = ColorSpace::Srgb);
// "<document>: image 3 (file.png)", the name every message about an image uses.
std::string gltfImageLabel(const std::string& document, const tinygltf::Image& image, int index);

bool readGltfImage(tinygltf::Image* image, int index, std::string* error, std::string* warning, int width,
                   int height, const unsigned char* bytes, int size, void* reader);

struct GltfImageWriter {
    const tinygltf::Model* model = nullptr;
    const std::vector<std::vector<unsigned char>>* encoded = nullptr;
};

bool writeGltfImage(const std::string* baseDirectory, const std::string* fileName,
                    const tinygltf::Image* image, bool embed, std::string* uri, void* writer);

} // namespace texgraph
