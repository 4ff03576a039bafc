// The PNG preview of a light map: an exposure, not a tone curve, so that relative brightness (a shadow
// half as bright) reads the same as in the data.
#include "texgraph/lightmap_bake.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph::lightmap {

float previewScale(const Atlas& atlas) {
    const Image& source = atlas.irradiance;
    std::vector<float> luminance;
    for (int y = 0; y < source.height; ++y)
        for (int x = 0; x < source.width; ++x)
            if (atlas.kind[static_cast<std::size_t>(y) * source.width + x] == TexelKind::Covered)
                luminance.push_back(static_cast<float>(
                    lightmap::luminance({source.at(x, y, 0), source.at(x, y, 1), source.at(x, y, 2)})));
    if (luminance.empty()) return 1.0f;
    const auto at = luminance.begin() + static_cast<std::ptrdiff_t>(0.99 * (luminance.size() - 1));
    std::nth_element(luminance.begin(), at, luminance.end());
    return *at > 0.0f && std::isfinite(*at) ? *at : 1.0f;
}

Image previewImage(const Atlas& atlas) {
    const Image& source = atlas.irradiance;
    const float white = previewScale(atlas);
    Image preview(source.width, source.height, 3, ColorSpace::Srgb, Precision::U8);
    for (int y = 0; y < source.height; ++y)
        for (int x = 0; x < source.width; ++x) {
            const bool empty = atlas.kind[static_cast<std::size_t>(y) * source.width + x] == TexelKind::Empty;
            for (int c = 0; c < 3; ++c) {
                const float linear = empty ? (c == 2 ? 0.02f : 0.0f) : source.at(x, y, c) / white;
                preview.at(x, y, c) =
                    linearToSrgb(std::clamp(std::isfinite(linear) ? linear : 0.0f, 0.0f, 1.0f));
            }
        }
    return preview;
}

LightmapTexture lightmapTexture(const Atlas& atlas) {
    const Image& source = atlas.irradiance;
    const auto read = [&](int x, int y) {
        return atlas.kind[static_cast<std::size_t>(y) * source.width + x] != TexelKind::Empty;
    };
    float largest = 0.0f;
    for (int y = 0; y < source.height; ++y)
        for (int x = 0; x < source.width; ++x)
            if (read(x, y))
                for (int c = 0; c < 3; ++c)
                    if (std::isfinite(source.at(x, y, c))) largest = std::max(largest, source.at(x, y, c));
    LightmapTexture texture{.image = Image(source.width, source.height, 3, ColorSpace::Srgb, Precision::U8),
                            .scale = largest > 0.0f ? largest : 1.0f};
    for (int y = 0; y < source.height; ++y)
        for (int x = 0; x < source.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const float linear = read(x, y) ? source.at(x, y, c) / texture.scale : 0.0f;
                texture.image.at(x, y, c) =
                    linearToSrgb(std::clamp(std::isfinite(linear) ? linear : 0.0f, 0.0f, 1.0f));
            }
    return texture;
}

} // namespace texgraph::lightmap
