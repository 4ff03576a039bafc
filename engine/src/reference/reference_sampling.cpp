#include "reference/reference_sampling.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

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

// One level with an explicit filter: magnification and minification differ only in which filter they use.
std::array<double, 4> sampleLevel(const Image& image, const SamplerDesc& sampler, Filter filter, double u,
                                  double v) {
    const double x = u * image.width;
    const double y = v * image.height;
    if (filter == Filter::Nearest)
        return texel(image, sampler, static_cast<long long>(std::floor(x)),
                     static_cast<long long>(std::floor(y)));
    const double fx = x - 0.5, fy = y - 0.5;
    const auto x0 = static_cast<long long>(std::floor(fx)), y0 = static_cast<long long>(std::floor(fy));
    const double ax = fx - static_cast<double>(x0), ay = fy - static_cast<double>(y0);
    const auto t00 = texel(image, sampler, x0, y0), t10 = texel(image, sampler, x0 + 1, y0);
    const auto t01 = texel(image, sampler, x0, y0 + 1), t11 = texel(image, sampler, x0 + 1, y0 + 1);
    return bilinearBlend(t00, t10, t01, t11, ax, ay);
}

std::array<double, 4> mix(const std::array<double, 4>& a, const std::array<double, 4>& b, double t) {
    std::array<double, 4> result{};
    for (std::size_t c = 0; c < 4; ++c)
        result[c] = a[c] * (1.0 - t) + b[c] * t;
    return result;
}

// lambda of the Vulkan specification: the biased lod clamped to the sampler's range. MipMode::None follows
// the engine's samplers, which replace the range by [0, 0.25] so that Vulkan never leaves level 0.
double clampedLod(const SamplerDesc& sampler, double lod) {
    const bool levelZeroOnly = sampler.mipMode == MipMode::None;
    const double minLod = levelZeroOnly ? 0.0 : sampler.minLod;
    const double maxLod = levelZeroOnly ? 0.25 : sampler.maxLod;
    if (minLod > maxLod)
        throw Error("sampler minLod " + std::to_string(minLod) + " exceeds maxLod " + std::to_string(maxLod));
    return std::clamp(lod + static_cast<double>(sampler.lodBias), minLod, maxLod);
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

std::array<double, 4> bilinearBlend(const std::array<double, 4>& t00, const std::array<double, 4>& t10,
                                    const std::array<double, 4>& t01, const std::array<double, 4>& t11, double ax,
                                    double ay) {
    std::array<double, 4> result{};
    for (std::size_t c = 0; c < 4; ++c)
        result[c] =
            (1 - ax) * (1 - ay) * t00[c] + ax * (1 - ay) * t10[c] + (1 - ax) * ay * t01[c] + ax * ay * t11[c];
    return result;
}

std::array<double, 4> sampleReference(const Image& image, const SamplerDesc& sampler, double u, double v) {
    return sampleLevel(image, sampler, sampler.magFilter, u, v);
}

std::array<double, 4> sampleReferenceMip(std::span<const Image> levels, const SamplerDesc& sampler, double u,
                                         double v, double lod) {
    if (levels.empty()) throw Error("sampleReferenceMip: the mip chain has no levels");
    const double lambda = clampedLod(sampler, lod);
    if (lambda <= 0.0) return sampleLevel(levels[0], sampler, sampler.magFilter, u, v);

    const auto lastLevel = static_cast<double>(levels.size() - 1);
    const double d = std::min(lambda, lastLevel);
    const auto level = [&](double index) -> const Image& { return levels[static_cast<std::size_t>(index)]; };
    switch (sampler.mipMode) {
    case MipMode::None:
        return sampleLevel(levels[0], sampler, sampler.minFilter, u, v);
    case MipMode::Nearest:
        // Vulkan's preferred rounding: to the nearest level, a half rounding down (lod 0.5 -> level 0).
        return sampleLevel(level(std::ceil(d + 0.5) - 1.0), sampler, sampler.minFilter, u, v);
    case MipMode::Linear: {
        const double lower = std::floor(d);
        const double upper = std::min(lower + 1.0, lastLevel);
        return mix(sampleLevel(level(lower), sampler, sampler.minFilter, u, v),
                   sampleLevel(level(upper), sampler, sampler.minFilter, u, v), d - lower);
    }
    }
    return sampleLevel(levels[0], sampler, sampler.minFilter, u, v);
}

double referenceLod(double dudx, double dvdx, double dudy, double dvdy, int width, int height) {
    const double rhoX = std::hypot(dudx * width, dvdx * height);
    const double rhoY = std::hypot(dudy * width, dvdy * height);
    return std::log2(std::max(rhoX, rhoY));
}

namespace {

void widen(ReferenceRange& range, const std::array<double, 4>& value) {
    for (std::size_t c = 0; c < 4; ++c) {
        range.low[c] = std::min(range.low[c], value[c]);
        range.high[c] = std::max(range.high[c], value[c]);
    }
}

ReferenceRange emptyRange() {
    ReferenceRange range;
    range.low.fill(std::numeric_limits<double>::infinity());
    range.high.fill(-std::numeric_limits<double>::infinity());
    return range;
}

// Positions along one axis where the filtered value of a level can be extreme within +-delta of `x`: the
// ends, the centre, and (bilinear is piecewise bilinear between texel centres) every texel-centre crossing.
std::vector<double> axisCandidates(double x, double delta, int size) {
    std::vector<double> candidates{x - delta, x, x + delta};
    for (double k = std::floor((x - delta) * size - 0.5); k <= std::ceil((x + delta) * size - 0.5);
         k += 1.0) {
        const double centre = (k + 0.5) / size;
        if (centre > x - delta && centre < x + delta) candidates.push_back(centre);
    }
    return candidates;
}

// One level filtered with weights one step off in either axis. A bilinear function on a rectangle takes its
// extremes at corners, so the candidates' grid bounds it.
ReferenceRange levelRange(const Image& image, const SamplerDesc& sampler, Filter filter, double u, double v,
                          const FilterPrecision& precision) {
    const double step = std::ldexp(1.0, -precision.subTexelBits);
    ReferenceRange range = emptyRange();
    for (double cu : axisCandidates(u, step / image.width, image.width))
        for (double cv : axisCandidates(v, step / image.height, image.height))
            widen(range, sampleLevel(image, sampler, filter, cu, cv));
    return range;
}

// The range at one level of detail, the mip blend weight one step off either way.
ReferenceRange rangeAtLod(std::span<const Image> levels, const SamplerDesc& sampler, double u, double v,
                          double lambda, const FilterPrecision& precision) {
    if (lambda <= 0.0) return levelRange(levels[0], sampler, sampler.magFilter, u, v, precision);
    const auto lastLevel = static_cast<double>(levels.size() - 1);
    const double d = std::min(lambda, lastLevel);
    const auto level = [&](double index) -> const Image& { return levels[static_cast<std::size_t>(index)]; };
    switch (sampler.mipMode) {
    case MipMode::None:
        return levelRange(levels[0], sampler, sampler.minFilter, u, v, precision);
    case MipMode::Nearest:
        return levelRange(level(std::ceil(d + 0.5) - 1.0), sampler, sampler.minFilter, u, v, precision);
    case MipMode::Linear:
        break;
    }
    const double lower = std::floor(d);
    const double upper = std::min(lower + 1.0, lastLevel);
    const ReferenceRange a = levelRange(level(lower), sampler, sampler.minFilter, u, v, precision);
    const ReferenceRange b = levelRange(level(upper), sampler, sampler.minFilter, u, v, precision);
    const double weightStep = std::ldexp(1.0, -precision.mipmapBits);
    ReferenceRange range = emptyRange();
    // (1 - w) A + w B is linear in each of A, B and w: its extremes are at the corners of their ranges.
    for (double w : {std::max(0.0, d - lower - weightStep), std::min(1.0, d - lower + weightStep)})
        for (const auto* from : {&a.low, &a.high})
            for (const auto* to : {&b.low, &b.high})
                widen(range, mix(*from, *to, w));
    return range;
}

} // namespace

ReferenceRange sampleReferenceMipRange(std::span<const Image> levels, const SamplerDesc& sampler, double u,
                                       double v, double lod, const FilterPrecision& precision,
                                       double lodTolerance) {
    if (levels.empty()) throw Error("sampleReferenceMipRange: the mip chain has no levels");
    // The level of detail at both ends of its tolerance, and at every level boundary in between (where
    // magnification turns into minification, or NEAREST mip selection changes level).
    std::vector<double> lambdas{clampedLod(sampler, lod - lodTolerance), clampedLod(sampler, lod),
                                clampedLod(sampler, lod + lodTolerance)};
    const double low = lambdas.front(), high = lambdas.back();
    for (double boundary = std::floor(low * 2.0) / 2.0; boundary <= high; boundary += 0.5)
        if (boundary > low && boundary < high)
            for (double side : {-1e-9, 1e-9})
                lambdas.push_back(boundary + side);
    ReferenceRange range = emptyRange();
    for (double lambda : lambdas) {
        const ReferenceRange at = rangeAtLod(levels, sampler, u, v, lambda, precision);
        widen(range, at.low);
        widen(range, at.high);
    }
    return range;
}

} // namespace texgraph
