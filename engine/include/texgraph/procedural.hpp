// Procedural textures for the built-in demo and for tests that need an image with known content.
#pragma once

#include "texgraph/image.hpp"

#include <cstdint>

namespace texgraph {

struct Rgba {
    float r, g, b, a;
};

// `cells` squares across each axis, alternating `a` and `b`, starting with `a` at the top-left. sRGB RGBA8.
Image makeChecker(int size, int cells, Rgba a, Rgba b);

// Running-bond bricks with mortar lines; `rows` brick rows across the image. sRGB RGBA8.
Image makeBricks(int size, int rows, Rgba brick, Rgba mortar);

// Tileable value noise with `octaves` octaves (period = image size), deterministic for a given seed. sRGB
// RGBA8 grey-scale with alpha 1.
Image makeNoise(int size, int octaves, std::uint32_t seed);

} // namespace texgraph
