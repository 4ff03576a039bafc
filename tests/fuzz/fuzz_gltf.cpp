// Fuzz target: glTF import, both readers (the viewer's ViewScene and the baker's GltfDocument), of a .gltf
// (JSON) document, or of a .glb when built with TEXGRAPH_FUZZ_GLB. A texgraph::Error is the expected answer
// to a bad file; anything else escaping, a crash or a sanitizer report is a finding.
#include "fuzz_input_file.hpp"
#include "texgraph/error.hpp"
#include "texgraph/gltf_mesh_io.hpp"
#include "texgraph/view_scene.hpp"

#ifndef TEXGRAPH_FUZZ_GLB
#define TEXGRAPH_FUZZ_GLB 0
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = texgraph::fuzz::writeInput(data, size, TEXGRAPH_FUZZ_GLB ? "input.glb" : "input.gltf");
    try {
        (void)texgraph::loadViewScene(file);
    } catch (const texgraph::Error&) {
    }
    try {
        (void)texgraph::GltfDocument::load(file);
    } catch (const texgraph::Error&) {
    }
    return 0;
}
