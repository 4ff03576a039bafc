// A piecewise-constant density over the cells of a latitude-longitude grid: a cell's chance is its
// luminance times its solid angle (plus a floor, so that no direction the sky lights has density 0), and
// within a cell directions are uniform in (φ, cos θ), i.e. uniform in solid angle.
#include "bake/sky_sampling.hpp"

#include "bake/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace texgraph::lightmap {
namespace {

// cos θ at the top of row `row` of `height` (θ from +y).
double rowCos(int row, int height) {
    return std::cos(glm::pi<double>() * row / height);
}

// The solid angle of a cell of row `row`.
double cellSolidAngle(int row, int width, int height) {
    return glm::two_pi<double>() / width * (rowCos(row, height) - rowCos(row + 1, height));
}

} // namespace

SkySampler::SkySampler(const SkyLight& sky, int width, int height) : width_(width), height_(height) {
    if (!sky.radiance || !(sky.intensity > 0.0)) return;
    cellChance_.assign(static_cast<std::size_t>(width) * height, 0.0);
    cellCdf_.assign(cellChance_.size(), 0.0);
    rowCdf_.assign(static_cast<std::size_t>(height), 0.0);
    std::vector<double> rowWeight(static_cast<std::size_t>(height), 0.0);
    double mean = 0.0;
    for (int y = 0; y < height; ++y) {
        const double solidAngle = cellSolidAngle(y, width, height);
        for (int x = 0; x < width; ++x) {
            const double phi = glm::two_pi<double>() * (x + 0.5) / width;
            const double cosTheta = 0.5 * (rowCos(y, height) + rowCos(y + 1, height));
            const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
            const glm::dvec3 d(sinTheta * std::cos(phi), cosTheta, sinTheta * std::sin(phi));
            const double l = std::max(0.0, luminance(sky.radiance(d) * sky.intensity));
            cellChance_[static_cast<std::size_t>(y) * width + x] = (std::isfinite(l) ? l : 0.0) * solidAngle;
            mean += cellChance_[static_cast<std::size_t>(y) * width + x];
        }
    }
    if (!(mean > 0.0)) return;
    // A floor of 1 % of the mean per unit solid angle: a sky brighter between the grid's sample points
    // than at them is still drawn now and then, and the estimate stays unbiased.
    const double floor = 0.01 * mean / (4.0 * glm::pi<double>());
    for (int y = 0; y < height; ++y) {
        const double solidAngle = cellSolidAngle(y, width, height);
        double row = 0.0;
        for (int x = 0; x < width; ++x) {
            double& chance = cellChance_[static_cast<std::size_t>(y) * width + x];
            chance += floor * solidAngle;
            row += chance;
            cellCdf_[static_cast<std::size_t>(y) * width + x] = row;
        }
        for (int x = 0; x < width; ++x)
            cellCdf_[static_cast<std::size_t>(y) * width + x] /= row;
        rowWeight[static_cast<std::size_t>(y)] = row;
        total_ += row;
    }
    double running = 0.0;
    for (int y = 0; y < height; ++y) {
        running += rowWeight[static_cast<std::size_t>(y)];
        rowCdf_[static_cast<std::size_t>(y)] = running / total_;
    }
    for (double& chance : cellChance_)
        chance /= total_;
}

SkySampler::Sample SkySampler::sample(double u1, double u2, double u3, double u4) const {
    Sample result;
    if (empty()) return result;
    const int y = static_cast<int>(std::min<std::ptrdiff_t>(
        std::upper_bound(rowCdf_.begin(), rowCdf_.end(), u1) - rowCdf_.begin(), height_ - 1));
    const auto rowBegin = cellCdf_.begin() + static_cast<std::ptrdiff_t>(y) * width_;
    const int x = static_cast<int>(
        std::min<std::ptrdiff_t>(std::upper_bound(rowBegin, rowBegin + width_, u2) - rowBegin, width_ - 1));
    const double top = rowCos(y, height_), bottom = rowCos(y + 1, height_);
    const double cosTheta = top + u3 * (bottom - top);
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    const double phi = glm::two_pi<double>() * (x + u4) / width_;
    result.direction = {sinTheta * std::cos(phi), cosTheta, sinTheta * std::sin(phi)};
    const double solidAngle = cellSolidAngle(y, width_, height_);
    result.density = cellChance_[static_cast<std::size_t>(y) * width_ + x] / solidAngle;
    return result;
}

double SkySampler::density(const glm::dvec3& direction) const {
    if (empty()) return 0.0;
    const double cosTheta = std::clamp(direction.y, -1.0, 1.0);
    const int y =
        std::clamp(static_cast<int>(std::acos(cosTheta) / glm::pi<double>() * height_), 0, height_ - 1);
    double phi = std::atan2(direction.z, direction.x);
    if (phi < 0.0) phi += glm::two_pi<double>();
    const int x = std::clamp(static_cast<int>(phi / glm::two_pi<double>() * width_), 0, width_ - 1);
    const double solidAngle = cellSolidAngle(y, width_, height_);
    return cellChance_[static_cast<std::size_t>(y) * width_ + x] / solidAngle;
}

} // namespace texgraph::lightmap
