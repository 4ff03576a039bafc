#include "shaders/renderer_shaders.hpp"
#include "texgraph/view_analysis.hpp"
#include "texgraph/view_scene.hpp"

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

std::vector<ShaderRequest> viewRendererShaderVariants() {
    std::vector<ShaderRequest> requests{{.file = "view.vert", .stage = ShaderStage::Vertex}};
    auto add = [&](const ViewVariantKey& key) {
        requests.push_back(
            {.file = "view.frag", .stage = ShaderStage::Fragment, .defines = viewVariantDefines(key)});
    };
    for (const ViewShading shading : {ViewShading::Pbr, ViewShading::Classic}) {
        const ViewVariantKey none{.shading = shading};
        add(none);
        for (int s = 0; s < kMaterialSlotCount; ++s) {
            ViewVariantKey key = none;
            key.textures[static_cast<std::size_t>(s)] = true;
            add(key);
        }
        ViewVariantKey all = none;
        all.textures.fill(true);
        all.secondTexCoord = all.textureTransform = all.vertexColor = all.doubleSided = true;
        for (const AlphaMode mode : {AlphaMode::Opaque, AlphaMode::Mask, AlphaMode::Blend}) {
            all.alphaMode = mode;
            add(all);
        }
        all.unlit = true;
        add(all);
    }
    return requests;
}

// Every shader variant the engine can ask for, gathered from each renderer's own list, so that a test
// compiles each one without a device.
std::vector<ShaderRequest> declaredShaderVariants() {
    std::vector<ShaderRequest> variants;
    for (auto&& list : {texturedRendererShaderVariants(), viewRendererShaderVariants()})
        variants.insert(variants.end(), list.begin(), list.end());
    return variants;
}

} // namespace texgraph
