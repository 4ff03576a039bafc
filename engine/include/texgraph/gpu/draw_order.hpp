// The order objects are drawn in, for the lecture's "but what about the order?". The alpha test and
// alpha-to-coverage keep or drop whole fragments (or samples) and leave the rest to the depth test, so every
// order gives the same image; blending combines each fragment with what the target already holds, so it is
// right only back to front. These helpers make both orders and draw in either.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace texgraph {

// Indices of `draws` from the farthest to the nearest, by the view-space depth of each draw's model origin
// (the centre of a quad, a tree's billboard); ties keep their given order.
std::vector<std::size_t> backToFrontOrder(std::span<const TechniqueDraw> draws, const Camera& camera);

// A permutation of 0 .. count - 1, the same for a given seed on every platform (std::shuffle is not).
std::vector<std::size_t> shuffledOrder(std::size_t count, std::uint32_t seed);

// Renders each draw on its own, in `order`, over what the earlier ones left; the first clears the output when
// frame.clearOutput asks. One render per draw, so that every form composites whole objects: the multi-pass
// form's intermediates hold one surface per pixel, so overlapping draws in one render would keep only the
// nearest surface's colour, transparent texels included, and the alpha test would cut the objects behind.
void renderInOrder(TechniqueRenderer& renderer, const Plan& plan, const Technique& technique,
                   std::span<const TechniqueDraw> draws, std::span<const std::size_t> order,
                   const TechniqueFrame& frame, const RenderTarget& output,
                   const std::filesystem::path& baseDir = {});

} // namespace texgraph
