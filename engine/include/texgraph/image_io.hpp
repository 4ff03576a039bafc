// Image files, all through OpenImageIO: PNG, JPEG, Radiance HDR, EXR, TIFF (8, 16 bit and float) in; PNG and
// EXR out. Writes are atomic: the data goes to a temporary file in the target's folder, then is renamed, so a
// crash never leaves a truncated output. Failures throw texgraph::Error naming the file and OpenImageIO's
// reason.
#pragma once

#include "texgraph/image.hpp"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace texgraph {

// Reads any image OpenImageIO understands. `colorSpace` is the caller's statement of what the values mean
// (colour textures: Srgb, data: Linear); the values are not converted. Precision follows the file.
Image readImage(const std::filesystem::path& path, ColorSpace colorSpace);

// Decodes an image held in memory (an image embedded in a glTF file). `formatExtension` (".png", ".jpg", ...)
// picks the decoder; errors name `sourceName`.
Image decodeImage(std::span<const std::byte> encoded, const std::string& formatExtension,
                  const std::string& sourceName, ColorSpace colorSpace);

// Writes PNG (8-bit, or 16-bit when the image's precision is U16) or EXR (half or float), chosen by
// extension.
void writeImage(const std::filesystem::path& path, const Image& image);

} // namespace texgraph
