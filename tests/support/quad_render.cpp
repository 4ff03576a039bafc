#include "quad_render.hpp"

#include "texgraph/mesh.hpp"
#include "texgraph/sampler_cache.hpp"
#include "texgraph/technique_renderer.hpp"
#include "texgraph/textured_renderer.hpp"

namespace texgraph::testing {

Image renderTexturedQuad(const Context& context, ShaderCompiler& shaders, const Texture& texture,
                         const SamplerDesc& sampler, const QuadRender& quad) {
    const GpuMesh plane(context, makePlane(1.0f, quad.uvMin, quad.uvMax));
    SamplerCache samplers(context);
    TexturedRenderer renderer(context, shaders, samplers);
    const RenderTarget target(
        context, {.width = quad.size, .height = quad.size, .format = quad.format, .depth = false});
    const TexturedDraw draw{.mesh = &plane, .texture = &texture, .sampler = sampler, .lit = false};
    const TexturedScene scene{.camera = Camera::orthographicOverSquare()};
    renderer.render(target, scene, std::span(&draw, 1));
    return readback(context, target);
}

Image renderTechniqueQuad(const Context& context, ShaderCompiler& shaders, const Technique& technique,
                          Form form, IntermediatePrecision intermediate, const QuadView& quad) {
    const Plan plan =
        compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
    const GpuMesh plane(context, makePlane(1.0f, quad.uvMin, quad.uvMax));
    SamplerCache samplers(context);
    TechniqueRenderer renderer(context, shaders, samplers);
    const RenderTarget target(context,
                              {.width = quad.size, .height = quad.size, .format = TargetFormat::Rgba32F});
    const TechniqueDraw draw{.mesh = &plane};
    renderer.render(plan, technique, std::span(&draw, 1),
                    {.camera = Camera::orthographicOverSquare(), .clearColor = {0, 0, 0, 1}}, target);
    return readback(context, target);
}

} // namespace texgraph::testing
