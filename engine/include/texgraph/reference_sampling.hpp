// The double-precision CPU reference for texture sampling: wrap modes and nearest/bilinear filtering of one
// mip level, written from the specification's formulas. GPU results are tested against it with bounds.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/sampler_desc.hpp"

#include <array>
#include <optional>

namespace texgraph {

// Maps texel index `i` (any integer, from floor(u * size)) into [0, size) under `wrap`; nullopt means the
// border colour (CLAMP_TO_BORDER outside the image).
std::optional<int> wrapTexelIndex(Wrap wrap, long long i, int size);

// Samples level 0 of `image` at (u, v) with the sampler's magnification filter and wrap modes, exactly as the
// Vulkan specification defines it (texel centres at half-integers), in double precision. Values are the
// image's stored values (no sRGB decoding); the border colour is returned for border texels.
std::array<double, 4> sampleReference(const Image& image, const SamplerDesc& sampler, double u, double v);

} // namespace texgraph
