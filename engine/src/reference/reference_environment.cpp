#include "texgraph/reference_environment.hpp"

#include <algorithm>
#include <cmath>

namespace texgraph {

// The exact radiance at each pixel: the reflected direction at the nearest fragment, from the mesh and view.
MirrorError compareMirrorWithExact(const Image& rendered, const MeshData& mesh, const MeshView& view,
                                   const Radiance& radiance,
                                   const std::function<bool(const glm::dvec3&)>& only) {
    const RasterCoverage coverage = rasterizeReference(mesh, view);
    const glm::dmat4 model(view.model);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(model)));
    double sumSquares = 0.0, max = 0.0;
    glm::dvec3 sum(0.0), sumOfSquares(0.0);
    std::size_t compared = 0;
    for (int y = 0; y < rendered.height; ++y)
        for (int x = 0; x < rendered.width; ++x) {
            const auto fragments = coverage.at(x, y);
            if (fragments.empty() || !coverage.isReliable(x, y)) continue;
            const RasterFragment* nearest = &fragments.front();
            for (const auto& fragment : fragments)
                if (fragment.depth < nearest->depth) nearest = &fragment;
            glm::dvec3 position(0.0), normal(0.0);
            for (int corner = 0; corner < 3; ++corner) {
                const Vertex& v =
                    mesh.vertices[mesh.indices[3 * nearest->triangle + static_cast<std::uint32_t>(corner)]];
                position += nearest->barycentric[corner] *
                            glm::dvec3(model * glm::dvec4(glm::dvec3(v.position), 1.0));
                normal += nearest->barycentric[corner] * (normalMatrix * glm::dvec3(v.normal));
            }
            normal = glm::normalize(normal);
            const glm::dvec3 towardsEye = glm::normalize(glm::dvec3(view.camera.eye) - position);
            const glm::dvec3 reflected = 2.0 * glm::dot(normal, towardsEye) * normal - towardsEye;
            if (only && !only(reflected)) continue;
            const glm::dvec3 expected = radiance(reflected);
            const glm::dvec3 got(rendered.at(x, y, 0), rendered.at(x, y, 1), rendered.at(x, y, 2));
            const glm::dvec3 error = (got - expected) * 255.0;
            sumSquares += glm::dot(error, error) / 3.0;
            max = std::max({max, std::abs(error.x), std::abs(error.y), std::abs(error.z)});
            sum += expected;
            sumOfSquares += expected * expected;
            ++compared;
        }
    MirrorError result{.compared = compared};
    if (compared == 0) return result;
    const double n = static_cast<double>(compared);
    result.rms = std::sqrt(sumSquares / n);
    result.max = max;
    const glm::dvec3 mean = sum / n, variance = sumOfSquares / n - mean * mean;
    result.spread = std::sqrt((variance.x + variance.y + variance.z) / 3.0) * 255.0;
    return result;
}

} // namespace texgraph
