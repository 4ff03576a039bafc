#include "texgraph/reference_sampling.hpp"

#include <cmath>

namespace texgraph {
namespace {

long long floorMod(long long a, long long b) {
    const long long r = a % b;
    return r < 0 ? r + b : r;
}

std::array<double, 4> texel(const Image& image, const SamplerDesc& sampler, long long x, long long y) {
    const auto wx = wrapTexelIndex(sampler.wrapU, x, image.width);
    const auto wy = wrapTexelIndex(sampler.wrapV, y, image.height);
    if (!wx || !wy)
        return {sampler.borderColor[0], sampler.borderColor[1], sampler.borderColor[2],
                sampler.borderColor[3]};
    std::array<double, 4> value{0.0, 0.0, 0.0, 1.0};
    for (int c = 0; c < image.channels && c < 4; ++c)
        value[static_cast<std::size_t>(c)] = image.at(*wx, *wy, c);
    return value;
}

} // namespace

std::optional<int> wrapTexelIndex(Wrap wrap, long long i, int size) {
    switch (wrap) {
    case Wrap::Repeat:
        return static_cast<int>(floorMod(i, size));
    case Wrap::MirroredRepeat: {
        // Vulkan: mirror(i) = i for i >= 0 else -(1 + i); then (size - 1) - mirror((i mod 2size) - size).
        const long long t = floorMod(i, 2LL * size) - size;
        const long long mirrored = t >= 0 ? t : -(1 + t);
        return static_cast<int>(size - 1 - mirrored);
    }
    case Wrap::ClampToEdge:
        return static_cast<int>(i < 0 ? 0 : (i >= size ? size - 1 : i));
    case Wrap::ClampToBorder:
        if (i < 0 || i >= size) return std::nullopt;
        return static_cast<int>(i);
    }
    return std::nullopt;
}

std::array<double, 4> sampleReference(const Image& image, const SamplerDesc& sampler, double u, double v) {
    const double x = u * image.width;
    const double y = v * image.height;
    if (sampler.magFilter == Filter::Nearest)
        return texel(image, sampler, static_cast<long long>(std::floor(x)),
                     static_cast<long long>(std::floor(y)));
    const double fx = x - 0.5, fy = y - 0.5;
    const auto x0 = static_cast<long long>(std::floor(fx)), y0 = static_cast<long long>(std::floor(fy));
    const double ax = fx - static_cast<double>(x0), ay = fy - static_cast<double>(y0);
    const auto t00 = texel(image, sampler, x0, y0), t10 = texel(image, sampler, x0 + 1, y0);
    const auto t01 = texel(image, sampler, x0, y0 + 1), t11 = texel(image, sampler, x0 + 1, y0 + 1);
    std::array<double, 4> result{};
    for (std::size_t c = 0; c < 4; ++c)
        result[c] =
            (1 - ax) * (1 - ay) * t00[c] + ax * (1 - ay) * t10[c] + (1 - ax) * ay * t01[c] + ax * ay * t11[c];
    return result;
}

} // namespace texgraph
