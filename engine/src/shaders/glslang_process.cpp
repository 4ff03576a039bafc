#include "shaders/glslang_process.hpp"

#include "texgraph/error.hpp"

#include <glslang/Public/ShaderLang.h>

namespace texgraph::shader {

GlslangProcess::GlslangProcess() {
    if (!glslang::InitializeProcess()) throw Error("glslang could not be initialised");
}

GlslangProcess::~GlslangProcess() {
    glslang::FinalizeProcess();
}

} // namespace texgraph::shader
