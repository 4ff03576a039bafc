// The README's program: a checkered, lit sphere rendered to sphere.png with the installed texgraph.
#include <texgraph/gpu/all.hpp>

int main() {
    texgraph::Engine engine; // lavapipe, headless; TEXGRAPH_VALIDATION=1 turns validation on
    const auto& context = engine.context();
    const auto texture = texgraph::Texture::create2D(
        context, texgraph::makeChecker(256, 8, {1, 1, 1, 1}, {0, 0, 0.5f, 1}), {});
    const texgraph::GpuMesh sphere(context, texgraph::makeUvSphere(1.0f, 64, 32));
    const texgraph::RenderTarget target(context, {.width = 512, .height = 512});
    const texgraph::TexturedDraw draw{
        .mesh = &sphere, .texture = &texture, .uvScale = {4, 2}, .specular = 0.4f};
    engine.texturedRenderer().render(target, {}, std::span(&draw, 1));
    texgraph::writeImage("sphere.png", texgraph::readback(context, target));
}
