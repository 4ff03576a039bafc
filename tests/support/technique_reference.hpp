// The CPU reference image of a technique on the quad of quad_render.hpp (orthographic, uv0 mapped linearly),
// from the double-precision reference: sampling with the LOD the quad's footprint gives, sRGB decoding, the
// base format, the texture matrix, the combine chain (extra passes evaluated at the same fragment) and the
// alpha test (a discarded pixel keeps the clear colour).
#pragma once

#include <filesystem>
#include <optional>

#include "quad_render.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

namespace texgraph::testing {

struct ReferenceOptions {
    std::optional<int> quantizeBits;          // 8: every stage stored in RGBA8, as the multi-pass RGBA8 form does
    glm::dvec4 clearColor{0.0, 0.0, 0.0, 1.0};
    std::filesystem::path baseDir;
};

Image referenceTechniqueQuad(const Technique& technique, const QuadRender& quad, const ReferenceOptions& options = {});

// Renders the technique on the same quad on the GPU in `form` (RGBA32F output, so nothing is quantized there).
Image renderTechniqueQuad(const Context& context, ShaderCompiler& shaders, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const QuadRender& quad);

} // namespace texgraph::testing
