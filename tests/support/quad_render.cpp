#include "quad_render.hpp"

#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/gpu/textured_renderer.hpp"
#include "texgraph/mesh.hpp"

namespace texgraph::testing {

Image renderTexturedQuad(Engine& engine, const Texture& texture, const SamplerDesc& sampler,
                         const QuadRender& quad) {
    const Context& context = engine.context();
    const GpuMesh plane(context, makePlane(1.0f, quad.uvMin, quad.uvMax));
    TexturedRenderer renderer = engine.texturedRenderer();
    const RenderTarget target(
        context, {.width = quad.size, .height = quad.size, .format = quad.format, .depth = false});
    const TexturedDraw draw{.mesh = &plane, .texture = &texture, .sampler = sampler, .lit = false};
    const TexturedScene scene{.camera = Camera::orthographicOverSquare()};
    renderer.render(target, scene, std::span(&draw, 1));
    return readback(context, target);
}

Image renderTechniqueQuad(Engine& engine, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const QuadView& quad) {
    const Context& context = engine.context();
    const Plan plan =
        compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
    const GpuMesh plane(context, makePlane(1.0f, quad.uvMin, quad.uvMax));
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(context,
                              {.width = quad.size, .height = quad.size, .format = TargetFormat::Rgba32F});
    const TechniqueDraw draw{.mesh = &plane};
    renderer.render(plan, technique, std::span(&draw, 1),
                    {.camera = Camera::orthographicOverSquare(), .clearColor = {0, 0, 0, 1}}, target);
    return readback(context, target);
}

} // namespace texgraph::testing
