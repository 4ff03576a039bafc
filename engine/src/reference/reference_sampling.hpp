// The double-precision CPU reference for texture sampling: wrap modes, nearest/bilinear filtering of one
// mip level, level selection across a mip chain, and the conversions between a stored texel and the value a
// shader reads (sRGB decoding, base-format swizzle), written from the specification's formulas. GPU results
// are tested against it with bounds.
#pragma once

#include "texgraph/base_format.hpp"
#include "texgraph/image.hpp"
#include "texgraph/sampler_desc.hpp"

#include <array>
#include <optional>
#include <span>

namespace texgraph {

// Maps texel index `i` (any integer, from floor(u * size)) into [0, size) under `wrap`; nullopt means the
// border colour (CLAMP_TO_BORDER outside the image).
std::optional<int> wrapTexelIndex(Wrap wrap, long long i, int size);

// The bilinear mix of the four texels around a sample point, (x0, y0) (x0 + 1, y0) (x0, y0 + 1) and
// (x0 + 1, y0 + 1), at fractions (ax, ay) from the first: shared by 2D and cube-map sampling.
std::array<double, 4> bilinearBlend(const std::array<double, 4>& t00, const std::array<double, 4>& t10,
                                    const std::array<double, 4>& t01, const std::array<double, 4>& t11, double ax,
                                    double ay);

// Samples level 0 of `image` at (u, v) with the sampler's magnification filter and wrap modes, exactly as the
// Vulkan specification defines it (texel centres at half-integers), in double precision. Values are the
// image's stored values (no sRGB decoding); the border colour is returned for border texels.
std::array<double, 4> sampleReference(const Image& image, const SamplerDesc& sampler, double u, double v);

// Samples a mip chain (`levels`, level 0 first, each half the previous) at (u, v) and level of detail `lod`
// (before the sampler's bias), as the Vulkan specification selects levels:
//   lambda = clamp(lod + lodBias, minLod, maxLod); lambda <= 0 magnifies: magFilter on level 0;
//   otherwise minFilter on level d = min(lambda, last level) chosen by the mip mode:
//   NONE level 0 · NEAREST ceil(d + 0.5) - 1 (halves round down) · LINEAR floor(d) and the next level,
//   blended by the fraction of d.
// MipMode::None ignores minLod and maxLod, as the engine's Vulkan samplers do (they express it as the lod
// range [0, 0.25]); only the sign of lod + lodBias matters then. Values as stored, as sampleReference.
// Throws texgraph::Error for an empty chain or minLod > maxLod.
std::array<double, 4> sampleReferenceMip(std::span<const Image> levels, const SamplerDesc& sampler, double u,
                                         double v, double lod);

// How precisely a device filters (VkPhysicalDeviceLimits): bilinear weights come in steps of
// 2^-subTexelBits of a texel, the blend between two mip levels in steps of 2^-mipmapBits.
struct FilterPrecision {
    int subTexelBits = 4;
    int mipmapBits = 4;
};

// Every value a conformant device may return for sampleReferenceMip(levels, sampler, u, v, lod), per
// channel: the texel position anywhere within one weight step of (u, v) in each axis of each level read, the
// level of detail anywhere within `lodTolerance` of `lod` (implementations approximate the footprint), and
// the mip blend weight within one step. This is how the Vulkan conformance suite judges filtering; a test
// adds its colour threshold (about 2^-6 for linear RGBA8) on both sides.
struct ReferenceRange {
    std::array<double, 4> low{}, high{};
};
ReferenceRange sampleReferenceMipRange(std::span<const Image> levels, const SamplerDesc& sampler, double u,
                                       double v, double lod, const FilterPrecision& precision,
                                       double lodTolerance = 0.0);

// The isotropic level of detail of a footprint with screen-space derivatives (du/dx, dv/dx) and
// (du/dy, dv/dy) over a width x height level 0: log2 of the longer of the two texel-space derivative
// vectors (Vulkan's rho_max; no anisotropy). -infinity when both derivatives are zero.
double referenceLod(double dudx, double dvdx, double dudy, double dvdy, int width, int height);

// The sRGB decoding of IEC 61966-2-1 in double precision (negative values mirrored, as srgbToLinear does).
double referenceSrgbToLinear(double encoded);

// What a shader reads from a stored texel: an sRGB texture's R, G and B decoded, alpha never (as Vulkan's
// _SRGB formats do); a Linear texture unchanged. The engine uploads ALPHA and INTENSITY textures as linear
// whatever the image's colour space (texture.cpp), so pass ColorSpace::Linear for those.
std::array<double, 4> decodeForShader(std::array<double, 4> stored, ColorSpace colorSpace);

// The (Cs, As) a shader sees for a texture of `format` uploaded from a four-channel RGBA source texel `rgba`:
// ALPHA (0,0,0,A) · LUMINANCE (R,R,R,1) · LUMINANCE_ALPHA (R,R,R,A) · INTENSITY (R,R,R,R) · RGB (R,G,B,1) ·
// RGBA (R,G,B,A). Derived from baseFormatInfo(format).swizzle and the upload's channel assignment.
std::array<double, 4> applyBaseFormat(BaseFormat format, std::array<double, 4> rgba);

} // namespace texgraph
