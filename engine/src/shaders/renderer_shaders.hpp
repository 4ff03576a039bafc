// The shader requests of the engine's renderers, kept with the shaders rather than the renderers so that the
// list of every variant (declaredShaderVariants) is known without a device.
#pragma once

#include "texgraph/shader_compiler.hpp"

#include <vector>

namespace texgraph {

// TexturedRenderer's shaders: one vertex shader, the fragment shader lit or not.
ShaderRequest texturedVertexRequest();
ShaderRequest texturedFragmentRequest(bool lit);
std::vector<ShaderRequest> texturedRendererShaderVariants();

} // namespace texgraph
