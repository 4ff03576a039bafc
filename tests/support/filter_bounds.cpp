#include "filter_bounds.hpp"

#include "golden.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {

FilterPrecision filterPrecisionOf(const Context& context) {
    const auto& caps = context.capabilities();
    return {.subTexelBits = static_cast<int>(caps.subTexelPrecisionBits),
            .mipmapBits = static_cast<int>(caps.mipmapPrecisionBits)};
}

QuadRange referenceQuadRange(std::span<const Image> levels, const SamplerDesc& sampler, const QuadView& quad,
                             const FilterPrecision& precision, double lodTolerance) {
    const int size = static_cast<int>(quad.size);
    QuadRange range{Image(size, size, 4, ColorSpace::Linear, Precision::F32),
                    Image(size, size, 4, ColorSpace::Linear, Precision::F32)};
    const glm::dvec2 perPixel = (glm::dvec2(quad.uvMax) - glm::dvec2(quad.uvMin)) / static_cast<double>(size);
    const double lod = referenceLod(perPixel.x, 0.0, 0.0, perPixel.y, levels[0].width, levels[0].height);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const auto uv = quadPixelUv(quad, x, y);
            const auto bounds =
                sampleReferenceMipRange(levels, sampler, uv.x, uv.y, lod, precision, lodTolerance);
            for (int c = 0; c < 4; ++c) {
                range.low.at(x, y, c) = static_cast<float>(bounds.low[static_cast<std::size_t>(c)]);
                range.high.at(x, y, c) = static_cast<float>(bounds.high[static_cast<std::size_t>(c)]);
            }
        }
    return range;
}

void expectWithinRange(const std::string& name, const Image& actual, const QuadRange& range,
                       const Image& exact, double threshold) {
    ASSERT_EQ(actual.width, range.low.width);
    ASSERT_EQ(actual.height, range.low.height);
    double worstOutside = 0.0, worstFromExact = 0.0, widest = 0.0;
    int outside = 0, worstX = 0, worstY = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x)
            for (int c = 0; c < 4; ++c) {
                const double value = actual.at(x, y, c);
                const double low = range.low.at(x, y, c), high = range.high.at(x, y, c);
                const double beyond = std::max({0.0, low - value, value - high});
                if (beyond > threshold) ++outside;
                if (beyond > worstOutside) {
                    worstOutside = beyond;
                    worstX = x;
                    worstY = y;
                }
                worstFromExact = std::max(worstFromExact, std::abs(value - exact.at(x, y, c)));
                widest = std::max(widest, high - low);
            }
    std::cout << name << ": worst " << worstOutside * 255.0 << "/255 outside the allowed range (threshold "
              << threshold * 255.0 << "/255), widest range " << widest * 255.0
              << "/255, max difference from the "
              << "exact reference " << worstFromExact * 255.0 << "/255\n";
    if (outside > 0)
        ADD_FAILURE() << name << ": " << outside << " values beyond the range by more than "
                      << threshold * 255.0 << "/255; worst " << worstOutside * 255.0 << "/255 at (" << worstX
                      << ", " << worstY << ")\n"
                      << writeFailureImages(TEXGRAPH_TEST_OUTPUT_DIR, name, actual, &exact);
}

} // namespace texgraph::testing
