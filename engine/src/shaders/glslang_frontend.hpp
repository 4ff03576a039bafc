// The two glslang passes of a compile: preprocessing (whose output keys the cache) and
// parse + link + SPIR-V generation (only on a cache miss). Both throw texgraph::Error with the formatted log.
#pragma once

#include "shaders/includer.hpp"
#include "texgraph/shader_compiler.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace texgraph::shader {

struct GlslangInput {
    std::string sourceName; // the top-level file's name for glslang and messages (see sourceNameFor)
    std::string_view text;
    ShaderStage stage = ShaderStage::Vertex;
    std::string preamble; // preambleFor(defines)
    std::string variant;  // describeVariant(defines), for messages
};

std::vector<std::uint32_t> compileToSpirv(const GlslangInput& input, ShaderIncluder& includer);

} // namespace texgraph::shader
