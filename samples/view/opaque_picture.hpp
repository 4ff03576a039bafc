// The picture texview writes (headless or as a window's screenshot) is opaque, the scene over the clear
// colour: what alpha a technique leaves (a masked or blended material's own) is not the picture's.
#pragma once

#include "texgraph/image.hpp"

namespace texview {

inline void makeOpaque(texgraph::Image& picture) {
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x)
            picture.at(x, y, 3) = 1.0f;
}

} // namespace texview
