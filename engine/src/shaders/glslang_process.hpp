// glslang needs InitializeProcess() before any TShader and FinalizeProcess() after the last one. Both are
// reference counted inside glslang, so each ShaderCompiler holds one of these instead of the engine keeping a
// process-wide flag of its own.
#pragma once

namespace texgraph::shader {

class GlslangProcess {
public:
    GlslangProcess();
    ~GlslangProcess();
    GlslangProcess(const GlslangProcess&) = delete;
    GlslangProcess& operator=(const GlslangProcess&) = delete;
};

} // namespace texgraph::shader
