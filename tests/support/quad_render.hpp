// Renders one texture on a quad that exactly fills a square target through an orthographic camera, so that
// pixel (x, y) shows texture coordinate uvMin + (x + 0.5, y + 0.5) / size * (uvMax - uvMin). Render tests
// use it to compare GPU sampling with the CPU reference at known coordinates.
#pragma once

#include "texgraph/context.hpp"
#include "texgraph/image.hpp"
#include "texgraph/render_target.hpp"
#include "texgraph/sampler_desc.hpp"
#include "texgraph/shader_compiler.hpp"
#include "texgraph/texture.hpp"

#include <glm/glm.hpp>

namespace texgraph::testing {

struct QuadRender {
    glm::vec2 uvMin{0.0f};
    glm::vec2 uvMax{1.0f};
    std::uint32_t size = 64;
    TargetFormat format = TargetFormat::Rgba8Unorm;
};

Image renderTexturedQuad(const Context& context, ShaderCompiler& shaders, const Texture& texture,
                         const SamplerDesc& sampler, const QuadRender& quad);

// The texture coordinate at the centre of pixel (x, y) of such a render.
glm::dvec2 quadPixelUv(const QuadRender& quad, int x, int y);

} // namespace texgraph::testing
