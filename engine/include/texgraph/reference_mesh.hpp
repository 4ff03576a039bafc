// The CPU reference image of a technique drawn on a triangle mesh, in double precision: the rasterization of
// reference_raster.hpp, the vertex and fragment work of the generated shaders (texgen per vertex or per
// pixel, lighting, sampling with the level of detail of the pixel's footprint, sRGB decoding, base formats,
// the texture matrix, the combine chain with its extra passes) and the fragment operations in draw order
// (the technique's depth test against a depth buffer cleared to 1, the alpha test, its blend over the clear
// colour). With it comes the mask of the pixels a test may compare. Tests and benchmarks measure GPU renders
// against it.
#pragma once

#include "texgraph/camera.hpp"
#include "texgraph/image.hpp"
#include "texgraph/image_lighting.hpp"
#include "texgraph/mesh.hpp"
#include "texgraph/plan.hpp"
#include "texgraph/reference_raster.hpp"
#include "texgraph/technique.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace texgraph {

// What METALLIC_ROUGHNESS stages are lit by, as the device samples it: the prefiltered environment and the
// albedo table (directionalAlbedoTable(kAlbedoTableSize, kAlbedoTableSamples), as GpuImageLighting uploads
// it), the rotation from world to the map's frame and the exposure (TechniqueFrame::imageLighting).
struct ReferenceImageLighting {
    const PrefilteredEnvironment* environment = nullptr;
    const Image* albedoTable = nullptr;
    glm::dmat3 environmentFromWorld{1.0};
    double exposure = 1.0;
    double environmentIntensity = 1.0;   // scales the irradiance and the prefiltered cube
    std::vector<PunctualLight> punctual; // added where the technique's LightModel::punctualLights says
};

struct ReferenceOptions {
    std::optional<int> quantizeBits; // 8: every stage stored in RGBA8, as the multi-pass RGBA8 form does
    glm::dvec4 clearColor{0.0, 0.0, 0.0, 1.0};
    std::filesystem::path baseDir; // for file textures
    DirectionalLight light;        // for lit primary colours (the renderer's default frame light)
    // Cube-map passes are stored at the plan's intermediate precision; their texels are rounded to it.
    IntermediatePrecision cubeStorage = IntermediatePrecision::Rgba32F;
    std::optional<ReferenceImageLighting> imageLighting; // for METALLIC_ROUGHNESS stages
};

struct MeshReference {
    Image image;                        // linear RGBA32F values, as an RGBA32F target would hold them
    std::vector<std::uint8_t> covered;  // 1 where a front-facing triangle covers the pixel centre, row-major
    std::vector<std::uint8_t> reliable; // 1 where a test may compare the pixel (reference_raster.hpp)

    bool isCovered(int x, int y) const { return covered[pixel(x, y)] != 0; }
    bool isReliable(int x, int y) const { return reliable[pixel(x, y)] != 0; }
    std::size_t coveredCount() const;
    std::size_t unreliableCount() const;
    std::size_t reliableCoveredCount() const;

private:
    std::size_t pixel(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
               static_cast<std::size_t>(x);
    }
};

// Throws texgraph::Error as rasterizeReference and referenceCombineChain do.
MeshReference referenceTechniqueMesh(const Technique& technique, const MeshData& mesh, const MeshView& view,
                                     const ReferenceOptions& options = {});

} // namespace texgraph
