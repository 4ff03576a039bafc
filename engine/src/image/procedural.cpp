// Deterministic procedural textures that tile: every pattern is periodic with the image size, so a texture
// sampled with REPEAT shows no seam.
#include "texgraph/procedural.hpp"

#include "util/mix_bits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace texgraph {

namespace {

void requirePositive(int value, const char* what) {
    if (value < 1) throw std::invalid_argument(std::string("procedural texture: ") + what + " must be >= 1");
}

Image makeSrgbRgba8(int size) {
    return Image(size, size, 4, ColorSpace::Srgb, Precision::U8);
}

void setPixel(Image& image, int x, int y, Rgba colour) {
    image.at(x, y, 0) = colour.r;
    image.at(x, y, 1) = colour.g;
    image.at(x, y, 2) = colour.b;
    image.at(x, y, 3) = colour.a;
}

// Distance from `position` to the nearest integer, in the same units.
double distanceToNearestInteger(double position) {
    const double fraction = position - std::floor(position);
    return std::min(fraction, 1.0 - fraction);
}


float latticeValue(std::uint32_t seed, int octave, int i, int j) {
    constexpr std::uint32_t golden = 0x9e3779b9u; // keeps the all-zero input away from the hash's fixed point
    std::uint32_t h = mixBits(static_cast<std::uint32_t>(i) + golden);
    h = mixBits(h ^ (static_cast<std::uint32_t>(j) + golden));
    h = mixBits(h ^ (static_cast<std::uint32_t>(octave) + golden));
    h = mixBits(h ^ seed);
    return static_cast<float>(h >> 8) / static_cast<float>(1u << 24);
}

// Quintic fade: zero first and second derivatives at the lattice points, so no creases show between cells.
double fade(double t) {
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// One octave of value noise on a `cells` x `cells` lattice spanning the image; indices wrap, so it tiles.
double valueNoise(std::uint32_t seed, int octave, int cells, double u, double v) {
    const int i0 = std::min(static_cast<int>(u), cells - 1);
    const int j0 = std::min(static_cast<int>(v), cells - 1);
    const int i1 = (i0 + 1) % cells;
    const int j1 = (j0 + 1) % cells;
    const double tx = fade(u - i0);
    const double ty = fade(v - j0);
    const double top = std::lerp(latticeValue(seed, octave, i0, j0), latticeValue(seed, octave, i1, j0), tx);
    const double bottom =
        std::lerp(latticeValue(seed, octave, i0, j1), latticeValue(seed, octave, i1, j1), tx);
    return std::lerp(top, bottom, ty);
}

} // namespace

// Cells are counted with integer arithmetic so every pixel falls in exactly one cell. Seamless when `cells`
// is even (the last cell then differs from the first).
Image makeChecker(int size, int cells, Rgba a, Rgba b) {
    requirePositive(size, "size");
    requirePositive(cells, "cells");
    Image image = makeSrgbRgba8(size);
    for (int y = 0; y < size; ++y) {
        const long cellY = static_cast<long>(y) * cells / size;
        for (int x = 0; x < size; ++x) {
            const long cellX = static_cast<long>(x) * cells / size;
            setPixel(image, x, y, (cellX + cellY) % 2 == 0 ? a : b);
        }
    }
    quantizeToPrecision(image);
    return image;
}

// Bricks are twice as wide as high, with a whole number of bricks per row so rows tile horizontally; odd rows
// are shifted by half a brick. Mortar lines straddle every joint (half of the top line sits at the bottom of
// the image), so the pattern tiles vertically when `rows` is even.
Image makeBricks(int size, int rows, Rgba brick, Rgba mortar) {
    requirePositive(size, "size");
    requirePositive(rows, "rows");
    Image image = makeSrgbRgba8(size);
    const double brickHeight = static_cast<double>(size) / rows;
    const int bricksPerRow = std::max(1, rows / 2);
    const double brickWidth = static_cast<double>(size) / bricksPerRow;
    const double halfMortar = 0.5 * std::max(1.0, 0.12 * brickHeight); // in pixels, never thinner than one

    for (int y = 0; y < size; ++y) {
        const double v = (y + 0.5) / brickHeight;
        const int row = std::min(static_cast<int>(v), rows - 1);
        const bool inHorizontalJoint = distanceToNearestInteger(v) * brickHeight < halfMortar;
        const double rowShift = row % 2 == 1 ? 0.5 : 0.0;
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) / brickWidth + rowShift;
            const bool inVerticalJoint = distanceToNearestInteger(u) * brickWidth < halfMortar;
            setPixel(image, x, y, inHorizontalJoint || inVerticalJoint ? mortar : brick);
        }
    }
    quantizeToPrecision(image);
    return image;
}

// Octave 0 has a 4x4 lattice; each further octave doubles the lattice and halves the amplitude. Octaves whose
// lattice would be finer than the pixels add nothing but aliasing and are skipped.
Image makeNoise(int size, int octaves, std::uint32_t seed) {
    requirePositive(size, "size");
    requirePositive(octaves, "octaves");
    Image image = makeSrgbRgba8(size);
    constexpr int baseCells = 4;

    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            double sum = 0.0;
            double amplitudeSum = 0.0;
            double amplitude = 1.0;
            long cells = baseCells;
            for (int octave = 0; octave < octaves && (octave == 0 || cells <= size); ++octave) {
                const double u = static_cast<double>(x) * static_cast<double>(cells) / size;
                const double v = static_cast<double>(y) * static_cast<double>(cells) / size;
                sum += amplitude * valueNoise(seed, octave, static_cast<int>(cells), u, v);
                amplitudeSum += amplitude;
                amplitude *= 0.5;
                cells *= 2;
            }
            const float grey = static_cast<float>(sum / amplitudeSum);
            setPixel(image, x, y, {grey, grey, grey, 1.0f});
        }
    }
    quantizeToPrecision(image);
    return image;
}

// The crown is an ellipse of small leaves: where fine value noise exceeds a threshold that a coarse "clump"
// noise lowers (denser clusters) and the rim raises (a ragged edge). The trunk flares towards its foot and
// shows through the gaps. Edges are antialiased over about one texel, as painted foliage is, so that alpha
// takes every value near the cutoff and filtered levels do not jump between a few coverages.
Image makeFoliage(int size, int clusters, Rgba leaves, Rgba trunk, std::uint32_t seed) {
    requirePositive(size, "size");
    requirePositive(clusters, "clusters");
    Image image = makeSrgbRgba8(size);
    const double texel = 1.0 / size;
    for (int y = 0; y < size; ++y) {
        const double v = (y + 0.5) * texel;
        for (int x = 0; x < size; ++x) {
            const double u = (x + 0.5) * texel;
            const double du = (u - 0.5) / 0.4, dv = (v - 0.4) / 0.34;
            const double rim = du * du + dv * dv;
            const double clump = valueNoise(seed, 0, clusters, u * clusters, v * clusters);
            const double fine = valueNoise(seed, 1, 8 * clusters, u * 8 * clusters, v * 8 * clusters);
            const double threshold = 0.66 - 0.35 * clump + 0.15 * rim + 3.0 * std::max(0.0, rim - 0.9);
            const double leaf = std::clamp(0.5 + (fine - threshold) / 0.2, 0.0, 1.0);
            const double halfWidth = 0.035 + 0.04 * std::max(0.0, v - 0.55) / 0.4;
            const double wood = std::clamp(0.5 + (halfWidth - std::abs(u - 0.5)) / texel, 0.0, 1.0) *
                                std::clamp(0.5 + (0.94 - v) / texel, 0.0, 1.0) * (v > 0.45 ? 1.0 : 0.0);
            const auto shade = static_cast<float>(0.7 + 0.6 * (fine - 0.5));
            const Rgba lit{leaves.r * shade, leaves.g * shade, leaves.b * shade, 1.0f};
            // Leaves in front of the trunk; where neither is, the leaf colour with alpha 0.
            const auto over = static_cast<float>(wood > 0.0 ? leaf : 1.0);
            setPixel(image, x, y,
                     {std::lerp(trunk.r, lit.r, over), std::lerp(trunk.g, lit.g, over),
                      std::lerp(trunk.b, lit.b, over), static_cast<float>(std::max(leaf, wood))});
        }
    }
    for (float& value : image.pixels)
        value = std::clamp(value, 0.0f, 1.0f);
    quantizeToPrecision(image);
    return image;
}

} // namespace texgraph
