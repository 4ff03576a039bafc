// The bake's random numbers and the directions and points drawn from them, one definition for the bake's
// estimator and the path-traced reference.
#pragma once

#include "texgraph/lightmap_lights.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

namespace texgraph::lightmap {

// SplitMix64: a tiny, well-mixed generator; seeded per texel, the samples do not depend on thread order.
struct SplitMix {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)
};

// A generator for one texel and one purpose (`stream`: ambient occlusion and the indirect light draw
// apart, so turning one on does not change the other's numbers).
inline SplitMix texelRandom(std::uint32_t seed, std::uint64_t stream, int atlas, int x, int y) {
    const std::uint64_t texel = (static_cast<std::uint64_t>(atlas) << 32) |
                                (static_cast<std::uint64_t>(y) << 16) | static_cast<std::uint64_t>(x);
    SplitMix random{(static_cast<std::uint64_t>(seed) * 0x9e3779b97f4a7c15ull) ^ texel ^ (stream << 56)};
    random.next();
    return random;
}

// Cosine-weighted direction about `normal` (Malley's method: uniform on the disc, lifted to the
// hemisphere); its density is cos θ / π.
inline glm::dvec3 cosineDirection(const glm::dvec3& normal, double u1, double u2) {
    const glm::dvec3 helper = std::abs(normal.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 tangent = glm::normalize(glm::cross(helper, normal));
    const glm::dvec3 bitangent = glm::cross(normal, tangent);
    const double radius = std::sqrt(u1), angle = glm::two_pi<double>() * u2;
    return radius * std::cos(angle) * tangent + radius * std::sin(angle) * bitangent +
           std::sqrt(std::max(0.0, 1.0 - u1)) * normal;
}

// A point uniformly distributed over the triangle (a, b, c).
inline glm::dvec3 pointOnTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double u1,
                                  double u2) {
    const double root = std::sqrt(u1);
    return (1.0 - root) * a + root * (1.0 - u2) * b + root * u2 * c;
}

// The mean of Monte Carlo samples and the variance of that mean (from the spread of their luminance),
// for the bake's estimate of a texel and the reference's of a point.
class SampleMean {
public:
    void add(const glm::dvec3& value) {
        sum_ += value;
        const double y = luminance(value);
        sumLuminance_ += y;
        sumSquares_ += y * y;
        ++count_;
    }
    glm::dvec3 mean() const { return count_ > 0 ? sum_ / static_cast<double>(count_) : glm::dvec3(0.0); }
    // The sample variance over the count; 0 for fewer than two samples.
    double varianceOfMean() const {
        if (count_ < 2) return 0.0;
        const double n = static_cast<double>(count_), meanLuminance = sumLuminance_ / n;
        return std::max(0.0, (sumSquares_ - n * meanLuminance * meanLuminance) / (n - 1.0)) / n;
    }

private:
    glm::dvec3 sum_{0.0};
    double sumLuminance_ = 0.0, sumSquares_ = 0.0;
    std::uint64_t count_ = 0;
};

} // namespace texgraph::lightmap
