#include "texgraph/gpu/prelight_render.hpp"

#include "texgraph/error.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/engine.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/plan.hpp"

#include <cstdint>
#include <vector>

namespace texgraph {
namespace {

// Texels no triangle covered take the average of their covered 8-neighbours, ring after ring, so a chart's
// colour extends past its edge.
void dilate(Image& image, std::vector<std::uint8_t>& covered, int rings) {
    for (int ring = 0; ring < rings; ++ring) {
        std::vector<std::uint8_t> next = covered;
        Image source = image;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const auto index = static_cast<std::size_t>(y * image.width + x);
                if (covered[index]) continue;
                glm::dvec4 sum(0.0);
                int count = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= image.width || ny >= image.height) continue;
                        if (!covered[static_cast<std::size_t>(ny * image.width + nx)]) continue;
                        for (int c = 0; c < 4; ++c)
                            sum[c] += source.at(nx, ny, c);
                        ++count;
                    }
                if (count == 0) continue;
                for (int c = 0; c < 4; ++c)
                    image.at(x, y, c) = static_cast<float>(sum[c] / count);
                next[index] = 1;
            }
        covered = std::move(next);
    }
}

} // namespace

Image renderPrelitTexture(const Context& context, TechniqueRenderer& renderer, const Technique& technique,
                          const MeshData& surface, std::uint32_t width, std::uint32_t height,
                          int lightMapSet) {
    // The surface laid out flat at its light-map UVs: x = 2u - 1, y = 1 - 2v under the orthographic square
    // camera puts texel (u, v) of the light map at pixel (u, v) of the target, row 0 at v = 0.
    MeshData flat = surface;
    for (auto& vertex : flat.vertices) {
        const glm::vec2 uv = lightMapSet == 0 ? vertex.uv0 : vertex.uv1;
        vertex.position = {2.0f * uv.x - 1.0f, 1.0f - 2.0f * uv.y, 0.0f};
        vertex.normal = {0.0f, 0.0f, 1.0f};
    }
    // Either winding: a chart may be mirrored in UV1.
    const std::size_t triangles = flat.indices.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t)
        flat.indices.insert(flat.indices.end(),
                            {flat.indices[3 * t], flat.indices[3 * t + 2], flat.indices[3 * t + 1]});
    const GpuMesh mesh(context, flat);
    // Drawn as it is, whatever faces, tests and blending the chain's technique would draw the surface with.
    Technique flatTechnique = technique;
    flatTechnique.cull = CullMode::None;
    flatTechnique.alphaTest = {};
    flatTechnique.blending = {};
    flatTechnique.depth = {};
    const RenderTarget target(context, {.width = width, .height = height, .format = TargetFormat::Rgba32F});
    const Plan plan = compile(flatTechnique, {.form = Form::MultiTexture}, context.capabilities());
    const TechniqueDraw draw{.mesh = &mesh};
    renderer.render(plan, flatTechnique, std::span(&draw, 1),
                    {.camera = Camera::orthographicOverSquare(), .clearColor = {0.0f, 0.0f, 0.0f, 0.0f}},
                    target);
    Image image = readback(context, target);
    // Alpha 0 marks texels no triangle covered (the clear); the technique's own alpha is 1 here.
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(image.width) * image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            covered[static_cast<std::size_t>(y * image.width + x)] = image.at(x, y, 3) > 0.0f ? 1 : 0;
    dilate(image, covered, 4);
    return image;
}

Image renderPrelitTexture(Engine& engine, const Technique& technique, const MeshData& surface,
                          std::uint32_t size) {
    const Context& context = engine.context();
    const MeshData* surfaces[] = {&surface};
    const PrelightCheck check =
        checkPrelighting(technique, surfaces, context.capabilities().maxImageDimension2D);
    if (check.verdict == PrelightCheck::Verdict::Refused)
        throw Error("pre-lighting \"" + technique.name + "\" refused: " + check.reason);
    TechniqueRenderer renderer = engine.techniqueRenderer();
    return renderPrelitTexture(context, renderer, technique, surface, size, size, 1);
}

} // namespace texgraph
