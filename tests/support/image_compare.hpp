// Image comparison for tests, through OpenImageIO's ImageBufAlgo::compare, and the verdict of a tolerance.
#pragma once

#include "texgraph/image.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace texgraph::testing {

struct ImageStats {
    double mean = 0, rms = 0, psnr = 0, max = 0; // errors in value units (1.0 = full scale)
    int maxX = 0, maxY = 0, maxChannel = 0;      // where the largest error is
    double fractionAbove = 0;                    // fraction of pixels with a channel above the tolerance
    bool sizeMismatch = false;
    // Masked comparisons: the pixels compared and those skipped (the others' statistics are of the whole).
    bool masked = false;
    std::size_t compared = 0, skipped = 0;
    std::string describe() const; // "mean 0.12/255 rms ... psnr ... max 3/255 at (x,y) c"
};

// A tolerance, in units of 1/255 of full scale. A case passes when no value differs by more than hardFail and
// at most `fraction` of the pixels have a value differing by more than maxDiff.
struct Tolerance {
    double maxDiff = 0;
    double fraction = 0;
    double hardFail = 0;
};

ImageStats compareImages(const Image& actual, const Image& expected, const Tolerance& tolerance);

// The same over the pixels where `mask` (one byte per pixel, row-major) is non-zero: every statistic,
// the fraction above the tolerance included, is of those pixels only.
ImageStats compareImagesMasked(const Image& actual, const Image& expected, std::span<const std::uint8_t> mask,
                               const Tolerance& tolerance);

struct Verdict {
    bool pass = false;
    std::string reason;
};
Verdict judge(const ImageStats& stats, const Tolerance& tolerance);

// How many values (channels of pixels) are NaN or infinite.
std::size_t countNonFinite(const Image& image);

// |actual - expected| per channel, scaled so the largest error is visible; alpha set to 1.
Image differenceImage(const Image& actual, const Image& expected);

// Writes a render (linear float values) to <test output>/<folder>/<name>.png, clamped to [0, 1] and stored as
// 8-bit values unchanged, for looking at: normals and masks read as they are.
void saveForViewing(const Image& image, const std::string& folder, const std::string& name);

} // namespace texgraph::testing
