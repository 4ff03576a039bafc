#include "texgraph/reference_mesh.hpp"

#include "reference/reference_fragment.hpp"
#include "reference/reference_technique.hpp"

#include <algorithm>

namespace texgraph {

std::size_t MeshReference::coveredCount() const {
    return static_cast<std::size_t>(std::count(covered.begin(), covered.end(), std::uint8_t{1}));
}

std::size_t MeshReference::unreliableCount() const {
    return static_cast<std::size_t>(std::count(reliable.begin(), reliable.end(), std::uint8_t{0}));
}

std::size_t MeshReference::reliableCoveredCount() const {
    std::size_t count = 0;
    for (std::size_t i = 0; i < covered.size(); ++i)
        count += covered[i] && reliable[i];
    return count;
}

MeshReference referenceTechniqueMesh(const Technique& technique, const MeshData& mesh, const MeshView& view,
                                     const ReferenceOptions& options) {
    const RasterCoverage coverage = rasterizeReference(mesh, view, technique.cull);
    const glm::dmat4 model(view.model), viewMatrix(view.camera.view());
    std::vector<ShadedVertex> vertices;
    vertices.reserve(mesh.vertices.size());
    for (const auto& vertex : mesh.vertices)
        vertices.push_back(shadeVertex(vertex, model, viewMatrix));
    ReferenceFragmentShader shader(technique, {.quantizeBits = options.quantizeBits,
                                               .light = techniqueLight(technique, options.light),
                                               .eye = glm::dvec3(view.camera.eye),
                                               .baseDir = options.baseDir,
                                               .cubeStorage = options.cubeStorage,
                                               .imageLighting = options.imageLighting});

    const int width = static_cast<int>(view.width), height = static_cast<int>(view.height);
    MeshReference result;
    result.image = Image(width, height, 4, ColorSpace::Linear, Precision::F32);
    result.reliable = coverage.reliable;
    result.covered.assign(coverage.reliable.size(), 0);
    const auto& depthTest = technique.depth;
    auto siteOf = [&](const RasterFragment& fragment) {
        const auto* indices = &mesh.indices[3 * static_cast<std::size_t>(fragment.triangle)];
        return FragmentSite{.vertices = {&vertices[indices[0]], &vertices[indices[1]], &vertices[indices[2]]},
                            .centre = fragment.barycentric,
                            .right = fragment.barycentricRight,
                            .below = fragment.barycentricBelow,
                            .frontFacing = fragment.frontFacing};
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec4 color = options.clearColor;
            double storedDepth = 1.0; // the depth attachment's clear value
            const auto fragments = coverage.at(x, y);
            result.covered[static_cast<std::size_t>(y) * view.width + static_cast<std::size_t>(x)] =
                fragments.empty() ? 0 : 1;
            // Fragments meet the target in draw order, as the device's primitive order guarantees.
            for (const auto& fragment : fragments) {
                if (depthTest.test && !referenceCompare(depthTest.function, fragment.depth, storedDepth))
                    continue;
                const glm::dvec4 source = shader.shade(siteOf(fragment));
                // A discarded fragment writes neither colour nor depth: what lies behind it may show.
                if (!referenceAlphaTest(technique.alphaTest, source.a)) continue;
                color =
                    technique.blending.enable ? referenceBlend(technique.blending, source, color) : source;
                // A disabled depth test also disables depth writes (Vulkan, as GL).
                if (depthTest.test && depthTest.write) storedDepth = fragment.depth;
            }
            // FRAMEBUFFER passes, in order, each over every fragment again: those at the stored depth (EQUAL)
            // pass, are alpha tested and blended over the pixel by the pass's factors, clamped to [0, 1] as a
            // fixed-point framebuffer stores them (a float target would not clamp: see ExtraPass).
            for (const ExtraPass& pass : technique.passes) {
                if (pass.target != PassTarget::Framebuffer) continue;
                for (const auto& fragment : fragments) {
                    if (fragment.depth != storedDepth) continue;
                    const glm::dvec4 source = shader.shadePass(pass, siteOf(fragment));
                    if (!referenceAlphaTest(pass.alphaTest, source.a)) continue;
                    const glm::dvec4 blended =
                        pass.blending.enable ? referenceBlend(pass.blending, source, color) : source;
                    color =
                        technique.valueRange == ValueRange::Unbounded
                            ? glm::dvec4(glm::max(glm::dvec3(blended), 0.0), std::clamp(blended.a, 0.0, 1.0))
                            : glm::clamp(blended, 0.0, 1.0);
                }
            }
            for (int c = 0; c < 4; ++c)
                result.image.at(x, y, c) = static_cast<float>(color[c]);
        }
    return result;
}

} // namespace texgraph
