// A scene's images as textures, the way both glTF renderers load them: each image once per colour space and
// mip choice it is read with, the mip chains made on every core at once, then uploaded one by one in a
// fixed order with the load's progress reported.
#pragma once

#include "texgraph/gpu/texture.hpp"
#include "texgraph/load_progress.hpp"
#include "texgraph/view_scene.hpp"

#include <span>
#include <vector>

namespace texgraph {

class Context;

struct ViewImageUse {
    int image = 0;
    ColorSpace space = ColorSpace::Srgb;
    bool mipmaps = true;
    BaseFormat baseFormat = BaseFormat::Rgba;
    int channel = -1; // >= 0: that channel alone, in every channel of the texture (read as LUMINANCE)
};

struct ViewTextures {
    std::vector<Texture> textures; // per use, in order
    int levels = 0;                // the levels uploaded, all textures together
};

ViewTextures uploadViewImages(const Context& context, const ViewScene& scene,
                              std::span<const ViewImageUse> uses, const LoadProgressCallback& progress);

} // namespace texgraph
