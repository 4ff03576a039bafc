#include "shaders/renderer_shaders.hpp"

namespace texgraph {

ShaderRequest texturedVertexRequest() {
    return {.file = "mesh.vert", .stage = ShaderStage::Vertex};
}

ShaderRequest texturedFragmentRequest(bool lit) {
    return {.file = "textured.frag",
            .stage = ShaderStage::Fragment,
            .defines = {{"TEXGRAPH_LIT", lit ? "1" : "0"}}};
}

std::vector<ShaderRequest> texturedRendererShaderVariants() {
    return {texturedVertexRequest(), texturedFragmentRequest(false), texturedFragmentRequest(true)};
}

// Every shader variant the engine can ask for, gathered from each renderer's own list, so that a test
// compiles each one without a device.
std::vector<ShaderRequest> declaredShaderVariants() {
    return texturedRendererShaderVariants();
}

} // namespace texgraph
