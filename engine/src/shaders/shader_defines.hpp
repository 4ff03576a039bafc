// A variant's defines: checked, turned into glslang's preamble, and described for error messages.
#pragma once

#include "texgraph/shader_compiler.hpp"

#include <string>
#include <vector>

namespace texgraph::shader {

// Throws texgraph::Error for a name that is not a GLSL identifier or a value with a line break (either would
// change the meaning of the preamble rather than define one macro).
void checkDefines(const std::vector<ShaderDefine>& defines);

// "#define NAME VALUE" lines, after enabling GL_GOOGLE_include_directive so that shaders need not enable it
// themselves. glslang compiles the preamble before the first source string without counting its lines, so the
// line numbers in messages stay those of the file.
std::string preambleFor(const std::vector<ShaderDefine>& defines);

// "NAME=1 OTHER=0", or "(no defines)".
std::string describeVariant(const std::vector<ShaderDefine>& defines);

} // namespace texgraph::shader
