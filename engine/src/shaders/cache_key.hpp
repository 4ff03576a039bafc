// The key of a compiled shader in the SPIR-V cache.
#pragma once

#include "shaders/includer.hpp"
#include "texgraph/shader_compiler.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace texgraph::shader {

// A hex digest of everything the SPIR-V depends on: the name and text of every file the source can include
// (ShaderIncluder::loadIncludeClosure), the defines in the order given, the stage, the glslang version and
// texgraph's cache format (which names the SPIR-V target and options). Editing any file the shader can reach
// changes the key. Found without glslang, so that a cache hit costs no glslang set-up (its built-in symbol
// tables, about 150 ms the first time in a process).
std::string shaderCacheKey(const std::vector<std::string>& closure, const SourceTexts& texts,
                           const std::vector<ShaderDefine>& defines, ShaderStage stage);

} // namespace texgraph::shader
