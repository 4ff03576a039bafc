// Pre-lighting (the lecture's "apply the light map to the texture maps as a pre-process"): a light-mapped
// technique's colour x light map baked into one texture over the light-map coordinates (UV1), so that the
// surface then needs a single stage (gpu/prelight_render.hpp renders it). The lecture asks when this is less
// appealing; checkPrelighting answers for a given scene: when the colour texture is tiled (its detail
// repeats, but a pre-lit texture must be unique over UV1, so keeping the detail needs a far larger texture)
// or shared between surfaces (each surface needs its own pre-lit copy).
#pragma once

#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/technique.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace texgraph {

struct PrelightCheck {
    enum class Verdict { Appealing, LessAppealing, Refused } verdict = Verdict::Appealing;
    glm::dvec2 colorRepeats{1.0}; // how many times the colour texture repeats over the surfaces, per axis
    int surfacesSharingColor = 1; // surfaces that sample the same colour texture
    std::uint32_t sizeToKeepDetail = 0; // the pre-lit texture's side that keeps the colour's texel density
    std::string reason;                 // why, in words; empty when appealing
};

// `technique` must be a light-mapped chain as the lecture's first form: stage 0 the colour texture on UV0,
// stage 1 the light map on UV1, MODULATE; primary MATERIAL or VERTEX_COLOR (lighting and texgen depend on
// the surface, not on UV1). `surfaces` are the meshes that use the technique's colour texture, each with
// its own UV1 light-map layout. Refused: not that shape, or the size that keeps the colour's detail exceeds
// `maxDimension`.
PrelightCheck checkPrelighting(const Technique& technique, std::span<const MeshData* const> surfaces,
                               std::uint32_t maxDimension);

// The single-stage technique that shows a pre-lit texture (stored at `file`, linear) on UV1.
Technique prelitTechnique(const Technique& lightMapped, const std::filesystem::path& file);

} // namespace texgraph
