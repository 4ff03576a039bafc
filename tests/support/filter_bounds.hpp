// Filtering judged the way the Vulkan conformance suite judges it: every GPU value must lie within the range
// the double-precision reference allows for the device's subTexelPrecisionBits and mipmapPrecisionBits
// (sampleReferenceMipRange), widened by a colour threshold.
#pragma once

#include "quad_render.hpp"
#include "reference/reference_sampling.hpp"
#include "texgraph/gpu/context.hpp"

#include <span>
#include <string>

namespace texgraph::testing {

// The conformance suite's colour threshold for filtering into linear RGBA8: 2^-6.
inline constexpr double kLinearRgba8FilterThreshold = 1.0 / 64.0;

FilterPrecision filterPrecisionOf(const Context& context);

struct QuadRange {
    Image low, high; // per pixel of the quad, the envelope's lower and upper ends
};

// The envelope for sampling `levels` on the reference quad (texgraph/reference_quad.hpp), each pixel at its
// centre's texture coordinate and the level of detail its footprint gives.
QuadRange referenceQuadRange(std::span<const Image> levels, const SamplerDesc& sampler, const QuadView& quad,
                             const FilterPrecision& precision, double lodTolerance);

// Fails when any value of `actual` lies more than `threshold` outside [low, high]; prints how far the worst
// one lies outside (in 1/255) and how far the GPU is from the exact reference `exact`, for the record.
void expectWithinRange(const std::string& name, const Image& actual, const QuadRange& range,
                       const Image& exact, double threshold);

} // namespace texgraph::testing
