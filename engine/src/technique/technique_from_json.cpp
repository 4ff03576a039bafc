#include "technique/technique_from_json.hpp"

#include "texgraph/technique_names.hpp"

#include <cstdint>
#include <limits>

namespace texgraph {
namespace {

// The sampler's and base format's enumerations: their names live in sampler_desc.hpp / base_format.hpp,
// which have no "every value" lists.
constexpr Filter kFilters[] = {Filter::Nearest, Filter::Linear};
constexpr MipMode kMipModes[] = {MipMode::None, MipMode::Nearest, MipMode::Linear};
constexpr Wrap kWraps[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder};
constexpr BaseFormat kBaseFormats[] = {
    BaseFormat::Alpha,     BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
    BaseFormat::Intensity, BaseFormat::Rgb,       BaseFormat::Rgba};
std::string_view baseFormatName(BaseFormat format) {
    return baseFormatInfo(format).name;
}

// Reads `key` into `target` when present; absent members keep their defaults.
template <typename T, typename Read>
void readMember(const JsonNode& object, std::string_view key, T& target, Read read) {
    if (std::optional<JsonNode> member = object.member(key)) target = read(*member);
}

bool readBool(const JsonNode& node) {
    return node.boolean();
}
float readNumber(const JsonNode& node) {
    return node.number();
}
int readInt(const JsonNode& node) {
    return static_cast<int>(node.integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

// Colours are RGB or RGBA; RGB means opaque.
glm::vec4 readColor(const JsonNode& node) {
    const std::vector<JsonNode> channels = node.elements(3, 4, "an array of 3 or 4 numbers");
    glm::vec4 color(1.0f);
    for (std::size_t i = 0; i < channels.size(); ++i)
        color[static_cast<int>(i)] = channels[i].number();
    return color;
}

template <int N>
glm::vec<N, float> readVector(const JsonNode& node) {
    const std::vector<JsonNode> components =
        node.elements(N, N, "an array of " + std::to_string(N) + " numbers");
    glm::vec<N, float> vector(0.0f);
    for (int i = 0; i < N; ++i)
        vector[i] = components[static_cast<std::size_t>(i)].number();
    return vector;
}

// Column-major, as GLM and glLoadMatrix: element 4 * column + row.
glm::mat4 readMatrixElements(const JsonNode& node) {
    const std::vector<JsonNode> elements = node.elements(16, 16, "an array of 16 numbers (column-major)");
    glm::mat4 matrix(1.0f);
    for (int i = 0; i < 16; ++i)
        matrix[i / 4][i % 4] = elements[static_cast<std::size_t>(i)].number();
    return matrix;
}

// Either 16 numbers or {"offset", "scale", "rotate"}, the way texture matrices are usually thought of.
glm::mat4 readTextureMatrix(const JsonNode& node) {
    if (!node.isObject()) {
        if (!node.isArray())
            node.fail("expected an array of 16 numbers or an object {offset, scale, rotate}, got " +
                      node.typeName());
        return readMatrixElements(node);
    }
    node.expectObject({"offset", "scale", "rotate"});
    glm::vec2 offset(0.0f), scale(1.0f);
    float rotateDegrees = 0.0f;
    readMember(node, "offset", offset, readVector<2>);
    readMember(node, "scale", scale, readVector<2>);
    readMember(node, "rotate", rotateDegrees, readNumber);
    return textureMatrixFrom(offset, scale, rotateDegrees);
}

ProceduralTexture readProcedural(const JsonNode& node) {
    node.expectObject({"kind", "size", "cells", "colorA", "colorB", "seed"});
    ProceduralTexture procedural;
    readMember(node, "kind", procedural.kind, [](const JsonNode& kind) {
        return kind.enumValue("procedural kind", allProceduralKinds(), proceduralKindName);
    });
    readMember(node, "size", procedural.size, readInt);
    readMember(node, "cells", procedural.cells, readInt);
    readMember(node, "colorA", procedural.colorA, readColor);
    readMember(node, "colorB", procedural.colorB, readColor);
    readMember(node, "seed", procedural.seed, [](const JsonNode& seed) {
        return static_cast<std::uint32_t>(seed.integer(0, std::numeric_limits<std::uint32_t>::max()));
    });
    return procedural;
}

EnvironmentSource readEnvironment(const JsonNode& node, std::string& path) {
    node.expectObject({"map", "layer", "from", "path", "size"});
    EnvironmentSource environment;
    readMember(node, "map", environment.map, [](const JsonNode& map) {
        return map.enumValue<EnvironmentMapKind>("environment map", kEnvironmentMapKinds,
                                                 environmentMapKindName);
    });
    readMember(node, "layer", environment.layer, readInt);
    readMember(node, "from", environment.from, [](const JsonNode& from) {
        return from.enumValue<EnvironmentOrigin>("environment origin", kEnvironmentOrigins,
                                                 environmentOriginName);
    });
    readMember(node, "size", environment.size, readInt);
    if (std::optional<JsonNode> file = node.member("path")) path = file->string();
    return environment;
}

TextureSource readTexture(const JsonNode& node) {
    node.expectObject({"file", "procedural", "pass", "environment", "baseFormat", "colorSpace", "mipmaps",
                       "mipAlpha", "coverageCutoff"});
    TextureSource texture;
    int origins = 0;
    if (std::optional<JsonNode> file = node.member("file")) {
        texture.kind = TextureSource::Kind::File;
        texture.path = file->string();
        ++origins;
    }
    if (std::optional<JsonNode> procedural = node.member("procedural")) {
        texture.kind = TextureSource::Kind::Procedural;
        texture.procedural = readProcedural(*procedural);
        ++origins;
    }
    if (std::optional<JsonNode> pass = node.member("pass")) {
        texture.kind = TextureSource::Kind::Pass;
        texture.pass = pass->string();
        ++origins;
    }
    if (std::optional<JsonNode> environment = node.member("environment")) {
        texture.kind = TextureSource::Kind::Environment;
        texture.environment = readEnvironment(*environment, texture.path);
        texture.colorSpace = ColorSpace::Linear; // radiance, never display-encoded
        ++origins;
    }
    if (origins > 1)
        node.fail("a texture has one of \"file\", \"procedural\", \"pass\" or \"environment\", not several");
    readMember(node, "baseFormat", texture.baseFormat, [](const JsonNode& format) {
        return format.enumValue<BaseFormat>("base format", kBaseFormats, baseFormatName);
    });
    readMember(node, "colorSpace", texture.colorSpace, [](const JsonNode& space) {
        return space.enumValue("color space", allColorSpaces(), colorSpaceName);
    });
    readMember(node, "mipmaps", texture.mipmaps, readBool);
    readMember(node, "mipAlpha", texture.mipOptions.alpha, [](const JsonNode& alpha) {
        return alpha.enumValue("mip alpha", allMipAlphas(), mipAlphaName);
    });
    readMember(node, "coverageCutoff", texture.mipOptions.coverageCutoff, readNumber);
    return texture;
}

Filter readFilter(const JsonNode& node) {
    return node.enumValue<Filter>("filter", kFilters, filterName);
}
Wrap readWrap(const JsonNode& node) {
    return node.enumValue<Wrap>("wrap mode", kWraps, wrapName);
}

SamplerDesc readSampler(const JsonNode& node) {
    node.expectObject({"magFilter", "minFilter", "mipMode", "maxAnisotropy", "lodBias", "minLod", "maxLod",
                       "wrap", "wrapU", "wrapV", "wrapW", "borderColor"});
    SamplerDesc sampler;
    readMember(node, "magFilter", sampler.magFilter, readFilter);
    readMember(node, "minFilter", sampler.minFilter, readFilter);
    readMember(node, "mipMode", sampler.mipMode, [](const JsonNode& mode) {
        return mode.enumValue<MipMode>("mip mode", kMipModes, mipModeName);
    });
    readMember(node, "maxAnisotropy", sampler.maxAnisotropy, readNumber);
    readMember(node, "lodBias", sampler.lodBias, readNumber);
    readMember(node, "minLod", sampler.minLod, readNumber);
    readMember(node, "maxLod", sampler.maxLod, readNumber);
    // "wrap" sets all three axes; a per-axis key given as well wins for its axis.
    if (std::optional<JsonNode> wrap = node.member("wrap"))
        sampler.wrapU = sampler.wrapV = sampler.wrapW = readWrap(*wrap);
    readMember(node, "wrapU", sampler.wrapU, readWrap);
    readMember(node, "wrapV", sampler.wrapV, readWrap);
    readMember(node, "wrapW", sampler.wrapW, readWrap);
    readMember(node, "borderColor", sampler.borderColor, [](const JsonNode& color) {
        const glm::vec4 rgba = readColor(color);
        return std::array<float, 4>{rgba.r, rgba.g, rgba.b, rgba.a};
    });
    return sampler;
}

TexCoordDesc readTexCoord(const JsonNode& node) {
    node.expectObject({"source", "evaluation", "planes", "eyePlaneModelView", "generate"});
    TexCoordDesc texCoord;
    readMember(node, "source", texCoord.source, [](const JsonNode& source) {
        return source.enumValue("texture coordinate source", allTexCoordSources(), texCoordSourceName);
    });
    readMember(node, "evaluation", texCoord.evaluation, [](const JsonNode& evaluation) {
        return evaluation.enumValue("evaluation", allEvaluations(), evaluationName);
    });
    // Planes s, t, r, q in that order; those left out keep GL's defaults.
    if (std::optional<JsonNode> planes = node.member("planes")) {
        const std::vector<JsonNode> given = planes->elements(1, 4, "an array of 1 to 4 planes");
        for (std::size_t i = 0; i < given.size(); ++i)
            texCoord.planes[i] = readVector<4>(given[i]);
    }
    readMember(node, "eyePlaneModelView", texCoord.eyePlaneModelView, readMatrixElements);
    // glTexGen per coordinate: {"s": "OBJECT_LINEAR", "r": "REFLECTION_MAP", ...}; those left out are OFF.
    if (std::optional<JsonNode> generate = node.member("generate")) {
        generate->expectObject({"s", "t", "r", "q"});
        constexpr const char* kCoordinates[] = {"s", "t", "r", "q"};
        for (std::size_t i = 0; i < 4; ++i)
            readMember(*generate, kCoordinates[i], texCoord.perCoordinate[i], [](const JsonNode& mode) {
                return mode.enumValue("texgen mode", allTexGenModes(), texGenModeName);
            });
    }
    return texCoord;
}

// "TEXTURE0..TEXTURE31" stands for the units, which would otherwise fill the message.
std::string sourceNameList() {
    std::string list;
    bool unitsListed = false;
    for (CombineSource source : allCombineSources()) {
        if (source.kind == SourceKind::TextureUnit && unitsListed) continue;
        std::string name(combineSourceName(source));
        if (source.kind == SourceKind::TextureUnit) {
            name += ".." + std::string(combineSourceName({SourceKind::TextureUnit, kMaxTextureUnits - 1}));
            unitsListed = true;
        }
        list += (list.empty() ? "" : ", ") + name;
    }
    return list;
}

CombineSource readSource(const JsonNode& node) {
    const std::string name = node.string();
    if (std::optional<CombineSource> source = combineSourceFromName(name)) return *source;
    node.failUnknownName("source", name, sourceNameList());
}

template <typename T, std::size_t N, typename Read>
std::array<T, N> readTriple(const JsonNode& node, std::string_view expected, Read read) {
    const std::vector<JsonNode> elements = node.elements(N, N, expected);
    std::array<T, N> values{};
    for (std::size_t i = 0; i < N; ++i)
        values[i] = read(elements[i]);
    return values;
}

CombineChannel readChannel(const JsonNode& node, CombineChannel channel) {
    node.expectObject({"function", "sources", "operands", "scale"});
    readMember(node, "function", channel.function, [](const JsonNode& function) {
        return function.enumValue("function", allCombineFunctions(), combineFunctionName);
    });
    readMember(node, "sources", channel.sources, [](const JsonNode& sources) {
        return readTriple<CombineSource, 3>(sources, "an array of 3 sources", readSource);
    });
    readMember(node, "operands", channel.operands, [](const JsonNode& operands) {
        return readTriple<Operand, 3>(operands, "an array of 3 operands", [](const JsonNode& operand) {
            return operand.enumValue("operand", allOperands(), operandName);
        });
    });
    readMember(node, "scale", channel.scale, readInt);
    return channel;
}

Combine readCombine(const JsonNode& node) {
    node.expectObject({"rgb", "alpha"});
    Combine combine;
    readMember(node, "rgb", combine.rgb, [&](const JsonNode& rgb) { return readChannel(rgb, combine.rgb); });
    readMember(node, "alpha", combine.alpha,
               [&](const JsonNode& alpha) { return readChannel(alpha, combine.alpha); });
    return combine;
}

Stage readStage(const JsonNode& node) {
    node.expectObject({"texture", "sampler", "texCoord", "textureMatrix", "mode", "combine", "constant"});
    Stage stage;
    readMember(node, "texture", stage.texture, readTexture);
    readMember(node, "sampler", stage.sampler, readSampler);
    readMember(node, "texCoord", stage.texCoord, readTexCoord);
    readMember(node, "textureMatrix", stage.textureMatrix, readTextureMatrix);
    readMember(node, "mode", stage.mode,
               [](const JsonNode& mode) { return mode.enumValue("mode", allEnvModes(), envModeName); });
    readMember(node, "combine", stage.combine, readCombine);
    readMember(node, "constant", stage.constant, readColor);
    return stage;
}

std::vector<Stage> readStages(const JsonNode& node) {
    std::vector<Stage> stages;
    for (const JsonNode& stage : node.elements(0, kMaxTextureUnits, "an array of at most 32 stages"))
        stages.push_back(readStage(stage));
    return stages;
}

PrimaryColor readPrimary(const JsonNode& node) {
    return node.enumValue("primary color", allPrimaryColors(), primaryColorName);
}

CompareFunction readCompareFunction(const JsonNode& node) {
    return node.enumValue("compare function", allCompareFunctions(), compareFunctionName);
}

BlendFactor readBlendFactor(const JsonNode& node) {
    return node.enumValue("blend factor", allBlendFactors(), blendFactorName);
}

Material readMaterial(const JsonNode& node) {
    node.expectObject({"diffuse", "specular", "shininess", "colorMaterial"});
    Material material;
    readMember(node, "diffuse", material.diffuse, readColor);
    readMember(node, "specular", material.specular, readVector<3>);
    readMember(node, "shininess", material.shininess, readNumber);
    readMember(node, "colorMaterial", material.colorMaterial, readBool);
    return material;
}

Light readLight(const JsonNode& node) {
    node.expectObject({"position", "diffuse", "specular", "ambient"});
    Light light;
    readMember(node, "position", light.position, readVector<4>);
    readMember(node, "diffuse", light.diffuse, readVector<3>);
    readMember(node, "specular", light.specular, readVector<3>);
    readMember(node, "ambient", light.ambient, readVector<3>);
    return light;
}

LightModel readLightModel(const JsonNode& node) {
    node.expectObject({"twoSide", "punctualLights"});
    LightModel model;
    readMember(node, "twoSide", model.twoSide, readBool);
    readMember(node, "punctualLights", model.punctualLights, readBool);
    return model;
}

AlphaTest readAlphaTest(const JsonNode& node) {
    node.expectObject({"function", "reference", "alphaToCoverage", "sharpenCoverage", "exact"});
    AlphaTest alphaTest;
    readMember(node, "function", alphaTest.function, readCompareFunction);
    readMember(node, "reference", alphaTest.reference, readNumber);
    readMember(node, "alphaToCoverage", alphaTest.alphaToCoverage, readBool);
    readMember(node, "sharpenCoverage", alphaTest.sharpenCoverage, readBool);
    readMember(node, "exact", alphaTest.exact, readBool);
    return alphaTest;
}

Blending readBlending(const JsonNode& node) {
    node.expectObject({"enable", "source", "destination", "constant"});
    Blending blending;
    readMember(node, "enable", blending.enable, readBool);
    readMember(node, "source", blending.source, readBlendFactor);
    readMember(node, "destination", blending.destination, readBlendFactor);
    readMember(node, "constant", blending.constant, readColor);
    return blending;
}

DepthTest readDepth(const JsonNode& node) {
    node.expectObject({"test", "write", "function"});
    DepthTest depth;
    readMember(node, "test", depth.test, readBool);
    readMember(node, "write", depth.write, readBool);
    readMember(node, "function", depth.function, readCompareFunction);
    return depth;
}

CubeCapture readCubeCapture(const JsonNode& node) {
    node.expectObject({"size", "center"});
    CubeCapture cube;
    readMember(node, "size", cube.size, [](const JsonNode& size) {
        return static_cast<std::uint32_t>(size.integer(1, kMaxCubeCaptureSize));
    });
    readMember(node, "center", cube.center, readVector<3>);
    return cube;
}

BumpMapping readBump(const JsonNode& node) {
    node.expectObject({"variant", "height", "sampler", "scale", "storage", "normalMapUvLength", "normalMap"});
    BumpMapping bump;
    readMember(node, "variant", bump.variant, [](const JsonNode& variant) {
        return variant.enumValue("bump variant", allBumpVariants(), bumpVariantName);
    });
    readMember(node, "height", bump.height, readTexture);
    readMember(node, "sampler", bump.sampler, readSampler);
    readMember(node, "scale", bump.scale, readNumber);
    readMember(node, "storage", bump.storage, [](const JsonNode& storage) {
        return storage.enumValue("bump storage", allBumpStorages(), bumpStorageName);
    });
    readMember(node, "normalMapUvLength", bump.normalMapUvLength, readNumber);
    readMember(node, "normalMap", bump.normalMap, readTexture);
    return bump;
}

DisplacementMapping readDisplacement(const JsonNode& node) {
    node.expectObject({"tessellationLevel", "height", "sampler", "scale"});
    DisplacementMapping displacement;
    readMember(node, "tessellationLevel", displacement.tessellationLevel, readInt);
    readMember(node, "height", displacement.height, readTexture);
    readMember(node, "sampler", displacement.sampler, readSampler);
    readMember(node, "scale", displacement.scale, readNumber);
    return displacement;
}

ExtraPass readPass(const JsonNode& node) {
    node.expectObject({"name", "primary", "target", "cube", "stages", "alphaTest", "blending"});
    ExtraPass pass;
    readMember(node, "name", pass.name, [](const JsonNode& name) { return name.string(); });
    readMember(node, "primary", pass.primary, readPrimary);
    readMember(node, "target", pass.target, [](const JsonNode& target) {
        return target.enumValue("pass target", allPassTargets(), passTargetName);
    });
    readMember(node, "cube", pass.cube, readCubeCapture);
    readMember(node, "stages", pass.stages, readStages);
    readMember(node, "alphaTest", pass.alphaTest, readAlphaTest);
    readMember(node, "blending", pass.blending, readBlending);
    return pass;
}

} // namespace

Technique techniqueFromJson(const JsonNode& document) {
    document.expectObject({"name", "primary", "material", "alphaTest", "blending", "depth", "cull",
                           "valueRange", "light", "lightModel", "stages", "passes", "bump", "displacement"});
    Technique technique;
    readMember(document, "name", technique.name, [](const JsonNode& name) { return name.string(); });
    readMember(document, "primary", technique.primary, readPrimary);
    readMember(document, "material", technique.material, readMaterial);
    readMember(document, "alphaTest", technique.alphaTest, readAlphaTest);
    readMember(document, "blending", technique.blending, readBlending);
    readMember(document, "depth", technique.depth, readDepth);
    readMember(document, "cull", technique.cull, [](const JsonNode& cull) {
        return cull.enumValue("cull mode", allCullModes(), cullModeName);
    });
    readMember(document, "valueRange", technique.valueRange, [](const JsonNode& range) {
        return range.enumValue("value range", allValueRanges(), valueRangeName);
    });
    if (std::optional<JsonNode> light = document.member("light")) technique.light = readLight(*light);
    readMember(document, "lightModel", technique.lightModel, readLightModel);
    readMember(document, "stages", technique.stages, readStages);
    readMember(document, "bump", technique.bump, readBump);
    readMember(document, "displacement", technique.displacement, readDisplacement);
    if (std::optional<JsonNode> passes = document.member("passes"))
        for (const JsonNode& pass :
             passes->elements(0, std::numeric_limits<std::size_t>::max(), "an array of passes"))
            technique.passes.push_back(readPass(pass));
    return technique;
}

} // namespace texgraph
