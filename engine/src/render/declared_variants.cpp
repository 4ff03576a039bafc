#include "texgraph/shader_compiler.hpp"
#include "texgraph/textured_renderer.hpp"
#include "texgraph/view_renderer.hpp"

namespace texgraph {

// Every shader variant the engine can ask for, gathered from each renderer's own list, so that a test
// compiles each one without a device.
std::vector<ShaderRequest> declaredShaderVariants() {
    std::vector<ShaderRequest> variants;
    for (auto&& list : {texturedRendererShaderVariants(), viewRendererShaderVariants()})
        variants.insert(variants.end(), list.begin(), list.end());
    return variants;
}

} // namespace texgraph
