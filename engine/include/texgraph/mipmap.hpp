// Mip chains generated on the CPU with a box filter. sRGB images are averaged in linear light (decode,
// average, encode), so a black/white checker's mip is 50 % linear grey (188/255 encoded), not 128/255.
#pragma once

#include "texgraph/image.hpp"

#include <vector>

namespace texgraph {

// Number of levels in a full chain: floor(log2(max(width, height))) + 1.
int fullMipLevelCount(int width, int height);

// Returns the full chain, level 0 first (a copy of `base`), down to 1x1. Each level halves each dimension
// (rounding down, never below 1); odd sizes are filtered with an exact area-weighted box. Every level is
// quantized to the base image's precision.
std::vector<Image> generateMipChain(const Image& base);

} // namespace texgraph
