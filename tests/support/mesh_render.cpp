#include "mesh_render.hpp"

#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace texgraph::testing {

Image renderTechniqueMesh(Engine& engine, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const MeshData& mesh, const glm::mat4& model,
                          const Camera& camera, std::uint32_t width, std::uint32_t height,
                          const MeshImageLighting* lighting) {
    const Context& context = engine.context();
    const Plan plan =
        compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
    const GpuMesh gpuMesh(context, mesh);
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(
        context, {.width = width, .height = height, .format = TargetFormat::Rgba32F, .depth = true});
    const TechniqueDraw draw{.mesh = &gpuMesh, .model = model};
    TechniqueFrame frame{.camera = camera, .clearColor = {0, 0, 0, 1}};
    if (lighting)
        frame.imageLighting =
            FrameImageLighting{.lighting = lighting->device,
                               .environmentFromWorld = glm::mat3(lighting->reference.environmentFromWorld),
                               .exposure = static_cast<float>(lighting->reference.exposure)};
    renderer.render(plan, technique, std::span(&draw, 1), frame, target);
    return readback(context, target);
}

Image renderTechniqueMesh(Engine& engine, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const MeshData& mesh, const MeshView& view,
                          const MeshImageLighting* lighting) {
    return renderTechniqueMesh(engine, technique, form, intermediate, mesh, view.model, view.camera,
                               view.width, view.height, lighting);
}

MeshView turnedSphereView(std::uint32_t size, float turnDegrees) {
    glm::mat4 model = glm::translate(glm::mat4(1.0f), {0.1f, 0.0f, 0.0f});
    model = glm::rotate(model, glm::radians(turnDegrees), {0.0f, 0.0f, 1.0f});
    model = glm::scale(model, {1.0f, 1.0f, 0.85f});
    return {.model = model,
            .camera = {.eye = {0.5f, -3.6f, 1.6f}, .target = {0.0f, 0.0f, 0.0f}, .fovYDegrees = 45.0f},
            .width = size,
            .height = size};
}

Image referenceSheet(const Image& render, const MeshReference& reference) {
    const int width = reference.image.width, height = reference.image.height, gap = 2;
    Image sheet(3 * width + 2 * gap, height, 4, ColorSpace::Srgb, Precision::U8);
    std::fill(sheet.pixels.begin(), sheet.pixels.end(), 1.0f);
    auto encode = [](float linear) { return linearToSrgb(std::clamp(linear, 0.0f, 1.0f)); };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c) {
                if (x < render.width && y < render.height && c < render.channels)
                    sheet.at(x, y, c) = encode(render.at(x, y, c));
                sheet.at(width + gap + x, y, c) = encode(reference.image.at(x, y, c));
            }
            const glm::vec3 mask = !reference.isReliable(x, y) ? glm::vec3(1.0f, 0.0f, 0.0f)
                                   : reference.isCovered(x, y) ? glm::vec3(1.0f)
                                                               : glm::vec3(0.35f);
            for (int c = 0; c < 3; ++c)
                sheet.at(2 * (width + gap) + x, y, c) = mask[c];
        }
    return sheet;
}

} // namespace texgraph::testing
