// Alpha-test coverage of a mip level, and the alpha scale that restores it. Coverage is counted as the alpha
// test compares: in 8-bit steps, GREATER than the cutoff, so a level's coverage is what the device keeps of
// it when it samples that level at texel centres.
#include "texgraph/mipmap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace texgraph {
namespace {

int alphaChannelOf(const Image& image, const char* what) {
    if (image.channels != 2 && image.channels != 4)
        throw std::invalid_argument(std::string(what) + ": the image has no alpha channel");
    return image.channels - 1;
}

int eightBitStep(double value) {
    return static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

// Texels whose alpha passes GREATER `cutoff`.
std::size_t passingTexels(const Image& image, int alpha, float cutoff) {
    const int reference = eightBitStep(cutoff);
    std::size_t passing = 0;
    for (std::size_t i = static_cast<std::size_t>(alpha); i < image.pixels.size();
         i += static_cast<std::size_t>(image.channels))
        if (eightBitStep(image.pixels[i]) > reference) ++passing;
    return passing;
}

} // namespace

double alphaCoverage(const Image& image, float cutoff) {
    const int alpha = alphaChannelOf(image, "alphaCoverage");
    if (image.empty()) return 0.0;
    return static_cast<double>(passingTexels(image, alpha, cutoff)) /
           (static_cast<double>(image.width) * static_cast<double>(image.height));
}

std::vector<double> alphaCoveragePerLevel(std::span<const Image> chain, float cutoff) {
    std::vector<double> coverage;
    coverage.reserve(chain.size());
    for (const Image& level : chain)
        coverage.push_back(alphaCoverage(level, cutoff));
    return coverage;
}

Image scaleAlphaToCoverage(const Image& level, float cutoff, double targetCoverage) {
    const int alpha = alphaChannelOf(level, "scaleAlphaToCoverage");
    if (level.empty()) return level;
    // Coverage is measured on the level as it will be stored (scaled, clamped, quantized), so that the scale
    // chosen right at a step of the coverage cannot land on the other side of it once rounded.
    auto scaled = [&](double scale) {
        Image result = level;
        for (std::size_t i = static_cast<std::size_t>(alpha); i < result.pixels.size();
             i += static_cast<std::size_t>(result.channels))
            result.pixels[i] = static_cast<float>(std::min(1.0, result.pixels[i] * scale));
        quantizeToPrecision(result);
        return result;
    };
    auto coverageAt = [&](double scale) { return alphaCoverage(scaled(scale), cutoff); };
    // Coverage grows with the scale in steps, so bisection brackets the step that crosses the target:
    // coverage(low) < target <= coverage(high). A level already at the target keeps its alpha.
    if (coverageAt(1.0) == targetCoverage) return level;
    double low = 0.0, high = 1.0;
    while (coverageAt(high) < targetCoverage && high < 1024.0)
        high *= 2.0;
    for (int iteration = 0; iteration < 40; ++iteration) {
        const double middle = 0.5 * (low + high);
        if (coverageAt(middle) < targetCoverage)
            low = middle;
        else
            high = middle;
    }
    const bool lowIsCloser =
        std::abs(coverageAt(low) - targetCoverage) < std::abs(coverageAt(high) - targetCoverage);
    return scaled(lowIsCloser ? low : high);
}

} // namespace texgraph
