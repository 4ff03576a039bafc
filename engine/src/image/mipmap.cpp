// CPU mip generation: an exact area-weighted box filter, in linear light for sRGB colour; alpha optionally
// rescaled per level to keep its alpha-test coverage (mip_coverage.cpp).
#include "texgraph/mipmap.hpp"

#include "util/enum_names.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace texgraph {

namespace {

constexpr EnumName<MipAlpha> kMipAlphaNames[] = {
    {MipAlpha::Plain, "PLAIN"},
    {MipAlpha::PreserveCoverage, "PRESERVE_COVERAGE"},
};
constexpr auto kMipAlphas = valuesOf(kMipAlphaNames);

// One source texel's share of a destination texel along one axis.
struct Tap {
    int source;
    double weight;
};

// Destination texel d covers source interval [d*s/n, (d+1)*s/n) for source size s and destination size n.
// Measured in units of 1/n source texels all bounds are integers, so the overlaps (weights) are exact.
std::vector<std::vector<Tap>> boxTaps(int sourceSize, int destinationSize) {
    std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(destinationSize));
    for (int d = 0; d < destinationSize; ++d) {
        const long begin = static_cast<long>(d) * sourceSize;
        const long end = begin + sourceSize;
        for (int s = static_cast<int>(begin / destinationSize); s < sourceSize; ++s) {
            const long texelBegin = static_cast<long>(s) * destinationSize;
            const long texelEnd = texelBegin + destinationSize;
            if (texelBegin >= end) break;
            const long overlap = std::min(end, texelEnd) - std::max(begin, texelBegin);
            if (overlap > 0) taps[static_cast<std::size_t>(d)].push_back({s, double(overlap) / sourceSize});
        }
    }
    return taps;
}

// The alpha channel of a two- or four-channel image; alpha is coverage, so it is never sRGB-decoded.
int alphaChannel(int channels) {
    return (channels == 2 || channels == 4) ? channels - 1 : -1;
}

bool isEncodedColour(const Image& image, int channel) {
    return image.colorSpace == ColorSpace::Srgb && channel != alphaChannel(image.channels);
}

// An 8-bit value is code/255 (quantizeToPrecision and the image reader make it so); then the table decodes
// it.
float decode(float encoded, Precision precision) {
    if (precision == Precision::U8 && encoded >= 0.0f && encoded <= 1.0f) {
        const int code = static_cast<int>(encoded * 255.0f + 0.5f);
        if (static_cast<float>(code) / 255.0f == encoded) return srgbCodeToLinear(code);
    }
    return srgbToLinear(encoded);
}

// The image's values in linear light, where averaging is physically meaningful.
std::vector<float> toLinear(const Image& image) {
    std::vector<float> linear = image.pixels;
    const auto channels = static_cast<std::size_t>(image.channels);
    for (std::size_t c = 0; c < channels; ++c)
        if (isEncodedColour(image, static_cast<int>(c)))
            for (std::size_t i = c; i < linear.size(); i += channels)
                linear[i] = decode(linear[i], image.precision);
    return linear;
}

// The stored value of a linear mean: an 8-bit sRGB code by table, otherwise encoded here and quantized with
// the rest of the level.
float encode(const Image& destination, int channel, float mean) {
    if (!isEncodedColour(destination, channel)) return mean;
    if (destination.precision == Precision::U8) return static_cast<float>(linearToSrgbCode(mean)) / 255.0f;
    return linearToSrgb(mean);
}

// Even sizes halve exactly: each texel is the mean of a 2x2 block, each source texel weighing 1/2 * 1/2. The
// sum is formed in the order and precision of the general filter below, so both give the same bits; the
// source is decoded as it is read, each texel once, instead of into a copy of the whole level.
void averageBlocks(const Image& source, Image& destination) {
    const auto channels = static_cast<std::size_t>(source.channels);
    const auto sourceRow = static_cast<std::size_t>(source.width) * channels;
    std::array<bool, 4> encoded{};
    for (std::size_t c = 0; c < channels; ++c)
        encoded[c] = isEncodedColour(source, static_cast<int>(c));
    const auto linear = [&](const float* texel, std::size_t c) {
        return encoded[c] ? decode(texel[c], source.precision) : texel[c];
    };
    for (int y = 0; y < destination.height; ++y) {
        const float* top = source.pixels.data() + static_cast<std::size_t>(2 * y) * sourceRow;
        const float* bottom = top + sourceRow;
        for (int x = 0; x < destination.width; ++x) {
            const std::size_t left = static_cast<std::size_t>(2 * x) * channels;
            for (std::size_t c = 0; c < channels; ++c) {
                double sum = 0.0;
                sum += 0.25 * linear(top + left, c);
                sum += 0.25 * linear(top + left + channels, c);
                sum += 0.25 * linear(bottom + left, c);
                sum += 0.25 * linear(bottom + left + channels, c);
                destination.at(x, y, static_cast<int>(c)) =
                    encode(destination, static_cast<int>(c), static_cast<float>(sum));
            }
        }
    }
}

Image downsample(const Image& source) {
    Image destination(std::max(1, source.width / 2), std::max(1, source.height / 2), source.channels,
                      source.colorSpace, source.precision);
    if (source.width % 2 == 0 && source.height % 2 == 0) {
        averageBlocks(source, destination);
        quantizeToPrecision(destination);
        return destination;
    }
    const std::vector<float> linear = toLinear(source);
    const auto columnTaps = boxTaps(source.width, destination.width);
    const auto rowTaps = boxTaps(source.height, destination.height);
    std::vector<double> sum(static_cast<std::size_t>(source.channels));

    for (int y = 0; y < destination.height; ++y) {
        for (int x = 0; x < destination.width; ++x) {
            std::fill(sum.begin(), sum.end(), 0.0);
            for (const Tap& row : rowTaps[static_cast<std::size_t>(y)]) {
                for (const Tap& column : columnTaps[static_cast<std::size_t>(x)]) {
                    const double weight = row.weight * column.weight;
                    for (int c = 0; c < source.channels; ++c)
                        sum[static_cast<std::size_t>(c)] +=
                            weight * linear[source.index(column.source, row.source, c)];
                }
            }
            for (int c = 0; c < source.channels; ++c) {
                const float mean = static_cast<float>(sum[static_cast<std::size_t>(c)]);
                destination.at(x, y, c) = encode(destination, c, mean);
            }
        }
    }
    // Each level is what the GPU would store, and the next level is built from exactly that.
    quantizeToPrecision(destination);
    return destination;
}

} // namespace

std::string_view mipAlphaName(MipAlpha alpha) {
    return nameOf(kMipAlphaNames, alpha);
}
std::optional<MipAlpha> mipAlphaFromName(std::string_view name) {
    return valueOf(kMipAlphaNames, name);
}
std::span<const MipAlpha> allMipAlphas() {
    return kMipAlphas;
}

int fullMipLevelCount(int width, int height) {
    if (width < 1 || height < 1)
        throw std::invalid_argument("fullMipLevelCount: width and height must be >= 1");
    int levels = 1;
    for (int size = std::max(width, height); size > 1; size /= 2)
        ++levels;
    return levels;
}

std::vector<Image> generateMipLevelsBelow(const Image& base, const MipOptions& options) {
    const bool valid = base.width >= 1 && base.height >= 1 && base.channels >= 1 && base.channels <= 4 &&
                       base.pixels.size() == static_cast<std::size_t>(base.width) *
                                                 static_cast<std::size_t>(base.height) *
                                                 static_cast<std::size_t>(base.channels);
    if (!valid) throw std::invalid_argument("generateMipChain: the base image is empty or malformed");

    const bool preserve = options.alpha == MipAlpha::PreserveCoverage;
    if (preserve && alphaChannel(base.channels) < 0)
        throw std::invalid_argument("generateMipChain: preserving alpha coverage needs an image with alpha");
    if (preserve && !(options.coverageCutoff >= 0.0f && options.coverageCutoff <= 1.0f))
        throw std::invalid_argument("generateMipChain: the coverage cutoff must be in [0, 1]");

    std::vector<Image> below;
    below.reserve(static_cast<std::size_t>(fullMipLevelCount(base.width, base.height) - 1));
    for (const Image* previous = &base; previous->width > 1 || previous->height > 1; previous = &below.back())
        below.push_back(downsample(*previous));
    if (preserve) {
        const double target = alphaCoverage(base, options.coverageCutoff);
        for (Image& level : below)
            level = scaleAlphaToCoverage(level, options.coverageCutoff, target);
    }
    return below;
}

std::vector<Image> generateMipChain(Image base, const MipOptions& options) {
    std::vector<Image> below = generateMipLevelsBelow(base, options);
    std::vector<Image> chain;
    chain.reserve(below.size() + 1);
    chain.push_back(std::move(base));
    for (Image& level : below)
        chain.push_back(std::move(level));
    return chain;
}

} // namespace texgraph
