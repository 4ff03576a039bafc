// TinyGLTF's image callbacks. Reading decodes every image through OpenImageIO (never TinyGLTF's own stb
// decoder), so that a broken image is reported, and keeps its encoded bytes; writing puts those bytes back
// unchanged (an external file keeps its URI, an embedded one its data URI), never re-encoding pixels.
#pragma once

#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace texgraph {

struct GltfImageReader {
    std::string source;                                         // the document, for messages
    std::vector<std::vector<unsigned char>>* encoded = nullptr; // filled per image index
    std::string error;                                          // the first failure, already naming the image
};

bool readGltfImage(tinygltf::Image* image, int index, std::string* error, std::string* warning, int width,
                   int height, const unsigned char* bytes, int size, void* reader);

struct GltfImageWriter {
    const tinygltf::Model* model = nullptr;
    const std::vector<std::vector<unsigned char>>* encoded = nullptr;
};

bool writeGltfImage(const std::string* baseDirectory, const std::string* fileName,
                    const tinygltf::Image* image, bool embed, std::string* uri, void* writer);

} // namespace texgraph
