// Renders techniques on meshes of known geometry on the GPU, so that render tests compare every pixel with
// the CPU mesh reference (texgraph/reference_mesh.hpp) drawn with the same model matrix and camera.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/gpu/context.hpp"
#include "texgraph/gpu/engine.hpp"
#include "texgraph/gpu/image_lighting.hpp"
#include "texgraph/image.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/reference_mesh.hpp"
#include "texgraph/shader_compiler.hpp"
#include "texgraph/technique.hpp"

#include <cstdint>
#include <glm/glm.hpp>

namespace texgraph::testing {

// Image lighting for techniques with METALLIC_ROUGHNESS stages: its device copy, for the render, and what the
// reference samples (the same prefiltered environment and albedo table).
struct MeshImageLighting {
    const GpuImageLighting* device = nullptr;
    ReferenceImageLighting reference;
};

// The technique on `mesh` in `form` into an RGBA32F target with depth (so nothing is quantized there),
// cleared to opaque black as the reference's default clear colour.
Image renderTechniqueMesh(Engine& engine, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const MeshData& mesh, const glm::mat4& model,
                          const Camera& camera, std::uint32_t width, std::uint32_t height,
                          const MeshImageLighting* lighting = nullptr);

// The same, with the model matrix, camera and size of a reference's view.
Image renderTechniqueMesh(Engine& engine, const Technique& technique, Form form,
                          IntermediatePrecision intermediate, const MeshData& mesh, const MeshView& view,
                          const MeshImageLighting* lighting = nullptr);

// The unit sphere turned by `turnDegrees` about z, moved off the axis and flattened a little (so normals need
// the inverse transpose), seen from above and to the side at size x size, so that its poles' fans, a seam
// and the silhouette are all in view.
MeshView turnedSphereView(std::uint32_t size, float turnDegrees = 30.0f);

// A picture to look at: `render` beside the reference image and its mask (white: compared and covered, grey:
// compared background, red: skipped), as one sRGB 8-bit image.
Image referenceSheet(const Image& render, const MeshReference& reference);

} // namespace texgraph::testing
