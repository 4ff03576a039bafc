#include "gltf/gltf_images.hpp"

#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <span>

namespace texgraph {
namespace {

bool startsWith(const unsigned char* bytes, int size, std::string_view magic, int at = 0) {
    return size >= at + static_cast<int>(magic.size()) &&
           std::equal(magic.begin(), magic.end(), bytes + at,
                      [](char a, unsigned char b) { return static_cast<unsigned char>(a) == b; });
}

// Which decoder to use: the bytes' signature first, as files are often misnamed, then the MIME type and the
// URI's extension.
std::string formatExtension(const tinygltf::Image& image, const unsigned char* bytes, int size) {
    if (startsWith(bytes, size, "\x89PNG")) return ".png";
    if (startsWith(bytes, size, "\xff\xd8\xff")) return ".jpg";
    if (startsWith(bytes, size, "RIFF") && startsWith(bytes, size, "WEBP", 8)) return ".webp";
    if (image.mimeType == "image/png") return ".png";
    if (image.mimeType == "image/jpeg") return ".jpg";
    if (image.mimeType == "image/webp") return ".webp";
    std::string extension = image.uri.substr(std::min(image.uri.size(), image.uri.rfind('.')));
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension;
}

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    text.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t chunk =
            (static_cast<std::uint32_t>(bytes[i]) << 16) |
            (i + 1 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 1]) << 8 : 0u) |
            (i + 2 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 2]) : 0u);
        text += alphabet[(chunk >> 18) & 63];
        text += alphabet[(chunk >> 12) & 63];
        text += i + 1 < bytes.size() ? alphabet[(chunk >> 6) & 63] : '=';
        text += i + 2 < bytes.size() ? alphabet[chunk & 63] : '=';
    }
    return text;
}

} // namespace

Image decodeGltfImage(const tinygltf::Image& image, const unsigned char* bytes, std::size_t size,
                      const std::string& label, ColorSpace space) {
    const int clampedSize = static_cast<int>(std::min<std::size_t>(size, 1u << 30));
    const std::string extension = formatExtension(image, bytes, clampedSize);
    if (extension.empty()) throw Error(label + ": unknown image format");
    return decodeImage(std::span(reinterpret_cast<const std::byte*>(bytes), size), extension, label, space);
}

std::string gltfImageLabel(const std::string& document, const tinygltf::Image& image, int index) {
    return document + ": image " + std::to_string(index) +
           (image.uri.empty() ? (image.name.empty() ? "" : " \"" + image.name + "\"")
                              : " (" + image.uri + ")");
}

bool readGltfImage(tinygltf::Image* image, int index, std::string* error, std::string*, int, int,
                   const unsigned char* bytes, int size, void* context) {
    auto& reader = *static_cast<GltfImageReader*>(context);
    try {
        if (size < 0) throw Error(gltfImageLabel(reader.source, *image, index) + ": negative size");
        if (reader.decode) {
            const Image decoded = decodeGltfImage(*image, bytes, static_cast<std::size_t>(size),
                                                  gltfImageLabel(reader.source, *image, index));
            // The baker needs no texels; the size is kept for whoever reads the model, the pixels are not.
            image->width = decoded.width;
            image->height = decoded.height;
            image->component = decoded.channels;
            image->bits = 8;
            image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        }
        image->image.clear();
    } catch (const std::exception& e) {
        if (reader.error.empty()) reader.error = e.what();
        if (error) *error += std::string(e.what()) + "\n";
        return false;
    }
    if (index >= 0) {
        if (reader.encoded->size() <= static_cast<std::size_t>(index))
            reader.encoded->resize(static_cast<std::size_t>(index) + 1);
        (*reader.encoded)[static_cast<std::size_t>(index)].assign(bytes, bytes + size);
    }
    return true;
}

bool writeGltfImage(const std::string*, const std::string*, const tinygltf::Image* image, bool,
                    std::string* uri, void* context) {
    const auto& writer = *static_cast<const GltfImageWriter*>(context);
    if (!image->uri
             .empty()) { // an external file: the same relative URI, the file is copied beside the output
        *uri = image->uri;
        return true;
    }
    const auto index = static_cast<std::size_t>(image - writer.model->images.data());
    if (index >= writer.encoded->size() || (*writer.encoded)[index].empty()) return false;
    *uri = "data:" + (image->mimeType.empty() ? std::string("application/octet-stream") : image->mimeType) +
           ";base64," + base64((*writer.encoded)[index]);
    return true;
}

} // namespace texgraph
