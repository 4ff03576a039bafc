#include "texgraph/environment_map.hpp"

#include "reference/reference_sampling.hpp"
#include "texgraph/cube_faces.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <limits>

namespace texgraph {
namespace {

constexpr std::array<std::pair<EnvironmentMapKind, std::string_view>, 4> kNames{{
    {EnvironmentMapKind::Cube, "CUBE"},
    {EnvironmentMapKind::Sphere, "SPHERE"},
    {EnvironmentMapKind::LatLong, "LAT_LONG"},
    {EnvironmentMapKind::DualParaboloid, "DUAL_PARABOLOID"},
}};

// The direction the formulas see: unit length, +z for a zero or non-finite input.
glm::dvec3 unitDirection(const glm::dvec3& direction) {
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length)) return {0.0, 0.0, 1.0};
    return direction / length;
}

// A disc image's (x, y) in [-1, 1]^2 (x along s, y up the image) from its texture coordinate, and back.
glm::dvec2 discPoint(const glm::dvec2& st) {
    return {2.0 * st.x - 1.0, 1.0 - 2.0 * st.y};
}
glm::dvec2 discCoordinate(const glm::dvec2& point) {
    return {0.5 * (point.x + 1.0), 0.5 * (1.0 - point.y)};
}

} // namespace

std::string_view environmentMapKindName(EnvironmentMapKind kind) {
    for (const auto& [value, name] : kNames)
        if (value == kind) return name;
    return "?";
}

std::optional<EnvironmentMapKind> environmentMapKindFromName(std::string_view name) {
    for (const auto& [value, text] : kNames)
        if (text == name) return value;
    return std::nullopt;
}

int environmentLayerCount(EnvironmentMapKind kind) {
    switch (kind) {
    case EnvironmentMapKind::Cube:
        return 6;
    case EnvironmentMapKind::DualParaboloid:
        return 2;
    case EnvironmentMapKind::Sphere:
    case EnvironmentMapKind::LatLong:
        return 1;
    }
    return 1;
}

glm::ivec2 environmentLayerSize(EnvironmentMapKind kind, int size) {
    return kind == EnvironmentMapKind::LatLong ? glm::ivec2(2 * size, size) : glm::ivec2(size, size);
}

EnvironmentCoordinate environmentCoordinate(EnvironmentMapKind kind, const glm::dvec3& direction) {
    const glm::dvec3 r = unitDirection(direction);
    switch (kind) {
    case EnvironmentMapKind::Cube: {
        const CubeFaceCoordinate face = cubeFaceCoordinate(r);
        return {face.face, {face.s, face.t}};
    }
    case EnvironmentMapKind::Sphere: {
        // m = 2 |R + (0, 0, 1)| = 4 cos(half the angle to the viewer); near (0, 0, -1) it cancels to
        // rounding, where the whole rim is the answer: (1, 1/2) is as right as any rim point.
        const double m = 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
        if (!(m > 1e-12)) return {0, {1.0, 0.5}};
        const glm::dvec2 point(2.0 * r.x / m, 2.0 * r.y / m);
        const double length = glm::length(point);
        return {0, discCoordinate(length > 1.0 ? point / length : point)};
    }
    case EnvironmentMapKind::LatLong:
        // atan2(0, 0) is 0: the poles land in the middle column, finite.
        return {0, {0.5 * (1.0 + std::atan2(r.y, r.x) / glm::pi<double>()), 0.5 * (1.0 - r.z)}};
    case EnvironmentMapKind::DualParaboloid: {
        const int layer = r.z >= 0.0 ? 0 : 1; // on its own side 1 + |Rz| is in [1, 2]: never singular
        return {layer, paraboloidCoordinate(layer, r)};
    }
    }
    return {};
}

glm::dvec2 paraboloidCoordinate(int layer, const glm::dvec3& direction) {
    const glm::dvec3 r = unitDirection(direction);
    const double towards = layer == 0 ? r.z : -r.z;
    glm::dvec2 point = glm::dvec2(r.x, r.y) / std::max(1.0 + towards, 1e-6);
    const double length = glm::length(point);
    // Past the rim the point slides from the rim to the image's corner in its quadrant: the disc is
    // inscribed in the image, so straight out along an axis there is no transparent texel, only the edge.
    const glm::dvec2 corner(point.x < 0.0 ? -1.0 : 1.0, point.y < 0.0 ? -1.0 : 1.0);
    if (!(length > 0.0) && towards < 0.0) return discCoordinate(corner); // (0, 0, -1) seen from the front
    if (length > 1.0) point = glm::mix(point / length, corner, std::min(1.0, (length - 1.0) / 0.25));
    return discCoordinate(point);
}

std::optional<glm::dvec3> environmentDirection(EnvironmentMapKind kind, int layer, const glm::dvec2& st) {
    if (layer < 0 || layer >= environmentLayerCount(kind)) throw Error("environmentDirection: no such layer");
    switch (kind) {
    case EnvironmentMapKind::Cube:
        return glm::normalize(cubeFacePoint(layer, st.x, st.y));
    case EnvironmentMapKind::Sphere: {
        // The mirror ball's normal at the image point, and the view ray (0, 0, -1) reflected about it.
        const glm::dvec2 p = discPoint(st);
        const double rr = glm::dot(p, p);
        if (rr > 1.0) return std::nullopt;
        const glm::dvec3 normal(p, std::sqrt(1.0 - rr));
        return glm::normalize(2.0 * normal.z * normal - glm::dvec3(0.0, 0.0, 1.0));
    }
    case EnvironmentMapKind::LatLong: {
        const double azimuth = glm::pi<double>() * (2.0 * st.x - 1.0);
        const double z = std::clamp(1.0 - 2.0 * st.y, -1.0, 1.0);
        const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
        return glm::dvec3(ring * std::cos(azimuth), ring * std::sin(azimuth), z);
    }
    case EnvironmentMapKind::DualParaboloid: {
        // The paraboloid z = 1/2 - (x^2 + y^2)/2 reflects the axis ray into (2x, 2y, 1 - x^2 - y^2) / (1 +
        // x^2 + y^2).
        const glm::dvec2 p = discPoint(st);
        const double rr = glm::dot(p, p);
        if (rr > 1.0) return std::nullopt;
        const glm::dvec3 front(2.0 * p.x, 2.0 * p.y, 1.0 - rr);
        return (layer == 0 ? front : glm::dvec3(front.x, front.y, -front.z)) / (1.0 + rr);
    }
    }
    return std::nullopt;
}

namespace {

// dR/ds and dR/dt at `st` by central differences of the unit direction (one-sided where a difference would
// step out of a disc image); nothing where the image holds no direction.
std::optional<std::pair<glm::dvec3, glm::dvec3>> directionDerivatives(EnvironmentMapKind kind, int layer,
                                                                      const glm::dvec2& st) {
    const auto centre = environmentDirection(kind, layer, st);
    if (!centre) return std::nullopt;
    constexpr double h = 1e-7;
    auto derivative = [&](const glm::dvec2& step) {
        const auto ahead = environmentDirection(kind, layer, st + step);
        const auto behind = environmentDirection(kind, layer, st - step);
        if (ahead && behind) return (*ahead - *behind) / (2.0 * h);
        if (ahead) return (*ahead - *centre) / h;
        if (behind) return (*centre - *behind) / h;
        return glm::dvec3(0.0);
    };
    return std::pair{derivative({h, 0.0}), derivative({0.0, h})};
}

} // namespace

double texelSolidAngle(EnvironmentMapKind kind, int layer, const glm::dvec2& st, int width, int height) {
    // |dR/ds x dR/dt| times the texel's area in (s, t): the solid angle the texel stands for, to first order.
    const auto derivatives = directionDerivatives(kind, layer, st);
    if (!derivatives) return 0.0;
    return glm::length(glm::cross(derivatives->first, derivatives->second)) /
           (static_cast<double>(width) * static_cast<double>(height));
}

double texelAnisotropy(EnvironmentMapKind kind, int layer, const glm::dvec2& st, int width, int height) {
    // The singular values of the 3 x 2 map from texel steps to direction: the square roots of the Gram
    // matrix's eigenvalues.
    const auto derivatives = directionDerivatives(kind, layer, st);
    if (!derivatives) return 0.0;
    const glm::dvec3 a = derivatives->first / static_cast<double>(width);
    const glm::dvec3 b = derivatives->second / static_cast<double>(height);
    const double p = glm::dot(a, a), q = glm::dot(a, b), r = glm::dot(b, b);
    const double mean = 0.5 * (p + r), spread = std::sqrt(0.25 * (p - r) * (p - r) + q * q);
    const double smallest = mean - spread;
    return smallest > 0.0 ? std::sqrt((mean + spread) / smallest) : std::numeric_limits<double>::infinity();
}

SamplingUniformity samplingUniformity(EnvironmentMapKind kind, int size) {
    if (size < 1) throw Error("samplingUniformity: the size must be at least 1");
    const glm::ivec2 extent = environmentLayerSize(kind, size);
    SamplingUniformity result;
    result.smallest = std::numeric_limits<double>::infinity();
    for (int layer = 0; layer < environmentLayerCount(kind); ++layer)
        for (int y = 0; y < extent.y; ++y)
            for (int x = 0; x < extent.x; ++x) {
                const glm::dvec2 st((x + 0.5) / extent.x, (y + 0.5) / extent.y);
                if (!environmentDirection(kind, layer, st)) continue;
                const double omega = texelSolidAngle(kind, layer, st, extent.x, extent.y);
                if (!(omega > 0.0)) continue;
                result.worstAnisotropy =
                    std::max(result.worstAnisotropy, texelAnisotropy(kind, layer, st, extent.x, extent.y));
                result.largest = std::max(result.largest, omega);
                result.smallest = std::min(result.smallest, omega);
                result.totalSolidAngle += omega;
                ++result.texels;
            }
    result.largestOverSmallest = result.texels > 0 ? result.largest / result.smallest : 0.0;
    if (result.texels == 0) result.smallest = 0.0;
    return result;
}

glm::dvec3 proceduralEnvironment(const glm::dvec3& direction) {
    const glm::dvec3 r = unitDirection(direction);
    const double elevation = std::asin(std::clamp(r.z, -1.0, 1.0));
    const glm::dvec3 zenith(0.25, 0.45, 0.9), horizon(0.85, 0.9, 1.0), ground(0.3, 0.25, 0.2);
    glm::dvec3 colour =
        r.z >= 0.0 ? glm::mix(horizon, zenith, std::sqrt(r.z)) : glm::mix(ground, 0.5 * ground, -r.z);
    const double degree = glm::pi<double>() / 180.0;
    // Lines: distance in degrees to the nearest multiple of 30 of longitude (measured along the parallel) and
    // of latitude, darkened within half a degree with a smooth edge.
    const double longitude = std::atan2(r.y, r.x) / degree, latitude = elevation / degree;
    auto lineDistance = [](double angle) { return std::abs(angle - 30.0 * std::round(angle / 30.0)); };
    const double toMeridian = lineDistance(longitude) * std::cos(elevation);
    const double toParallel = lineDistance(latitude);
    auto smooth = [](double edge0, double edge1, double x) {
        const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t);
    };
    const double line = 1.0 - smooth(0.25, 0.75, std::min(toMeridian, toParallel));
    colour *= 1.0 - 0.7 * line;
    // The sun: 3 degrees, one degree of soft edge, bright (an HDR value).
    const glm::dvec3 sun = glm::normalize(glm::dvec3(std::cos(30.0 * degree), 0.0, std::sin(30.0 * degree)));
    const double angle = std::acos(std::clamp(glm::dot(r, sun), -1.0, 1.0)) / degree;
    colour += glm::dvec3(20.0, 18.0, 14.0) * (1.0 - smooth(2.5, 3.5, angle));
    return colour;
}

EnvironmentImages makeEnvironmentImages(EnvironmentMapKind kind, int size, const Radiance& radiance,
                                        int samples) {
    if (size < 1 || samples < 1) throw Error("makeEnvironmentImages: size and samples must be at least 1");
    const glm::ivec2 extent = environmentLayerSize(kind, size);
    EnvironmentImages map{.kind = kind, .layers = {}};
    for (int layer = 0; layer < environmentLayerCount(kind); ++layer) {
        Image image(extent.x, extent.y, 4, ColorSpace::Linear, Precision::F32);
        for (int y = 0; y < extent.y; ++y)
            for (int x = 0; x < extent.x; ++x) {
                glm::dvec3 sum(0.0);
                int count = 0;
                for (int j = 0; j < samples; ++j)
                    for (int i = 0; i < samples; ++i) {
                        const glm::dvec2 st((x + (i + 0.5) / samples) / extent.x,
                                            (y + (j + 0.5) / samples) / extent.y);
                        if (const auto direction = environmentDirection(kind, layer, st)) {
                            sum += radiance(*direction);
                            ++count;
                        }
                    }
                // Outside a disc: the colour of the rim point on the way out, with alpha 0, so that filtering
                // across the rim blends real colours and only alpha says where the disc ends.
                glm::dvec3 value = count > 0 ? sum / static_cast<double>(count) : glm::dvec3(0.0);
                if (count == 0) {
                    const glm::dvec2 centre((x + 0.5) / extent.x - 0.5, (y + 0.5) / extent.y - 0.5);
                    const double radius = glm::length(centre);
                    const glm::dvec2 rim = radius > 0.0
                                               ? glm::dvec2(0.5) + centre * (0.5 / radius) * (1.0 - 1e-9)
                                               : glm::dvec2(0.5);
                    if (const auto direction = environmentDirection(kind, layer, rim))
                        value = radiance(*direction);
                }
                for (int c = 0; c < 3; ++c)
                    image.at(x, y, c) = static_cast<float>(value[c]);
                image.at(x, y, 3) = count > 0 ? 1.0f : 0.0f;
            }
        map.layers.push_back(std::move(image));
    }
    return map;
}

glm::dvec3 sampleEnvironment(const EnvironmentImages& map, const glm::dvec3& direction) {
    const EnvironmentCoordinate at = environmentCoordinate(map.kind, direction);
    // Lat/long wraps around in s; everything else clamps to the edge.
    SamplerDesc sampler = SamplerDesc::bilinear(Wrap::ClampToEdge);
    if (map.kind == EnvironmentMapKind::LatLong) sampler.wrapU = Wrap::Repeat;
    const auto value =
        sampleReference(map.layers.at(static_cast<std::size_t>(at.layer)), sampler, at.st.x, at.st.y);
    return {value[0], value[1], value[2]};
}

glm::dvec2 latLongGradient(const glm::dvec2& st, glm::dvec2 step) {
    step.x -= std::round(step.x);
    // The angle on the unit sphere: azimuth 2 pi s on a ring of radius sqrt(1 - z^2), and z = 1 - 2t.
    const double z = 1.0 - 2.0 * st.y, ring = std::max(0.0, 1.0 - z * z);
    const double turn = 2.0 * glm::pi<double>();
    const double angle =
        std::sqrt(step.x * step.x * turn * turn * ring + 4.0 * step.y * step.y / std::max(1e-6, ring));
    const double limit = angle / turn;
    return {std::clamp(step.x, -limit, limit), step.y};
}

EnvironmentDifference compareEnvironments(const EnvironmentImages& a, const EnvironmentImages& b) {
    if (a.kind != b.kind || a.layers.size() != b.layers.size())
        throw Error("compareEnvironments: the maps are of different kinds");
    EnvironmentDifference difference;
    double weightedSquares = 0.0, weights = 0.0;
    for (std::size_t layer = 0; layer < a.layers.size(); ++layer) {
        const Image& x = a.layers[layer];
        const Image& y = b.layers[layer];
        if (x.width != y.width || x.height != y.height || x.channels < 3 || y.channels < 3)
            throw Error("compareEnvironments: layer " + std::to_string(layer) + " differs in size");
        for (int row = 0; row < x.height; ++row)
            for (int column = 0; column < x.width; ++column) {
                const glm::dvec2 st((column + 0.5) / x.width, (row + 0.5) / x.height);
                const double weight = texelSolidAngle(a.kind, static_cast<int>(layer), st, x.width, x.height);
                if (!(weight > 0.0)) continue; // outside a disc: no direction
                for (int c = 0; c < 3; ++c) {
                    const double d = static_cast<double>(x.at(column, row, c)) - y.at(column, row, c);
                    weightedSquares += weight * d * d / 3.0;
                    difference.max = std::max(difference.max, std::abs(d));
                }
                weights += weight;
            }
    }
    difference.rms = weights > 0.0 ? std::sqrt(weightedSquares / weights) : 0.0;
    return difference;
}

} // namespace texgraph
