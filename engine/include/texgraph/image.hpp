// A CPU image: the common currency between file I/O, procedural generators, mip generation, texture upload
// and readback. Pixels are floats holding the *encoded* values (for an sRGB image, the sRGB-encoded values as
// they are stored in a PNG, normalized to [0,1]); `precision` records the bit depth they came from or are
// meant for, so an 8-bit image round-trips exactly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace texgraph {

// Colour textures are sRGB; data textures (normals, heights, masks, light maps in linear units) are Linear.
enum class ColorSpace { Srgb, Linear };

// The storage precision of an image's values. S8 is signed normalized 8-bit ([-1, 1] in 255 steps, 0 exact):
// for signed data such as slopes and normal-map components, never for colour.
enum class Precision { U8, U16, F16, F32, S8 };

struct Image {
    int width = 0;
    int height = 0;
    int channels = 0; // 1..4
    ColorSpace colorSpace = ColorSpace::Linear;
    Precision precision = Precision::U8;
    std::vector<float> pixels; // row-major, top row first, channels interleaved

    Image() = default;
    Image(int width, int height, int channels, ColorSpace colorSpace, Precision precision);

    float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
    float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }
    std::size_t index(int x, int y, int c) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                   static_cast<std::size_t>(channels) +
               static_cast<std::size_t>(c);
    }
    bool empty() const { return pixels.empty(); }
};

// sRGB transfer functions (IEC 61966-2-1), the one definition used everywhere in the engine.
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

// The same functions for 8-bit sRGB codes, by table (the cost of mip chains of sRGB images): the linear
// value of code/255, exactly srgbToLinear(code / 255.0f); and the code an 8-bit image stores for a linear
// value, exactly round(255 * linearToSrgb(linear)) clamped to 0..255 as quantizeToPrecision makes it.
float srgbCodeToLinear(int code);
int linearToSrgbCode(float linear);

// Quantizes every value to the image's precision (U8: round(v*255)/255, ...), as a GPU upload would store it.
void quantizeToPrecision(Image& image);

} // namespace texgraph
