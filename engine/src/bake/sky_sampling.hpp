// Importance sampling of the sky: directions drawn in proportion to the sky's luminance (tabulated on a
// latitude-longitude grid about +y), so that a small bright sun is found by a few samples instead of
// by the rare cosine-sampled path that happens to hit it.
#pragma once

#include "texgraph/lightmap_lights.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace texgraph::lightmap {

class SkySampler {
public:
    // Tabulates `sky` (radiance × intensity) on `width` x `height` cells; an empty sky samples nothing.
    explicit SkySampler(const SkyLight& sky, int width = 512, int height = 256);

    bool empty() const { return total_ <= 0.0; }
    struct Sample {
        glm::dvec3 direction{0.0, 1.0, 0.0};
        double density = 0.0; // per steradian
    };
    Sample sample(double u1, double u2, double u3, double u4) const;
    // The density at which sample() draws `direction` (unit length).
    double density(const glm::dvec3& direction) const;

private:
    int width_, height_;
    std::vector<double> rowCdf_;  // per row, cumulative over rows, ending at 1
    std::vector<double> cellCdf_; // per row, cumulative over the row's cells, each row ending at 1
    std::vector<double> cellChance_;
    double total_ = 0.0;
};

} // namespace texgraph::lightmap
