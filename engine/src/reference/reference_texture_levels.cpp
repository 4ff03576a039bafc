#include "reference/reference_texture_levels.hpp"

#include "reference/reference_sampling.hpp"
#include "texgraph/mipmap.hpp"
#include "texgraph/texture_source_images.hpp"

#include <algorithm>

namespace texgraph {

const std::vector<Image>& ReferenceTextureLevels::levelsOf(const TextureSource& source) {
    if (auto found = levels_.find(&source); found != levels_.end()) return found->second;
    const Image image = loadTextureSourceImage(source, baseDir_);
    std::vector<Image> levels =
        source.mipmaps ? generateMipChain(image, source.mipOptions) : std::vector<Image>{image};
    // Vulkan decodes sRGB per texel before it filters (and substitutes the border colour after decoding):
    // decode every stored level once, then filter linear values. Alpha and intensity textures are stored
    // linear whatever the image says (texture.cpp does the same).
    const bool colorData =
        source.baseFormat != BaseFormat::Alpha && source.baseFormat != BaseFormat::Intensity;
    if (colorData && source.colorSpace == ColorSpace::Srgb)
        for (auto& level : levels) {
            for (int y = 0; y < level.height; ++y)
                for (int x = 0; x < level.width; ++x)
                    for (int c = 0; c < std::min(level.channels, 3); ++c)
                        level.at(x, y, c) = static_cast<float>(referenceSrgbToLinear(level.at(x, y, c)));
            level.colorSpace = ColorSpace::Linear;
        }
    return levels_.emplace(&source, std::move(levels)).first->second;
}

} // namespace texgraph
