// The key of a compiled shader in the SPIR-V cache.
#pragma once

#include "texgraph/shader_compiler.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace texgraph::shader {

// A hex digest of everything the SPIR-V depends on: the preprocessed source (which already contains every
// included file), the defines in the order given, the stage, the glslang version and texgraph's cache format
// (which names the SPIR-V target and options). Hashing the preprocessed source rather than the file means
// that editing an included file changes the key without tracking dependencies.
std::string shaderCacheKey(std::string_view preprocessedSource, const std::vector<ShaderDefine>& defines,
                           ShaderStage stage);

} // namespace texgraph::shader
