#include "technique/technique_to_json.hpp"

#include "texgraph/technique_names.hpp"

#include <charconv>

namespace texgraph {
namespace {

// Through the float's shortest decimal, so that files say 0.1 rather than 0.10000000149011612.
Json number(float value) {
    const std::string digits = formatNumber(value);
    double shortest = 0.0;
    std::from_chars(digits.data(), digits.data() + digits.size(), shortest);
    return shortest;
}

template <int N>
Json vector(const glm::vec<N, float>& value) {
    Json array = Json::array();
    for (int i = 0; i < N; ++i)
        array.push_back(number(value[i]));
    return array;
}

// Column-major: element 4 * column + row, as the reader expects.
Json matrix(const glm::mat4& value) {
    Json array = Json::array();
    for (int i = 0; i < 16; ++i)
        array.push_back(number(value[i / 4][i % 4]));
    return array;
}

Json name(std::string_view text) {
    return std::string(text);
}

Json texture(const TextureSource& source) {
    Json json = Json::object();
    switch (source.kind) {
    case TextureSource::Kind::File:
        json["file"] = source.path;
        break;
    case TextureSource::Kind::Procedural: {
        const ProceduralTexture& procedural = source.procedural;
        json["procedural"] = Json{{"kind", name(proceduralKindName(procedural.kind))},
                                  {"size", procedural.size},
                                  {"cells", procedural.cells},
                                  {"colorA", vector(procedural.colorA)},
                                  {"colorB", vector(procedural.colorB)},
                                  {"seed", procedural.seed}};
        break;
    }
    case TextureSource::Kind::Pass:
        json["pass"] = source.pass;
        break;
    case TextureSource::Kind::Supplied:
        json["supplied"] = source.path;
        break;
    case TextureSource::Kind::Environment: {
        const EnvironmentSource& environment = source.environment;
        json["environment"] = Json{{"map", name(environmentMapKindName(environment.map))},
                                   {"layer", environment.layer},
                                   {"from", name(environmentOriginName(environment.from))},
                                   {"path", source.path},
                                   {"size", environment.size}};
        break;
    }
    }
    json["baseFormat"] = name(baseFormatInfo(source.baseFormat).name);
    json["colorSpace"] = name(colorSpaceName(source.colorSpace));
    json["mipmaps"] = source.mipmaps;
    json["mipAlpha"] = name(mipAlphaName(source.mipOptions.alpha));
    json["coverageCutoff"] = number(source.mipOptions.coverageCutoff);
    return json;
}

Json sampler(const SamplerDesc& desc) {
    return Json{{"magFilter", name(filterName(desc.magFilter))},
                {"minFilter", name(filterName(desc.minFilter))},
                {"mipMode", name(mipModeName(desc.mipMode))},
                {"maxAnisotropy", number(desc.maxAnisotropy)},
                {"lodBias", number(desc.lodBias)},
                {"minLod", number(desc.minLod)},
                {"maxLod", number(desc.maxLod)},
                {"wrapU", name(wrapName(desc.wrapU))},
                {"wrapV", name(wrapName(desc.wrapV))},
                {"wrapW", name(wrapName(desc.wrapW))},
                {"borderColor", vector(glm::vec4(desc.borderColor[0], desc.borderColor[1],
                                                 desc.borderColor[2], desc.borderColor[3]))}};
}

Json texCoord(const TexCoordDesc& desc) {
    Json planes = Json::array();
    for (const glm::vec4& plane : desc.planes)
        planes.push_back(vector(plane));
    Json json{{"source", name(texCoordSourceName(desc.source))},
              {"evaluation", name(evaluationName(desc.evaluation))},
              {"planes", planes},
              {"eyePlaneModelView", matrix(desc.eyePlaneModelView)}};
    constexpr const char* kCoordinates[] = {"s", "t", "r", "q"};
    Json generate = Json::object();
    for (std::size_t i = 0; i < 4; ++i)
        if (desc.perCoordinate[i] != TexGenMode::Off)
            generate[kCoordinates[i]] = name(texGenModeName(desc.perCoordinate[i]));
    if (!generate.empty()) json["generate"] = generate;
    return json;
}

Json channel(const CombineChannel& channel) {
    Json sources = Json::array();
    for (const CombineSource& source : channel.sources)
        sources.push_back(name(combineSourceName(source)));
    Json operands = Json::array();
    for (Operand operand : channel.operands)
        operands.push_back(name(operandName(operand)));
    return Json{{"function", name(combineFunctionName(channel.function))},
                {"sources", sources},
                {"operands", operands},
                {"scale", channel.scale}};
}

Json alphaTest(const AlphaTest& test) {
    return Json{{"function", name(compareFunctionName(test.function))},
                {"reference", number(test.reference)},
                {"alphaToCoverage", test.alphaToCoverage},
                {"sharpenCoverage", test.sharpenCoverage},
                {"exact", test.exact}};
}

Json blending(const Blending& blending) {
    return Json{{"enable", blending.enable},
                {"source", name(blendFactorName(blending.source))},
                {"destination", name(blendFactorName(blending.destination))},
                {"constant", vector(blending.constant)}};
}

Json stages(const std::vector<Stage>& stages) {
    Json array = Json::array();
    for (const Stage& stage : stages)
        array.push_back(Json{
            {"texture", texture(stage.texture)},
            {"sampler", sampler(stage.sampler)},
            {"texCoord", texCoord(stage.texCoord)},
            {"textureMatrix", matrix(stage.textureMatrix)},
            {"mode", name(envModeName(stage.mode))},
            {"combine", Json{{"rgb", channel(stage.combine.rgb)}, {"alpha", channel(stage.combine.alpha)}}},
            {"constant", vector(stage.constant)}});
    return array;
}

} // namespace

Json techniqueToJson(const Technique& technique) {
    Json passes = Json::array();
    for (const ExtraPass& pass : technique.passes)
        passes.push_back(Json{{"name", pass.name},
                              {"primary", name(primaryColorName(pass.primary))},
                              {"target", name(passTargetName(pass.target))},
                              {"cube", Json{{"size", pass.cube.size}, {"center", vector(pass.cube.center)}}},
                              {"stages", stages(pass.stages)},
                              {"alphaTest", alphaTest(pass.alphaTest)},
                              {"blending", blending(pass.blending)}});
    const Material& material = technique.material;
    Json json{
        {"name", technique.name},
        {"primary", name(primaryColorName(technique.primary))},
        {"material", Json{{"diffuse", vector(material.diffuse)},
                          {"specular", vector(material.specular)},
                          {"shininess", number(material.shininess)},
                          {"colorMaterial", material.colorMaterial}}},
        {"alphaTest", alphaTest(technique.alphaTest)},
        {"blending", blending(technique.blending)},
        {"depth", Json{{"test", technique.depth.test},
                       {"write", technique.depth.write},
                       {"function", name(compareFunctionName(technique.depth.function))}}},
        {"cull", name(cullModeName(technique.cull))},
        {"valueRange", name(valueRangeName(technique.valueRange))},
        {"lightModel", Json{{"twoSide", technique.lightModel.twoSide},
                            {"punctualLights", technique.lightModel.punctualLights}}},
        {"stages", stages(technique.stages)},
        {"passes", passes},
        {"bump", Json{{"variant", name(bumpVariantName(technique.bump.variant))},
                      {"height", texture(technique.bump.height)},
                      {"sampler", sampler(technique.bump.sampler)},
                      {"scale", number(technique.bump.scale)},
                      {"storage", name(bumpStorageName(technique.bump.storage))},
                      {"normalMapUvLength", number(technique.bump.normalMapUvLength)},
                      {"normalMap", texture(technique.bump.normalMap)}}},
        {"displacement", Json{{"tessellationLevel", technique.displacement.tessellationLevel},
                              {"height", texture(technique.displacement.height)},
                              {"sampler", sampler(technique.displacement.sampler)},
                              {"scale", number(technique.displacement.scale)}}},
    };
    if (technique.light)
        json["light"] = Json{{"position", vector(technique.light->position)},
                             {"diffuse", vector(technique.light->diffuse)},
                             {"specular", vector(technique.light->specular)},
                             {"ambient", vector(technique.light->ambient)}};
    return json;
}

} // namespace texgraph
