// Trees on quads, for alpha mapping (the lecture's "what if we only want the interesting part of it? Say, a
// tree"): the tree technique in each way of using its alpha, a row of overlapping trees at different depths,
// rendered in a given draw order, and the difference of two renders. Shared by texgraph-alphatest and the
// demo's tile.
#pragma once

#include "program.hpp"
#include "texgraph/camera.hpp"
#include "texgraph/image.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/technique.hpp"

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace texgraph::program {

// How the tree's alpha is used: discarded by the alpha test (GREATER 0.5), blended over what is behind
// (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), or turned into a share of a 4x MSAA pixel's samples.
// Sharpened: alpha-to-coverage of the alpha test's edge (AlphaTest::sharpenCoverage), an antialiased test.
enum class AlphaUse { Test, Blend, Coverage, Sharpened };
std::optional<AlphaUse> alphaUseFromName(std::string_view name); // "test", "blend", "coverage", "sharpened"

inline constexpr float kTreeCutoff = 0.5f;

// The FOLIAGE texture the trees use (128 x 128, leaves and trunk), with the mip alpha asked.
TextureSource treeTexture(MipAlpha mips);

// One stage: the tree texture, REPLACE, trilinear; alpha used as `use` says. Depth test and writes on in
// every use, so the uses differ only in what happens to alpha.
Technique treeTechnique(AlphaUse use, MipAlpha mips);

// Eight trees, upright quads facing the camera, from 4 to 30 units away, overlapping on screen.
struct Forest {
    Camera camera;
    std::vector<glm::mat4> models;
};
Forest makeForest();

// The forest drawn in `order` (indices into forest.models) into a width x height sRGB image: 4x MSAA with
// resolve for AlphaUse::Coverage and Sharpened, single-sample otherwise.
Image renderForest(Engine& engine, const Technique& technique, AlphaUse use, const Forest& forest,
                   const std::vector<std::size_t>& order, Form form, IntermediatePrecision intermediate,
                   std::uint32_t width, std::uint32_t height);

// How two 8-bit images differ: the largest channel difference in 1/255 and the pixels that differ at all.
struct ImageDifference {
    int largest255 = 0;
    std::size_t pixels = 0;
    Image scaled; // |a - b| x `gain`, opaque
};
ImageDifference differenceOf(const Image& a, const Image& b, float gain);

} // namespace texgraph::program
