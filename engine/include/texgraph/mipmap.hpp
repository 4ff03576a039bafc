// Mip chains generated on the CPU with a box filter. sRGB images are averaged in linear light (decode,
// average, encode), so a black/white checker's mip is 50 % linear grey (188/255 encoded), not 128/255.
#pragma once

#include "texgraph/image.hpp"

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace texgraph {

// How a chain's alpha is made. Box-filtering alpha like colour makes an alpha-tested texture (foliage, a
// fence) lose coverage with distance: a leaf thinner than a texel of a coarse level averages to an alpha
// below the cutoff, and the tree dissolves. PreserveCoverage scales each level's alpha so that the fraction
// of its texels that pass the cutoff equals level 0's (Castano's "coverage-preserving mipmaps").
enum class MipAlpha {
    Plain,            // alpha box-filtered like any channel
    PreserveCoverage, // then scaled per level to keep level 0's coverage at `coverageCutoff`
};

struct MipOptions {
    MipAlpha alpha = MipAlpha::Plain;
    float coverageCutoff = 0.5f; // PreserveCoverage: the reference of the alpha test (GREATER) to keep
    bool operator==(const MipOptions&) const = default;
};

// "PLAIN", "PRESERVE_COVERAGE": the names used in JSON and on command lines.
std::string_view mipAlphaName(MipAlpha alpha);
std::optional<MipAlpha> mipAlphaFromName(std::string_view name);
std::span<const MipAlpha> allMipAlphas();

// Number of levels in a full chain: floor(log2(max(width, height))) + 1.
int fullMipLevelCount(int width, int height);

// Returns the full chain, level 0 first (`base` itself: pass it moved to keep a large image from being
// copied), down to 1x1. Each level halves each dimension
// (rounding down, never below 1); odd sizes are filtered with an exact area-weighted box. Every level is
// quantized to the base image's precision. Every level is filtered from the previous plain level, so
// PreserveCoverage changes only the alpha of the levels it returns, never what later levels are made from.
// Throws std::invalid_argument for PreserveCoverage on an image without alpha (1 or 3 channels) or a cutoff
// outside [0, 1].
std::vector<Image> generateMipChain(Image base, const MipOptions& options = {});
// The same chain without level 0: level 1 down to 1x1 (nothing for a 1x1 base).
std::vector<Image> generateMipLevelsBelow(const Image& base, const MipOptions& options = {});

// The fraction of `image`'s texels whose alpha passes an alpha test GREATER `cutoff`, compared in 8-bit
// steps as the alpha test compares (alpha_test in the shaders, referenceAlphaTest on the CPU). Throws
// std::invalid_argument for an image without alpha.
double alphaCoverage(const Image& image, float cutoff);

// alphaCoverage of every level, level 0 first: how much of an alpha-tested texture survives with distance.
std::vector<double> alphaCoveragePerLevel(std::span<const Image> chain, float cutoff);

// `level` with its alpha multiplied by the scale (found by bisection) whose coverage at `cutoff` comes
// closest to `targetCoverage`, clamped to [0, 1] and quantized to the level's precision. Colour is unchanged.
Image scaleAlphaToCoverage(const Image& level, float cutoff, double targetCoverage);

} // namespace texgraph
