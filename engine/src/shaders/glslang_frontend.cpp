#include "shaders/glslang_frontend.hpp"

#include "shaders/glslang_log.hpp"
#include "shaders/shader_stage.hpp"
#include "texgraph/error.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

namespace texgraph::shader {

namespace {

// Shaders declare #version 460 themselves; this only applies to a file that forgets to.
constexpr int defaultGlslVersion = 460;
// Without EShMsgCascadingErrors glslang stops reading at the first error; when that error is inside an
// #included file, the cut-off input then yields bogus follow-ups ("missing #endif", "not allowed in nested
// scope") in the including file. Cascading mode (glslang's own tests use it) reports the real errors only.
constexpr EShMessages glslangMessages =
    static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules | EShMsgCascadingErrors);
constexpr std::uint32_t spirvMagic = 0x07230203;

EShLanguage glslangStageOf(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex:
        return EShLangVertex;
    case ShaderStage::TessControl:
        return EShLangTessControl;
    case ShaderStage::TessEvaluation:
        return EShLangTessEvaluation;
    case ShaderStage::Geometry:
        return EShLangGeometry;
    case ShaderStage::Fragment:
        return EShLangFragment;
    case ShaderStage::Compute:
        return EShLangCompute;
    }
    throw Error("unknown shader stage");
}

// The C strings a TShader points at (it keeps the pointers, not copies) for as long as the TShader lives.
struct ShaderStrings {
    explicit ShaderStrings(const GlslangInput& input)
        : text(input.text.data()), length(static_cast<int>(input.text.size())),
          name(input.sourceName.c_str()) {}
    const char* text;
    int length;
    const char* name;
};

// The source with its name (so that relative #include and messages use it) and the target: Vulkan-flavoured
// GLSL for Vulkan 1.3, SPIR-V 1.6.
void configure(glslang::TShader& shader, const GlslangInput& input, const ShaderStrings& strings) {
    const EShLanguage stage = glslangStageOf(input.stage);
    shader.setStringsWithLengthsAndNames(&strings.text, &strings.length, &strings.name, 1);
    shader.setPreamble(input.preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
}

Error compileError(const char* infoLog, const GlslangInput& input, const ShaderIncluder& includer) {
    return Error(formatGlslangErrors(infoLog, includer.sources(), input.sourceName, input.variant));
}

} // namespace

std::vector<std::uint32_t> compileToSpirv(const GlslangInput& input, ShaderIncluder& includer) {
    const ShaderStrings strings(input);
    // Declared before the program: a program must be destroyed before the shaders linked into it.
    glslang::TShader shader(glslangStageOf(input.stage));
    configure(shader, input, strings);
    if (!shader.parse(GetDefaultResources(), defaultGlslVersion, false, glslangMessages, includer))
        throw compileError(shader.getInfoLog(), input, includer);

    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(glslangMessages)) throw compileError(program.getInfoLog(), input, includer);

    std::vector<unsigned int> words;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options; // no debug info, no optimiser: the driver optimises, and output stays stable
    glslang::GlslangToSpv(*program.getIntermediate(glslangStageOf(input.stage)), words, &logger, &options);
    std::string messages = logger.getAllMessages();
    while (!messages.empty() && messages.back() == '\n')
        messages.pop_back();
    const bool loggedError = messages.find("error: ") != std::string::npos ||
                             messages.find("Missing functionality") != std::string::npos;
    if (loggedError || words.empty() || words.front() != spirvMagic)
        throw Error(input.sourceName + ": error: SPIR-V generation failed" +
                    (messages.empty() ? std::string() : ": " + messages) + "\nvariant: " + input.variant);
    return {words.begin(), words.end()};
}

} // namespace texgraph::shader
