#include "view_textures.hpp"

#include "texgraph/error.hpp"

#include <future>
#include <optional>

namespace texgraph {

ViewTextures uploadViewImages(const Context& context, const ViewScene& scene,
                              std::span<const ViewImageUse> uses, const LoadProgressCallback& progress) {
    struct Wanted {
        ViewImageUse use;
        std::optional<Image>
            retagged; // a copy in the use's space, where the decoded image is tagged otherwise
        std::future<std::vector<Image>> below;
    };
    std::vector<Wanted> wanted;
    for (const ViewImageUse& use : uses) {
        const ViewImage& image = scene.images.at(static_cast<std::size_t>(use.image));
        if (image.pixels.empty()) throw Error(image.label + ": used, but not decoded");
        Wanted& texture = wanted.emplace_back(Wanted{.use = use});
        if (image.pixels.colorSpace != use.space || use.channel >= 0) {
            texture.retagged = image.pixels;
            texture.retagged->colorSpace = use.space;
        }
        if (use.channel >= 0) {
            Image& copy = *texture.retagged;
            // A grey image's R, G and B are its grey, as the image reads everywhere else; an alpha it
            // lacks is 1.
            const auto n = static_cast<std::size_t>(copy.channels);
            const bool grey = n <= 2;
            const std::size_t c =
                use.channel == 3 ? (grey ? 1 : 3) : (grey ? 0 : static_cast<std::size_t>(use.channel));
            for (std::size_t i = 0; i < copy.pixels.size(); i += n) {
                const float value = c < n ? copy.pixels[i + c] : 1.0f;
                for (std::size_t k = 0; k < n; ++k)
                    copy.pixels[i + k] = value;
            }
        }
    }
    const auto baseOf = [&](const Wanted& texture) -> const Image& {
        return texture.retagged ? *texture.retagged
                                : scene.images[static_cast<std::size_t>(texture.use.image)].pixels;
    };
    for (Wanted& texture : wanted) // after the last emplace_back: the tasks hold references into `wanted`
        texture.below = std::async(std::launch::async, [&context, &scene, &texture, &baseOf] {
            return Texture::levelsBelow2D(
                context, baseOf(texture),
                {.baseFormat = texture.use.baseFormat,
                 .mipmaps = texture.use.mipmaps,
                 .name = scene.images[static_cast<std::size_t>(texture.use.image)].label});
        });
    ViewTextures result;
    const auto report = [&] {
        if (progress)
            progress({.step = "uploading textures", .done = result.textures.size(), .total = wanted.size()});
    };
    report();
    for (Wanted& texture : wanted) {
        const std::vector<Image> below = texture.below.get(); // rethrows what the chain threw
        result.textures.push_back(Texture::create2DFromLevels(
            context, baseOf(texture), below,
            {.baseFormat = texture.use.baseFormat,
             .name = scene.images[static_cast<std::size_t>(texture.use.image)].label}));
        result.levels += 1 + static_cast<int>(below.size());
        report();
    }
    return result;
}

} // namespace texgraph
