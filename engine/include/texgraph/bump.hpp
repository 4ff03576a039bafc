// Bump mapping's maps, made on the CPU from a technique's height (technique.hpp, BumpMapping): what each
// variant samples, and the analytic height SINE_BUMPS that measurements compare against.
#pragma once

#include "texgraph/base_format.hpp"
#include "texgraph/image.hpp"
#include "texgraph/technique.hpp"

#include <glm/glm.hpp>

namespace texgraph {

// SINE_BUMPS with `cells` periods across each axis: H(u, v) = 1/2 + 1/2 sin(2 pi c u) sin(2 pi c v), in [0,
// 1].
double sineBumpsHeight(int cells, double u, double v);
glm::dvec2 sineBumpsGradient(int cells, double u, double v); // (dH/du, dH/dv)
// The height image of SINE_BUMPS: `size` x `size`, one linear F32 channel, sampled at texel centres.
Image makeSineBumps(int size, int cells);

struct BumpMap {
    Image image;           // linear; Precomputed and NormalMap: two channels; the differences: one
    BaseFormat baseFormat; // LUMINANCE_ALPHA for two channels (the shader reads .ra), LUMINANCE for one
    float range = 1.0f;    // what the shader multiplies the sampled values by
};

// The map `bump.variant` samples, from `height` (its first channel, values as stored, top row v = 0):
//   Precomputed: (Bu, Bv) = scale x (dH/du, dH/dv) at texel centres: analytic for SINE_BUMPS, else central
//                differences that wrap (REPEAT) or clamp as the bump sampler's wrap modes say;
//   NormalMap:   (x, y) of normalize(-Bu / L, -Bv / L, 1), L = normalMapUvLength;
//   the differences: the height itself, range = scale.
// RG8 stores SNORM values divided by the map's largest magnitude (range = that magnitude; 1 for normals),
// so the 8 bits span the data; RG16F and RG32F store the values. The height of the differences is stored as
// R8 UNORM (heights clamped to [0, 1]), R16F or R32F. Throws texgraph::Error for BumpVariant::None.
BumpMap makeBumpMap(const BumpMapping& bump, const Image& height);

} // namespace texgraph
