#include "shaders/cache_key.hpp"

#include "shaders/shader_stage.hpp"
#include "util/hash.hpp"

#include <glslang/Public/ShaderLang.h>

namespace texgraph::shader {

namespace {

// Change this whenever compileToSpirv starts producing different SPIR-V for the same input (another target
// environment, debug info, optimisation), so that old cache entries stop matching.
constexpr std::string_view cacheFormat =
    "texgraph spirv cache 2: vulkan1.3 spirv1.6 no-debug-info no-optimizer, keyed by include closure";

std::string glslangVersion() {
    const glslang::Version version = glslang::GetVersion();
    return std::to_string(version.major) + "." + std::to_string(version.minor) + "." +
           std::to_string(version.patch) + (version.flavor ? version.flavor : "") + " / " +
           glslang::GetGlslVersionString();
}

} // namespace

std::string shaderCacheKey(const std::vector<std::string>& closure, const SourceTexts& texts,
                           const std::vector<ShaderDefine>& defines, ShaderStage stage) {
    Fnv1a128 hash;
    hash.addField(cacheFormat);
    hash.addField(glslangVersion());
    hash.addField(stageName(stage));
    hash.addField(std::to_string(defines.size()));
    for (const ShaderDefine& define : defines) {
        hash.addField(define.name);
        hash.addField(define.value);
    }
    hash.addField(std::to_string(closure.size()));
    for (const std::string& name : closure) {
        hash.addField(name);
        const auto text = texts.find(name);
        hash.addField(text == texts.end() ? std::string_view() : std::string_view(text->second));
    }
    return hash.hexDigest();
}

} // namespace texgraph::shader
