#include "texgraph/environment_technique.hpp"

#include "texgraph/error.hpp"

namespace texgraph {

namespace {

TexCoordSource coordinateSource(EnvironmentMapKind map, int layer) {
    switch (map) {
    case EnvironmentMapKind::Cube:
        return TexCoordSource::EnvironmentCube;
    case EnvironmentMapKind::Sphere:
        return TexCoordSource::EnvironmentSphere;
    case EnvironmentMapKind::LatLong:
        return TexCoordSource::EnvironmentLatLong;
    case EnvironmentMapKind::DualParaboloid:
        return layer == 0 ? TexCoordSource::EnvironmentParaboloidFront
                          : TexCoordSource::EnvironmentParaboloidBack;
    }
    return TexCoordSource::EnvironmentCube;
}

Stage environmentStage(const ReflectionDesc& desc, int layer, EnvMode mode) {
    Stage stage;
    stage.texture = {.kind = TextureSource::Kind::Environment,
                     .path = desc.path,
                     .environment = {.map = desc.map, .layer = layer, .from = desc.from, .size = desc.size},
                     .colorSpace = ColorSpace::Linear,
                     .mipmaps = desc.mipmaps};
    stage.sampler =
        desc.mipmaps ? SamplerDesc::trilinear(Wrap::ClampToEdge) : SamplerDesc::bilinear(Wrap::ClampToEdge);
    if (desc.map == EnvironmentMapKind::LatLong) stage.sampler.wrapU = Wrap::Repeat; // around the seam
    stage.texCoord.source = coordinateSource(desc.map, layer);
    stage.texCoord.evaluation = desc.evaluation;
    stage.mode = mode;
    return stage;
}

} // namespace

Technique reflectiveTechnique(const std::string& name, const ReflectionDesc& desc) {
    if (!(desc.reflectivity >= 0.0f && desc.reflectivity <= 1.0f))
        throw Error("technique \"" + name + "\": the reflectivity must be in [0, 1]");
    if (desc.mipmaps && desc.from == EnvironmentOrigin::Scene)
        throw Error("technique \"" + name +
                    "\": a SCENE map is rendered with one level; it has no mip levels");
    Technique technique{.name = name};
    if (desc.map == EnvironmentMapKind::DualParaboloid) {
        technique.stages.push_back(environmentStage(desc, 1, EnvMode::Replace));
        technique.stages.back().texture.baseFormat = BaseFormat::Rgb; // opaque everywhere
        technique.stages.push_back(environmentStage(desc, 0, EnvMode::Decal));
    } else {
        technique.stages.push_back(environmentStage(desc, 0, EnvMode::Replace));
    }
    if (desc.reflectivity < 1.0f) {
        Stage surface;
        surface.texture = desc.surface;
        surface.sampler = SamplerDesc::trilinear(Wrap::Repeat);
        surface.mode = EnvMode::Combine;
        surface.combine.rgb = {
            .function = CombineFunction::Interpolate,
            .sources = {{{SourceKind::Previous}, {SourceKind::Texture}, {SourceKind::Constant}}},
            .operands = {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}};
        surface.combine.alpha = {.function = CombineFunction::Replace,
                                 .sources = {{{SourceKind::Previous}}},
                                 .operands = {Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha}};
        surface.constant = {0.0f, 0.0f, 0.0f, desc.reflectivity};
        technique.stages.push_back(surface);
    }
    return technique;
}

} // namespace texgraph
