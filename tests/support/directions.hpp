// Directions for the environment-map tests: unit directions spread evenly over the sphere, and the angle
// between two directions.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <random>
#include <vector>

namespace texgraph::testing {

// Normalized Gaussian triples, reproducible by seed: what the tests sample every representation with.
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

// atan2 of the cross and dot products: accurate for tiny angles, where acos is not.
inline double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

} // namespace texgraph::testing
