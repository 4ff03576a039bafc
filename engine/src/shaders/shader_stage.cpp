#include "shaders/shader_stage.hpp"

#include <array>
#include <utility>

namespace texgraph {

std::optional<ShaderStage> shaderStageFromPath(const std::filesystem::path& path) {
    static constexpr std::array<std::pair<std::string_view, ShaderStage>, 6> stagesByExtension{{
        {".vert", ShaderStage::Vertex},
        {".tesc", ShaderStage::TessControl},
        {".tese", ShaderStage::TessEvaluation},
        {".geom", ShaderStage::Geometry},
        {".frag", ShaderStage::Fragment},
        {".comp", ShaderStage::Compute},
    }};
    const std::string extension = path.extension().string();
    for (const auto& [candidate, stage] : stagesByExtension)
        if (extension == candidate) return stage;
    return std::nullopt;
}

namespace shader {

std::string_view stageName(ShaderStage stage) {
    switch (stage) {
    case ShaderStage::Vertex:
        return "vertex";
    case ShaderStage::TessControl:
        return "tessellation control";
    case ShaderStage::TessEvaluation:
        return "tessellation evaluation";
    case ShaderStage::Geometry:
        return "geometry";
    case ShaderStage::Fragment:
        return "fragment";
    case ShaderStage::Compute:
        return "compute";
    }
    return "unknown";
}

} // namespace shader
} // namespace texgraph
