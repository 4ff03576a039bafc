// Captions drawn into pictures, so that a tile or panel says what it shows without the README: the text in
// DejaVu Sans (Debian's fonts-dejavu-core) through OpenImageIO's text rendering, white on a dark band along
// the bottom of the rectangle, shrunk and then cut short with "..." to fit its width.
#pragma once

#include "texgraph/image.hpp"

#include <string>

namespace texgraph::program {

// Draws `text` into `image` (4 channels) at the bottom of the rectangle at (x, y) of width x height.
// Throws texgraph::Error when the font cannot be loaded.
void drawCaption(Image& image, int x, int y, int width, int height, const std::string& text);

} // namespace texgraph::program
