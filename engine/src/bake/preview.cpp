// The PNG preview of a light map: an exposure, not a tone curve, so that relative brightness (a shadow
// half as bright) reads the same as in the data.
#include "texgraph/lightmap_bake.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph::lightmap {

Image previewImage(const Atlas& atlas) {
    const Image& source = atlas.irradiance;
    std::vector<float> luminance;
    for (int y = 0; y < source.height; ++y)
        for (int x = 0; x < source.width; ++x)
            if (atlas.kind[static_cast<std::size_t>(y) * source.width + x] == TexelKind::Covered)
                luminance.push_back(0.2126f * source.at(x, y, 0) + 0.7152f * source.at(x, y, 1) +
                                    0.0722f * source.at(x, y, 2));
    float white = 1.0f;
    if (!luminance.empty()) {
        const auto at = luminance.begin() + static_cast<std::ptrdiff_t>(0.99 * (luminance.size() - 1));
        std::nth_element(luminance.begin(), at, luminance.end());
        if (*at > 0.0f && std::isfinite(*at)) white = *at;
    }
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

} // namespace texgraph::lightmap
