// Renders textures and techniques on the quad of texgraph/reference_quad.hpp on the GPU, so that render tests
// compare with the CPU reference at known texture coordinates.
#pragma once

#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/engine.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/texture.hpp"
#include "texgraph/image.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/reference_quad.hpp"
#include "texgraph/sampler_desc.hpp"
#include "texgraph/shader_compiler.hpp"
#include "texgraph/technique.hpp"

namespace texgraph::testing {

// The quad of a textured render and the target format it is read back in.
struct QuadRender {
    glm::vec2 uvMin{0.0f};
    glm::vec2 uvMax{1.0f};
    std::uint32_t size = 64;
    TargetFormat format = TargetFormat::Rgba8Unorm;
    operator QuadView() const { return {uvMin, uvMax, size}; }
};

Image renderTexturedQuad(Engine& engine, const Texture& texture, const SamplerDesc& sampler,
                         const QuadRender& quad);

// The technique on the quad in `form` (RGBA32F output, so nothing is quantized there).
Image renderTechniqueQuad(Engine& engine, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const QuadView& quad);

} // namespace texgraph::testing
