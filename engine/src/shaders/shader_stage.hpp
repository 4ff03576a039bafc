// Names of shader stages, for cache keys and messages.
#pragma once

#include "texgraph/shader_compiler.hpp"

#include <string_view>

namespace texgraph::shader {

// "vertex", "fragment", ...
std::string_view stageName(ShaderStage stage);

} // namespace texgraph::shader
