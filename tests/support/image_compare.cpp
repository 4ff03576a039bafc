#include "image_compare.hpp"

#include "texgraph/image_io.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace texgraph::testing {
namespace {

OIIO::ImageBuf toImageBuf(const Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buffer(spec);
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
    return buffer;
}

} // namespace

std::string ImageStats::describe() const {
    if (sizeMismatch) return "image sizes differ";
    std::ostringstream text;
    text.precision(4);
    text << "mean " << mean * 255 << "/255, rms " << rms * 255 << "/255, PSNR " << psnr << " dB, max "
         << max * 255 << "/255 at (" << maxX << "," << maxY << ") channel " << maxChannel << ", "
         << fractionAbove * 100 << "% of pixels above tolerance";
    if (masked) text << ", " << compared << " pixels compared, " << skipped << " skipped";
    return text.str();
}

std::size_t countNonFinite(const Image& image) {
    return static_cast<std::size_t>(
        std::count_if(image.pixels.begin(), image.pixels.end(), [](float v) { return !std::isfinite(v); }));
}

ImageStats compareImages(const Image& actual, const Image& expected, const Tolerance& tolerance) {
    ImageStats stats;
    if (actual.width != expected.width || actual.height != expected.height ||
        actual.channels != expected.channels) {
        stats.sizeMismatch = true;
        return stats;
    }
    const auto a = toImageBuf(actual);
    const auto b = toImageBuf(expected);
    // A small epsilon keeps values exactly at the tolerance (k/255 steps in float) on the passing side.
    const float warn = static_cast<float>(tolerance.maxDiff / 255.0 + 1e-6);
    const float fail = static_cast<float>(tolerance.hardFail / 255.0 + 1e-6);
    const auto result = OIIO::ImageBufAlgo::compare(a, b, fail, warn, 0.0f, 0.0f);
    stats.mean = result.meanerror;
    stats.rms = result.rms_error;
    stats.psnr = result.PSNR;
    stats.max = result.maxerror;
    stats.maxX = result.maxx;
    stats.maxY = result.maxy;
    stats.maxChannel = result.maxc;
    stats.fractionAbove =
        static_cast<double>(result.nwarn) / (static_cast<double>(actual.width) * actual.height);
    return stats;
}

ImageStats compareImagesMasked(const Image& actual, const Image& expected, std::span<const std::uint8_t> mask,
                               const Tolerance& tolerance) {
    ImageStats stats;
    stats.masked = true;
    const auto pixels = static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
    if (actual.width != expected.width || actual.height != expected.height ||
        actual.channels != expected.channels || mask.size() != pixels) {
        stats.sizeMismatch = true;
        return stats;
    }
    // As compareImages: the same epsilon, and mean and RMS over every channel value compared.
    const double warn = tolerance.maxDiff / 255.0 + 1e-6;
    double sum = 0.0, squares = 0.0;
    std::size_t above = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            if (!mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(actual.width) +
                      static_cast<std::size_t>(x)]) {
                ++stats.skipped;
                continue;
            }
            ++stats.compared;
            bool exceeds = false;
            for (int c = 0; c < actual.channels; ++c) {
                double error = std::abs(static_cast<double>(actual.at(x, y, c)) - expected.at(x, y, c));
                if (std::isnan(error)) error = std::numeric_limits<double>::infinity(); // never a pass
                sum += error;
                squares += error * error;
                exceeds = exceeds || error > warn;
                if (error > stats.max) {
                    stats.max = error;
                    stats.maxX = x;
                    stats.maxY = y;
                    stats.maxChannel = c;
                }
            }
            above += exceeds;
        }
    const double values = static_cast<double>(stats.compared) * actual.channels;
    stats.mean = values > 0 ? sum / values : 0.0;
    stats.rms = values > 0 ? std::sqrt(squares / values) : 0.0;
    stats.psnr = stats.rms > 0 ? 20.0 * std::log10(1.0 / stats.rms) : std::numeric_limits<double>::infinity();
    stats.fractionAbove =
        stats.compared > 0 ? static_cast<double>(above) / static_cast<double>(stats.compared) : 0.0;
    return stats;
}

Verdict judge(const ImageStats& stats, const Tolerance& tolerance) {
    if (stats.sizeMismatch) return {false, "the images differ in size or channel count"};
    if (stats.max * 255.0 > tolerance.hardFail + 1e-4)
        return {false, "max error " + std::to_string(stats.max * 255.0) +
                           "/255 exceeds the hard-fail bound " + std::to_string(tolerance.hardFail) + "/255"};
    if (stats.fractionAbove > tolerance.fraction)
        return {false, std::to_string(stats.fractionAbove * 100) + "% of pixels exceed " +
                           std::to_string(tolerance.maxDiff) + "/255, more than the allowed " +
                           std::to_string(tolerance.fraction * 100) + "%"};
    return {true, "within tolerance"};
}

Image differenceImage(const Image& actual, const Image& expected) {
    Image diff(actual.width, actual.height, 4, ColorSpace::Linear, Precision::U8);
    float largest = 0.0f;
    for (std::size_t i = 0; i < actual.pixels.size() && i < expected.pixels.size(); ++i)
        largest = std::max(largest, std::abs(actual.pixels[i] - expected.pixels[i]));
    const float gain = largest > 0.0f ? 1.0f / largest : 1.0f;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                const int source = std::min(c, actual.channels - 1);
                diff.at(x, y, c) = std::abs(actual.at(x, y, source) - expected.at(x, y, source)) * gain;
            }
            diff.at(x, y, 3) = 1.0f;
        }
    return diff;
}

void saveForViewing(const Image& image, const std::string& folder, const std::string& name) {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / folder;
    std::filesystem::create_directories(dir);
    Image viewable(image.width, image.height, image.channels, ColorSpace::Srgb, Precision::U8);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        viewable.pixels[i] = std::clamp(image.pixels[i], 0.0f, 1.0f);
    writeImage((dir / (name + ".png")).string(), viewable);
}

} // namespace texgraph::testing
