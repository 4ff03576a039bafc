#include "quad_render.hpp"

#include "texgraph/mesh.hpp"
#include "texgraph/sampler_cache.hpp"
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

glm::dvec2 quadPixelUv(const QuadRender& quad, int x, int y) {
    const glm::dvec2 t{(x + 0.5) / quad.size, (y + 0.5) / quad.size};
    return glm::dvec2(quad.uvMin) + t * (glm::dvec2(quad.uvMax) - glm::dvec2(quad.uvMin));
}

} // namespace texgraph::testing
