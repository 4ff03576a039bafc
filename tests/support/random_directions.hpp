// Unit directions spread evenly over the sphere (normalized Gaussian triples), reproducible by seed: what
// the environment-map tests sample every representation with.
#pragma once

#include <glm/glm.hpp>
#include <random>
#include <vector>

namespace texgraph::testing {

inline std::vector<glm::dvec3> randomUnitDirections(int count, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    std::vector<glm::dvec3> result;
    while (static_cast<int>(result.size()) < count) {
        const glm::dvec3 d(normal(random), normal(random), normal(random));
        if (glm::length(d) > 1e-3) result.push_back(glm::normalize(d));
    }
    return result;
}

} // namespace texgraph::testing
