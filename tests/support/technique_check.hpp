// Renders a technique in every form and intermediate precision and compares each image with the
// double-precision reference, and the forms with each other: on the reference quad, every pixel; on a mesh
// seen by a camera, the pixels the mesh reference marks reliable.
#pragma once

#include "mesh_render.hpp"
#include "quad_render.hpp"

#include <cstddef>
#include <string>

namespace texgraph::testing {

struct FormBounds {
    double fused = 0.05;       // MULTITEXTURE vs the reference, in 1/255 (float shader arithmetic only)
    double multipass32 = 0.05; // MULTIPASS through RGBA32F
    double multipass16 = 0.6;  // through RGBA16F: half-float storage of every stage
    // Through RGBA8, against the reference quantized per stage: a value exactly half-way between two 8-bit
    // steps may round either way on the device, and a later stage carries that step on, so one step per
    // stored stage after the first (at least 1).
    double multipass8 = -1;
    double fraction = 0.0; // pixels allowed above the bound (texel-edge pixels of nonlinear texgen)
    double hardFail = -1;  // < 0: the bound itself
};

// Every form against the reference and MULTITEXTURE against MULTIPASS at each precision (RGBA16F/32F at most
// 1/255 apart; RGBA8 at most the quantization the reference predicts).
void expectFormsMatchReference(Engine& engine, const std::string& name, const Technique& technique,
                               const QuadView& quad, const FormBounds& bounds = {});

// The same on `mesh` seen through `view`, over the reference's reliable pixels (covered or not, so the
// background is checked too); `bounds.fraction` is of the pixels compared. Prints the figures of every
// comparison and writes <test-output>/mesh-reference/<name>.png (the MULTITEXTURE render, the reference and
// the mask: white compared and covered, grey compared background, red skipped). So that a view that misses
// the mesh, or a flat image, cannot pass, the reference must have at least `minimumCovered` reliable covered
// pixels, and they must not all show one colour.
void expectFormsMatchReference(Engine& engine, const std::string& name, const Technique& technique,
                               const MeshData& mesh, const MeshView& view, const FormBounds& bounds,
                               std::size_t minimumCovered, const MeshImageLighting* lighting = nullptr);

// Two stages for the base-format tests: stage 0 modulates the material colour by a translucent checker, so
// PREVIOUS differs from pixel to pixel; stage 1 applies `mode` (nearest, constant (0.3, 0.6, 0.9, 0.5)) to a
// checker of `format` whose channels all differ.
Technique baseFormatTechnique(EnvMode mode, BaseFormat format);

// A procedural checker texture source with two colours, linear, nearest-sampled, without mips.
TextureSource checkerSource(int size, int cells, glm::vec4 a, glm::vec4 b,
                            BaseFormat format = BaseFormat::Rgba);

// One stage that passes the primary colour through (COMBINE REPLACE of PRIMARY_COLOR), for techniques whose
// subject is the primary colour itself (lighting, SURFACE_NORMAL).
Stage primaryColorStage();

} // namespace texgraph::testing
