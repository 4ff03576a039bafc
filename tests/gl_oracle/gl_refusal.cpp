// What the oracle refuses: everything texgraph offers beyond OpenGL 1.x fixed function, and the combinations
// GL leaves undefined. Kept apart from the drawing so that it is the same whether or not OSMesa is present.
#include "gl_oracle.hpp"

namespace texgraph::testing {
namespace {

// GL_MAX_TEXTURE_UNITS of Mesa's fixed-function pipeline.
constexpr std::size_t kGlTextureUnits = 8;

bool isEnvironmentSource(TexCoordSource source) {
    switch (source) {
    case TexCoordSource::EnvironmentCube:
    case TexCoordSource::EnvironmentSphere:
    case TexCoordSource::EnvironmentLatLong:
    case TexCoordSource::EnvironmentParaboloidFront:
    case TexCoordSource::EnvironmentParaboloidBack:
        return true;
    default:
        return false;
    }
}

std::optional<std::string> stageRefusal(const Stage& stage, std::size_t index) {
    const std::string where = "stage " + std::to_string(index) + ": ";
    if (stage.texture.kind == TextureSource::Kind::Environment)
        return where + "environment-map textures are texgraph's, not fixed function's";
    if (stage.texture.kind == TextureSource::Kind::Pass)
        return where + "a stage reading an extra pass's result is not drawn by the oracle";
    if (isEnvironmentSource(stage.texCoord.source))
        return where + "ENV_* coordinate sources have no glTexGen equivalent";
    if (generatesCoordinates(stage.texCoord) && stage.texCoord.evaluation == Evaluation::PerPixel)
        return where + "GL evaluates texgen per vertex; per-pixel texgen has no fixed-function equivalent";
    if (stage.sampler.maxAnisotropy > 1.0f)
        return where + "anisotropic filtering is an extension the oracle does not compare";
    if (stage.mode == EnvMode::Decal && stage.texture.baseFormat != BaseFormat::Rgb &&
        stage.texture.baseFormat != BaseFormat::Rgba)
        return where + "GL leaves DECAL undefined on " +
               std::string(baseFormatInfo(stage.texture.baseFormat).name) + " textures";
    return std::nullopt;
}

std::optional<std::string> primaryRefusal(PrimaryColor primary) {
    switch (primary) {
    case PrimaryColor::VertexColor:
    case PrimaryColor::Material:
    case PrimaryColor::LightingPerVertex:
    case PrimaryColor::DiffusePerVertex:
    case PrimaryColor::SpecularPerVertex:
        return std::nullopt;
    case PrimaryColor::LightingPerPixel:
    case PrimaryColor::DiffusePerPixel:
    case PrimaryColor::SpecularPerPixel:
        return "GL lights per vertex; per-pixel lighting has no fixed-function equivalent";
    case PrimaryColor::SurfaceNormal:
    case PrimaryColor::SurfacePosition:
    case PrimaryColor::SurfaceTexCoord0:
    case PrimaryColor::SurfaceTexCoord1:
        return "the SURFACE_NORMAL, SURFACE_POSITION and SURFACE_TEXCOORD_n primary colours have no "
               "fixed-function equivalent";
    }
    return "unknown primary colour";
}


// One chain GL draws in one pass: its stages on the texture units, its primary colour.
std::optional<std::string> chainRefusal(const Technique& technique, const std::vector<Stage>& stages,
                                        PrimaryColor primary) {
    if (stages.size() > kGlTextureUnits)
        return std::to_string(stages.size()) + " stages, but GL has " + std::to_string(kGlTextureUnits) +
               " texture units";
    for (std::size_t i = 0; i < stages.size(); ++i)
        if (auto reason = stageRefusal(stages[i], i)) return reason;
    if (auto reason = primaryRefusal(primary)) return reason;
    const PrimaryColorInfo info = primaryColorInfo(primary);
    if (info.lit && technique.material.shininess > 128.0f) return "GL_SHININESS is limited to 128";
    if (info.lit && technique.material.colorMaterial && info.diffuseWeight == 0.0)
        return "COLOR_MATERIAL sets the diffuse colour, which the specular term alone must leave out";
    return std::nullopt;
}

} // namespace

std::optional<std::string> glRefusal(const Technique& technique) {
    const std::string prefix = "OpenGL oracle refuses technique \"" + technique.name + "\": ";
    if (auto reason = chainRefusal(technique, technique.stages, technique.primary)) return prefix + *reason;
    for (const ExtraPass& pass : technique.passes) {
        if (pass.target != PassTarget::Framebuffer)
            return prefix + "extra passes read by a stage (same-fragment or cube-map) are not drawn by the oracle";
        if (auto reason = chainRefusal(technique, pass.stages, pass.primary))
            return prefix + "FRAMEBUFFER pass \"" + pass.name + "\": " + *reason;
    }
    if (technique.bump.variant != BumpVariant::None)
        return prefix + "bump mapping has no fixed-function equivalent";
    if (technique.displacement.tessellationLevel > 0)
        return prefix + "displacement mapping has no fixed-function equivalent";
    if (technique.alphaTest.alphaToCoverage || technique.alphaTest.sharpenCoverage)
        return prefix + "alpha to coverage needs a multisampled target, which the oracle does not draw";
    return std::nullopt;
}

} // namespace texgraph::testing
