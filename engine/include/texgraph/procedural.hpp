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

// A tree for alpha mapping (the lecture's "what if we only want the interesting part of it? Say, a tree"): a
// trunk in `trunk` and a leafy crown in `leaves`, shaded and full of gaps between leaf clusters on a
// `clusters` x `clusters` noise lattice, with alpha 1 on the tree and 0 everywhere else (the border
// included, so REPEAT shows no seam). Transparent texels keep the leaf colour, so filtering never darkens the
// crown's edge. Deterministic for a given seed. sRGB RGBA8.
Image makeFoliage(int size, int clusters, Rgba leaves, Rgba trunk, std::uint32_t seed);

} // namespace texgraph
