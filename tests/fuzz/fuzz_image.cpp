// Fuzz target: image decoding through the engine's OpenImageIO wrapper (decodeImage), as embedded glTF
// images and texture files reach it. The first byte picks the decoder, the rest is the file. A
// texgraph::Error is the expected answer to a bad image; anything else is a finding.
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const char* const kExtensions[] = {".png", ".jpg", ".hdr", ".exr", ".tif", ".webp"};
    if (size < 1) return 0;
    const char* extension = kExtensions[data[0] % std::size(kExtensions)];
    try {
        (void)texgraph::decodeImage(std::as_bytes(std::span(data + 1, size - 1)), extension, "fuzz input",
                                    texgraph::ColorSpace::Srgb);
    } catch (const texgraph::Error&) {
    }
    return 0;
}
