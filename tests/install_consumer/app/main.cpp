// The README's ten-line program: a checkered, lit sphere rendered to sphere.png with the installed texgraph.
#include <texgraph/texgraph.hpp>

int main() {
    texgraph::Context context;        // lavapipe, headless; TEXGRAPH_VALIDATION=1 turns validation on
    texgraph::ShaderCompiler shaders; // the installed shaders, with the on-disk SPIR-V cache
    texgraph::SamplerCache samplers(context);
    const auto texture = texgraph::Texture::create2D(
        context, texgraph::makeChecker(256, 8, {1, 1, 1, 1}, {0, 0, 0.5f, 1}), {});
    const texgraph::GpuMesh sphere(context, texgraph::makeUvSphere(1.0f, 64, 32));
    const texgraph::RenderTarget target(context, {.width = 512, .height = 512});
    const texgraph::TexturedDraw draw{
        .mesh = &sphere, .texture = &texture, .uvScale = {4, 2}, .specular = 0.4f};
    texgraph::TexturedRenderer(context, shaders, samplers).render(target, {}, std::span(&draw, 1));
    texgraph::writeImage("sphere.png", texgraph::readback(context, target));
}
