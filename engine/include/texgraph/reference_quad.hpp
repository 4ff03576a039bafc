// The CPU reference image of a technique on a square quad that exactly fills a square target through
// Camera::orthographicOverSquare(), with uv0 running linearly from uvMin (top-left) to uvMax (bottom-right):
// pixel (x, y) shows uv = uvMin + (x + 0.5, y + 0.5) / size * (uvMax - uvMin). Everything in double
// precision: sampling with the LOD the quad's footprint gives, sRGB decoding, the base format, the texture
// matrix, the combine chain (extra passes evaluated at the same fragment) and the alpha test (a discarded
// pixel keeps the clear colour). Tests and benchmarks measure GPU renders against it.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/image.hpp"
#include "texgraph/technique.hpp"

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>

namespace texgraph {

struct QuadView {
    glm::vec2 uvMin{0.0f};
    glm::vec2 uvMax{1.0f};
    std::uint32_t size = 64;
};

// The texture coordinate at the centre of pixel (x, y).
glm::dvec2 quadPixelUv(const QuadView& quad, int x, int y);

struct ReferenceOptions {
    std::optional<int> quantizeBits; // 8: every stage stored in RGBA8, as the multi-pass RGBA8 form does
    glm::dvec4 clearColor{0.0, 0.0, 0.0, 1.0};
    std::filesystem::path baseDir; // for file textures
    DirectionalLight light;        // for lit primary colours (the renderer's default frame light)
};

// Linear RGBA32F values, as an RGBA32F target would hold them.
Image referenceTechniqueQuad(const Technique& technique, const QuadView& quad,
                             const ReferenceOptions& options = {});

} // namespace texgraph
