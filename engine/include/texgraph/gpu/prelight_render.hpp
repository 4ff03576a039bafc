// Pre-lighting's bake on the device: the pre-lit texture checkPrelighting (prelight.hpp) approves.
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/prelight.hpp"
#include "texgraph/technique.hpp"

#include <cstdint>

namespace texgraph {

class Context;
class Engine;
class TechniqueRenderer;

// The pre-lit texture of one surface, `size` x `size` over UV1, rendered on the device: the surface drawn
// at its UV1 coordinates with the technique's two stages, then every texel outside the surface's UV1
// triangles filled from its nearest covered neighbours (dilation), so bilinear filtering at chart edges
// does not bleed the clear colour. Linear values (an RGBA32F target). Throws texgraph::Error when
// checkPrelighting refuses the technique.
Image renderPrelitTexture(Engine& engine, const Technique& technique, const MeshData& surface,
                          std::uint32_t size);

// The same bake for any chain whose colour depends only on the surface's texture coordinates and vertex
// colours (no lighting, no texgen; a glTF material's base colour x light map), `width` x `height` over the
// UV set `lightMapSet` (0 or 1), drawn by `renderer` (so it reads the images supplied to it). Not checked:
// the caller knows its chain is of that kind.
Image renderPrelitTexture(const Context& context, TechniqueRenderer& renderer, const Technique& technique,
                          const MeshData& surface, std::uint32_t width, std::uint32_t height,
                          int lightMapSet);

} // namespace texgraph
