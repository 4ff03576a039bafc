#include "caption.hpp"

#include "texgraph/error.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <algorithm>

namespace texgraph::program {
namespace {

// The font file, found when the build was configured (fonts-dejavu-core).
constexpr const char* kFont = TEXGRAPH_CAPTION_FONT;

int textWidth(const std::string& text, int size) {
    const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, kFont);
    return box.defined() ? box.width() : -1;
}

} // namespace

void drawCaption(Image& image, int x, int y, int width, int height, const std::string& text) {
    if (image.channels != 4 || width <= 8 || height <= 8 || text.empty()) return;
    // As large as a tenth of the height allows, down to 9 pixels; then shortened.
    int size = std::clamp(height / 10, 9, 14);
    std::string shown = text;
    if (textWidth(shown, size) < 0) throw Error(std::string("cannot load the caption font ") + kFont);
    while (size > 9 && textWidth(shown, size) > width - 6)
        --size;
    while (shown.size() > 1 && textWidth(shown, size) > width - 6)
        shown = shown.substr(0, shown.size() - 4) + "...";
    const int band = size + size / 2 + 2;
    const int top = y + height - band;
    // Darken the band, and make it opaque, so that white text reads on any picture (and any alpha).
    for (int row = std::max(top, 0); row < std::min(y + height, image.height); ++row)
        for (int column = std::max(x, 0); column < std::min(x + width, image.width); ++column) {
            for (int c = 0; c < 3; ++c)
                image.at(column, row, c) *= 0.35f * image.at(column, row, 3);
            image.at(column, row, 3) = 1.0f;
        }
    OIIO::ImageBuf canvas(OIIO::ImageSpec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT),
                          image.pixels.data());
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    if (!OIIO::ImageBufAlgo::render_text(canvas, x + 3, top + size + 1, shown, size, kFont, white))
        throw Error("cannot draw the caption \"" + text + "\": " + canvas.geterror());
}

} // namespace texgraph::program
