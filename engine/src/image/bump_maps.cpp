#include "texgraph/bump.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace texgraph {
namespace {

Precision twoChannelPrecision(BumpStorage storage) {
    switch (storage) {
    case BumpStorage::Rg8:
        return Precision::S8;
    case BumpStorage::Rg16F:
        return Precision::F16;
    case BumpStorage::Rg32F:
        return Precision::F32;
    }
    return Precision::F32;
}

Precision heightPrecision(BumpStorage storage) {
    return storage == BumpStorage::Rg8 ? Precision::U8 : twoChannelPrecision(storage);
}

int wrapIndex(int i, int size, Wrap wrap) {
    if (wrap == Wrap::Repeat) return ((i % size) + size) % size;
    return std::clamp(i, 0, size - 1);
}

// scale x (dH/du, dH/dv) at texel (x, y).
glm::dvec2 slopeAt(const BumpMapping& bump, const Image& height, int x, int y) {
    const double u = (x + 0.5) / height.width, v = (y + 0.5) / height.height;
    if (bump.height.kind == TextureSource::Kind::Procedural &&
        bump.height.procedural.kind == ProceduralKind::SineBumps)
        return static_cast<double>(bump.scale) * sineBumpsGradient(bump.height.procedural.cells, u, v);
    auto h = [&](int i, int j) {
        return static_cast<double>(height.at(wrapIndex(i, height.width, bump.sampler.wrapU),
                                             wrapIndex(j, height.height, bump.sampler.wrapV), 0));
    };
    // Central differences over two texels; at a clamped edge the one-sided difference over one.
    const int x0 = wrapIndex(x - 1, height.width, bump.sampler.wrapU);
    const int x1 = wrapIndex(x + 1, height.width, bump.sampler.wrapU);
    const int y0 = wrapIndex(y - 1, height.height, bump.sampler.wrapV);
    const int y1 = wrapIndex(y + 1, height.height, bump.sampler.wrapV);
    const double spanX = bump.sampler.wrapU == Wrap::Repeat ? 2.0 : std::max(1, x1 - x0);
    const double spanY = bump.sampler.wrapV == Wrap::Repeat ? 2.0 : std::max(1, y1 - y0);
    return static_cast<double>(bump.scale) * glm::dvec2((h(x + 1, y) - h(x - 1, y)) * height.width / spanX,
                                                        (h(x, y + 1) - h(x, y - 1)) * height.height / spanY);
}

} // namespace

double sineBumpsHeight(int cells, double u, double v) {
    const double k = glm::two_pi<double>() * cells;
    return 0.5 + 0.5 * std::sin(k * u) * std::sin(k * v);
}

glm::dvec2 sineBumpsGradient(int cells, double u, double v) {
    const double k = glm::two_pi<double>() * cells;
    return {0.5 * k * std::cos(k * u) * std::sin(k * v), 0.5 * k * std::sin(k * u) * std::cos(k * v)};
}

Image makeSineBumps(int size, int cells) {
    if (size < 1 || cells < 1) throw Error("SINE_BUMPS: size and cells must be at least 1");
    Image image(size, size, 1, ColorSpace::Linear, Precision::F32);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            image.at(x, y, 0) =
                static_cast<float>(sineBumpsHeight(cells, (x + 0.5) / size, (y + 0.5) / size));
    return image;
}

BumpMap makeBumpMap(const BumpMapping& bump, const Image& height) {
    if (height.width < 1 || height.height < 1 || height.channels < 1)
        throw Error("bump map: the height image is empty");
    switch (bump.variant) {
    case BumpVariant::None:
        throw Error("bump map: the technique does not bump");
    case BumpVariant::ForwardDifference:
    case BumpVariant::CentralDifference: {
        BumpMap map{
            .image = Image(height.width, height.height, 1, ColorSpace::Linear, heightPrecision(bump.storage)),
            .baseFormat = BaseFormat::Luminance,
            .range = bump.scale};
        for (int y = 0; y < height.height; ++y)
            for (int x = 0; x < height.width; ++x) {
                const float h = height.at(x, y, 0);
                map.image.at(x, y, 0) = std::isnan(h) ? 0.0f : h; // a NaN height is flat ground
            }
        quantizeToPrecision(map.image);
        return map;
    }
    case BumpVariant::SuppliedNormalMap:
        throw Error("bump map: a supplied normal map is sampled as it is, not converted");
    case BumpVariant::Precomputed:
    case BumpVariant::NormalMap: {
        BumpMap map{.image = Image(height.width, height.height, 2, ColorSpace::Linear,
                                   twoChannelPrecision(bump.storage)),
                    .baseFormat = BaseFormat::LuminanceAlpha,
                    .range = 1.0f};
        double largest = 0.0;
        for (int y = 0; y < height.height; ++y)
            for (int x = 0; x < height.width; ++x) {
                glm::dvec2 value = slopeAt(bump, height, x, y);
                if (!std::isfinite(value.x) || !std::isfinite(value.y)) value = glm::dvec2(0.0);
                if (bump.variant == BumpVariant::NormalMap) {
                    const double length = bump.normalMapUvLength;
                    value = glm::dvec2(glm::normalize(glm::dvec3(-value / length, 1.0)));
                }
                map.image.at(x, y, 0) = static_cast<float>(value.x);
                map.image.at(x, y, 1) = static_cast<float>(value.y);
                largest = std::max({largest, std::abs(value.x), std::abs(value.y)});
            }
        if (bump.storage == BumpStorage::Rg8 && bump.variant == BumpVariant::Precomputed && largest > 0.0) {
            map.range = static_cast<float>(largest);
            for (float& v : map.image.pixels)
                v = static_cast<float>(v / largest);
        }
        quantizeToPrecision(map.image);
        return map;
    }
    }
    throw Error("bump map: unknown variant");
}

} // namespace texgraph
