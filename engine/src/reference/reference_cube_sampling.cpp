#include "reference/reference_cube_sampling.hpp"

#include "reference/reference_sampling.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph {
namespace {

std::array<double, 4> storedTexel(const Image& image, long long i, long long j) {
    std::array<double, 4> value{0.0, 0.0, 0.0, 1.0};
    for (int c = 0; c < std::min(image.channels, 4); ++c)
        value[static_cast<std::size_t>(c)] = image.at(static_cast<int>(i), static_cast<int>(j), c);
    return value;
}

// A texel centre just beyond one edge of `face`, folded over that edge onto the box: the coordinate that
// left [-1, 1] is pinned to the edge and its excess goes back along the face's axis, which lands on the
// adjacent face's texel centre in the same row or column (the Vulkan cube-edge rule).
std::array<double, 4> foldedTexel(std::span<const Image, 6> faces, int face, long long i, long long j) {
    const int size = faces[0].width;
    const auto& axes = cubeFaceAxes()[static_cast<std::size_t>(face)];
    double sc = 2.0 * (static_cast<double>(i) + 0.5) / size - 1.0;
    double tc = 2.0 * (static_cast<double>(j) + 0.5) / size - 1.0;
    double major = 1.0;
    for (double* c : {&sc, &tc})
        if (std::abs(*c) > 1.0) {
            major -= std::abs(*c) - 1.0;
            *c = std::copysign(1.0, *c);
        }
    const glm::dvec3 point =
        major * glm::dvec3(axes.major) + sc * glm::dvec3(axes.s) + tc * glm::dvec3(axes.t);
    const auto landed = cubeFaceCoordinate(point);
    const auto clampIndex = [&](double coordinate) {
        return std::clamp(static_cast<long long>(std::floor(coordinate * size)), 0LL,
                          static_cast<long long>(size - 1));
    };
    return storedTexel(faces[static_cast<std::size_t>(landed.face)], clampIndex(landed.s),
                       clampIndex(landed.t));
}

} // namespace

std::array<double, 4> cubeTexel(std::span<const Image, 6> faces, int face, long long i, long long j) {
    const long long size = faces[0].width;
    const bool iInside = i >= 0 && i < size, jInside = j >= 0 && j < size;
    if (iInside && jInside) return storedTexel(faces[static_cast<std::size_t>(face)], i, j);
    if (iInside || jInside) return foldedTexel(faces, face, i, j);
    // A corner: this face's corner texel and the two across its edges.
    const long long ci = std::clamp(i, 0LL, size - 1), cj = std::clamp(j, 0LL, size - 1);
    const auto a = storedTexel(faces[static_cast<std::size_t>(face)], ci, cj);
    const auto b = foldedTexel(faces, face, i, cj);
    const auto c = foldedTexel(faces, face, ci, j);
    std::array<double, 4> average{};
    for (std::size_t k = 0; k < 4; ++k)
        average[k] = (a[k] + b[k] + c[k]) / 3.0;
    return average;
}

std::array<double, 4> sampleReferenceCube(std::span<const Image, 6> faces, Filter filter,
                                          const glm::dvec3& direction) {
    const int size = faces[0].width;
    for (const auto& image : faces)
        if (image.width != size || image.height != size)
            throw Error("cube sampling: the six faces must be square and of one size");
    const auto [face, s, t] = cubeFaceCoordinate(direction);
    const double x = s * size, y = t * size;
    if (filter == Filter::Nearest)
        return cubeTexel(faces, face, std::clamp(static_cast<long long>(std::floor(x)), 0LL, size - 1LL),
                         std::clamp(static_cast<long long>(std::floor(y)), 0LL, size - 1LL));
    const double fx = x - 0.5, fy = y - 0.5;
    const auto x0 = static_cast<long long>(std::floor(fx)), y0 = static_cast<long long>(std::floor(fy));
    const double ax = fx - static_cast<double>(x0), ay = fy - static_cast<double>(y0);
    const auto t00 = cubeTexel(faces, face, x0, y0), t10 = cubeTexel(faces, face, x0 + 1, y0);
    const auto t01 = cubeTexel(faces, face, x0, y0 + 1), t11 = cubeTexel(faces, face, x0 + 1, y0 + 1);
    return bilinearBlend(t00, t10, t01, t11, ax, ay);
}

} // namespace texgraph
