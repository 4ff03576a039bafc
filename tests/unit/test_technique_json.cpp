// Technique JSON: what is written reads back equal, every example under samples/techniques parses, omitted
// fields take technique.hpp's defaults, and every mistake is reported with the file and the JSON path.
#include "texgraph/error.hpp"
#include "texgraph/technique_json.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace {

using namespace texgraph;

// The message parseTechnique throws for `json` (named wall.json), or "no error".
std::string errorOf(std::string_view json) {
    try {
        parseTechnique(json, "wall.json");
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

Stage fileStage() {
    Stage stage;
    stage.texture =
        TextureSource{.kind = TextureSource::Kind::File,
                      .path = "textures/wall.png",
                      .baseFormat = BaseFormat::LuminanceAlpha,
                      .colorSpace = ColorSpace::Linear,
                      .mipmaps = false,
                      .mipOptions = {.alpha = MipAlpha::PreserveCoverage, .coverageCutoff = 0.3f}};
    stage.sampler = SamplerDesc{.magFilter = Filter::Nearest,
                                .minFilter = Filter::Nearest,
                                .mipMode = MipMode::Nearest,
                                .maxAnisotropy = 4.5f,
                                .lodBias = -0.1f,
                                .minLod = 1.0f,
                                .maxLod = 7.3f,
                                .wrapU = Wrap::MirroredRepeat,
                                .wrapV = Wrap::ClampToEdge,
                                .wrapW = Wrap::ClampToBorder,
                                .borderColor = {0.1f, 0.2f, 0.3f, 0.4f}};
    stage.texCoord = TexCoordDesc{.source = TexCoordSource::EyeLinear,
                                  .evaluation = Evaluation::PerVertex,
                                  .planes = {glm::vec4(0.5f, 0, 0, 0.25f), glm::vec4(0, 2, 0, 0),
                                             glm::vec4(0, 0, 1, 0), glm::vec4(0.1f)},
                                  .eyePlaneModelView =
                                      glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0.8f, 0.6f, 0),
                                                glm::vec4(0, -0.6f, 0.8f, 0), glm::vec4(0.3f, -2, -5, 1))};
    stage.textureMatrix = textureMatrixFrom({0.1f, 0.2f}, {3.0f, 0.5f}, 33.3f);
    stage.mode = EnvMode::Combine;
    stage.combine.rgb = CombineChannel{
        .function = CombineFunction::Dot3Rgba,
        .sources = {CombineSource{SourceKind::TextureUnit, 2}, CombineSource{SourceKind::Constant},
                    CombineSource{SourceKind::PrimaryColor}},
        .operands = {Operand::OneMinusSrcColor, Operand::SrcAlpha, Operand::OneMinusSrcAlpha},
        .scale = 4};
    stage.combine.alpha = CombineChannel{
        .function = CombineFunction::Subtract,
        .sources = {CombineSource{SourceKind::Previous}, CombineSource{SourceKind::TextureUnit, 1},
                    CombineSource{SourceKind::Texture}},
        .operands = {Operand::OneMinusSrcAlpha, Operand::OneMinusSrcAlpha, Operand::OneMinusSrcAlpha},
        .scale = 2};
    stage.constant = glm::vec4(0.9f, 0.8f, 0.7f, 0.6f);
    return stage;
}

Stage proceduralStage() {
    Stage stage;
    stage.texture.procedural = ProceduralTexture{.kind = ProceduralKind::Noise,
                                                 .size = 64,
                                                 .cells = 3,
                                                 .colorA = glm::vec4(0.25f, 0.5f, 0.75f, 0.125f),
                                                 .colorB = glm::vec4(0.3f, 0.6f, 0.9f, 0.7f),
                                                 .seed = 4000000000u}; // beyond int32
    // glTexGen per coordinate: s and r generated, t and q from UV1.
    stage.texCoord.source = TexCoordSource::Uv1;
    stage.texCoord.perCoordinate = {TexGenMode::ObjectLinear, TexGenMode::Off, TexGenMode::ReflectionMap,
                                    TexGenMode::Off};
    return stage;
}

Stage passStage(const std::string& pass) {
    Stage stage;
    stage.texture.kind = TextureSource::Kind::Pass;
    stage.texture.pass = pass;
    return stage;
}

// Every field differs from its default, so a field the writer or reader forgot fails the round trip.
Technique everyFieldNonDefault() {
    Technique technique;
    technique.name = "everything \"quoted\"";
    technique.primary = PrimaryColor::LightingPerPixel; // per pixel: the technique bumps
    technique.bump = {
        .variant = BumpVariant::NormalMap,
        .height = {.kind = TextureSource::Kind::File, .path = "height.exr", .colorSpace = ColorSpace::Linear},
        .sampler = SamplerDesc::nearest(Wrap::MirroredRepeat),
        .scale = 0.125f,
        .storage = BumpStorage::Rg8,
        .normalMapUvLength = 3.5f,
        .normalMap = {
            .kind = TextureSource::Kind::File, .path = "normals.png", .colorSpace = ColorSpace::Linear}};
    technique.displacement = {.tessellationLevel = 12,
                              .height = {.kind = TextureSource::Kind::File,
                                         .path = "displace.exr",
                                         .colorSpace = ColorSpace::Linear},
                              .sampler = SamplerDesc::nearest(Wrap::ClampToEdge),
                              .scale = 0.0625f};
    technique.material = Material{.diffuse = glm::vec4(0.5f, 0.25f, 0.1f, 0.75f),
                                  .specular = glm::vec3(0.1f, 0.2f, 0.3f),
                                  .shininess = 7.5f,
                                  .colorMaterial = true};
    technique.cull = CullMode::Front;
    technique.valueRange = ValueRange::Unbounded;
    technique.light = Light{.position = glm::vec4(1.5f, -2.0f, 3.0f, 1.0f),
                            .diffuse = glm::vec3(0.9f, 0.8f, 0.7f),
                            .specular = glm::vec3(0.5f, 0.6f, 0.7f),
                            .ambient = glm::vec3(0.05f, 0.1f, 0.15f)};
    technique.lightModel.twoSide = true;
    technique.alphaTest = AlphaTest{.function = CompareFunction::GreaterOrEqual,
                                    .reference = 0.3f,
                                    .alphaToCoverage = true,
                                    .sharpenCoverage = true};
    technique.blending =
        Blending{.enable = true, .source = BlendFactor::One, .destination = BlendFactor::OneMinusDstColor};
    technique.depth = DepthTest{.test = false, .write = false, .function = CompareFunction::Greater};
    Stage environment;
    environment.texture = {.kind = TextureSource::Kind::Environment,
                           .path = "venice.hdr",
                           .environment = {.map = EnvironmentMapKind::DualParaboloid,
                                           .layer = 1,
                                           .from = EnvironmentOrigin::Equirectangular,
                                           .size = 64},
                           .colorSpace = ColorSpace::Linear};
    technique.stages = {fileStage(), proceduralStage(), passStage("reads p1"), environment};
    technique.passes = {
        ExtraPass{.name = "p1", .stages = {proceduralStage()}, .primary = PrimaryColor::VertexColor},
        ExtraPass{.name = "reads p1", .stages = {passStage("p1")}, .primary = PrimaryColor::LightingPerPixel},
        ExtraPass{.name = "overlay",
                  .stages = {proceduralStage()},
                  .target = PassTarget::Framebuffer,
                  .alphaTest = AlphaTest{.function = CompareFunction::Greater, .reference = 0.25f},
                  .blending = Blending{.enable = true,
                                       .source = BlendFactor::DstColor,
                                       .destination = BlendFactor::ConstantColor,
                                       .constant = glm::vec4(0.1f, 0.2f, 0.3f, 0.4f)}}};
    return technique;
}

// The test's own guard: it only proves something if the technique really leaves no field at its default.
void expectNoDefaultField(const Technique& technique) {
    const Technique defaults;
    EXPECT_NE(technique.name, defaults.name);
    EXPECT_NE(technique.primary, defaults.primary);
    const Material material;
    EXPECT_NE(technique.material.diffuse, material.diffuse);
    EXPECT_NE(technique.material.specular, material.specular);
    EXPECT_NE(technique.material.shininess, material.shininess);
    EXPECT_NE(technique.alphaTest.function, AlphaTest{}.function);
    EXPECT_NE(technique.alphaTest.reference, AlphaTest{}.reference);
    EXPECT_NE(technique.alphaTest.alphaToCoverage, AlphaTest{}.alphaToCoverage);
    EXPECT_NE(technique.alphaTest.sharpenCoverage, AlphaTest{}.sharpenCoverage);
    const BumpMapping bump;
    EXPECT_NE(technique.bump.variant, bump.variant);
    EXPECT_NE(technique.bump.height, bump.height);
    EXPECT_NE(technique.bump.sampler, bump.sampler);
    EXPECT_NE(technique.bump.scale, bump.scale);
    EXPECT_NE(technique.bump.storage, bump.storage);
    EXPECT_NE(technique.bump.normalMapUvLength, bump.normalMapUvLength);
    EXPECT_NE(technique.bump.normalMap, bump.normalMap);
    const DisplacementMapping displacement;
    EXPECT_NE(technique.displacement.tessellationLevel, displacement.tessellationLevel);
    EXPECT_NE(technique.displacement.height, displacement.height);
    EXPECT_NE(technique.displacement.sampler, displacement.sampler);
    EXPECT_NE(technique.displacement.scale, displacement.scale);
    EXPECT_NE(technique.blending.enable, Blending{}.enable);
    EXPECT_NE(technique.blending.source, Blending{}.source);
    EXPECT_NE(technique.blending.destination, Blending{}.destination);
    EXPECT_NE(technique.depth.test, DepthTest{}.test);
    EXPECT_NE(technique.depth.write, DepthTest{}.write);
    EXPECT_NE(technique.depth.function, DepthTest{}.function);
    EXPECT_NE(technique.passes[0].primary, ExtraPass{}.primary);
    EXPECT_NE(technique.material.colorMaterial, material.colorMaterial);
    EXPECT_NE(technique.cull, defaults.cull);
    EXPECT_NE(technique.valueRange, defaults.valueRange);
    ASSERT_TRUE(technique.light.has_value());
    EXPECT_NE(technique.light->position, Light{}.position);
    EXPECT_NE(technique.light->diffuse, Light{}.diffuse);
    EXPECT_NE(technique.light->specular, Light{}.specular);
    EXPECT_NE(technique.light->ambient, Light{}.ambient);
    EXPECT_NE(technique.lightModel.twoSide, LightModel{}.twoSide);
    const ExtraPass& overlay = technique.passes.back();
    EXPECT_NE(overlay.target, ExtraPass{}.target);
    EXPECT_NE(overlay.alphaTest, AlphaTest{});
    EXPECT_NE(overlay.blending.enable, Blending{}.enable);
    EXPECT_NE(overlay.blending.source, Blending{}.source);
    EXPECT_NE(overlay.blending.destination, Blending{}.destination);
    EXPECT_NE(overlay.blending.constant, Blending{}.constant);
    for (std::size_t i : {0u, 2u})
        EXPECT_NE(technique.stages[1].texCoord.perCoordinate[i], TexGenMode::Off) << "coordinate " << i;

    const Stage& file = technique.stages[0];
    const Stage stage;
    EXPECT_NE(file.texture.kind, stage.texture.kind);
    EXPECT_NE(file.texture.baseFormat, stage.texture.baseFormat);
    EXPECT_NE(file.texture.colorSpace, stage.texture.colorSpace);
    EXPECT_NE(file.texture.mipmaps, stage.texture.mipmaps);
    EXPECT_NE(file.texture.mipOptions.alpha, stage.texture.mipOptions.alpha);
    EXPECT_NE(file.texture.mipOptions.coverageCutoff, stage.texture.mipOptions.coverageCutoff);
    const SamplerDesc& sampler = file.sampler;
    EXPECT_NE(sampler.magFilter, stage.sampler.magFilter);
    EXPECT_NE(sampler.minFilter, stage.sampler.minFilter);
    EXPECT_NE(sampler.mipMode, stage.sampler.mipMode);
    EXPECT_NE(sampler.maxAnisotropy, stage.sampler.maxAnisotropy);
    EXPECT_NE(sampler.lodBias, stage.sampler.lodBias);
    EXPECT_NE(sampler.minLod, stage.sampler.minLod);
    EXPECT_NE(sampler.maxLod, stage.sampler.maxLod);
    EXPECT_NE(sampler.wrapU, stage.sampler.wrapU);
    EXPECT_NE(sampler.wrapV, stage.sampler.wrapV);
    EXPECT_NE(sampler.wrapW, stage.sampler.wrapW);
    EXPECT_NE(sampler.borderColor, stage.sampler.borderColor);
    EXPECT_NE(file.texCoord.source, stage.texCoord.source);
    EXPECT_NE(file.texCoord.evaluation, stage.texCoord.evaluation);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NE(file.texCoord.planes[i], stage.texCoord.planes[i]) << "plane " << i;
    EXPECT_NE(file.texCoord.eyePlaneModelView, stage.texCoord.eyePlaneModelView);
    EXPECT_NE(file.textureMatrix, stage.textureMatrix);
    EXPECT_NE(file.mode, stage.mode);
    for (const auto& [actual, standard] : {std::pair{file.combine.rgb, stage.combine.rgb},
                                           std::pair{file.combine.alpha, stage.combine.alpha}}) {
        EXPECT_NE(actual.function, standard.function);
        for (std::size_t i = 0; i < 3; ++i) {
            EXPECT_NE(actual.sources[i], standard.sources[i]) << "source " << i;
            EXPECT_NE(actual.operands[i], standard.operands[i]) << "operand " << i;
        }
        EXPECT_NE(actual.scale, standard.scale);
    }
    EXPECT_NE(file.constant, stage.constant);

    const ProceduralTexture& procedural = technique.stages[1].texture.procedural;
    EXPECT_NE(procedural.kind, stage.texture.procedural.kind);
    EXPECT_NE(procedural.size, stage.texture.procedural.size);
    EXPECT_NE(procedural.cells, stage.texture.procedural.cells);
    EXPECT_NE(procedural.colorA, stage.texture.procedural.colorA);
    EXPECT_NE(procedural.colorB, stage.texture.procedural.colorB);
    EXPECT_NE(procedural.seed, stage.texture.procedural.seed);
}

std::filesystem::path outputDir() {
    const auto dir = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "technique_json";
    std::filesystem::create_directories(dir);
    return dir;
}

std::vector<std::filesystem::path> exampleFiles() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST(TechniqueJson, WriteThenReadGivesEveryNonDefaultFieldBack) {
    const Technique original = everyFieldNonDefault();
    expectNoDefaultField(original);
    const auto file = outputDir() / "everything.json";
    writeTechniqueFile(file, original);
    const Technique read = readTechniqueFile(file);
    EXPECT_TRUE(read == original) << serializeTechnique(read);
    EXPECT_EQ(serializeTechnique(read), serializeTechnique(original));
}

TEST(TechniqueJson, SerializationIsStable) {
    const std::string text = serializeTechnique(everyFieldNonDefault());
    EXPECT_EQ(serializeTechnique(parseTechnique(text, "everything.json")), text);
    EXPECT_NE(text.find("\"maxAnisotropy\": 4.5,"), std::string::npos) << text;
    EXPECT_NE(text.find("\"lodBias\": -0.1,"), std::string::npos) << "shortest float spelling\n" << text;
}

TEST(TechniqueJson, WriteRefusesATechniqueThatCannotBeReadBack) {
    Technique technique = everyFieldNonDefault();
    technique.stages[0].combine.rgb.scale = 3;
    const auto file = outputDir() / "invalid.json";
    std::filesystem::remove(file);
    EXPECT_THROW(writeTechniqueFile(file, technique), Error);
    EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(TechniqueJson, EveryExampleParsesAndRoundTrips) {
    const std::vector<std::filesystem::path> files = exampleFiles();
    EXPECT_GE(files.size(), 30u) << "samples/techniques holds one example per feature";
    for (const std::filesystem::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        Technique technique;
        ASSERT_NO_THROW(technique = readTechniqueFile(file));
        if (!technique.name.empty()) EXPECT_EQ(technique.name, file.stem().string());
        EXPECT_TRUE(parseTechnique(serializeTechnique(technique), file.string()) == technique);
    }
}

TEST(TechniqueJson, FileTexturePathsStayAsWrittenAndAreNotOpened) {
    const Technique technique =
        readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) / "file_textures.json");
    ASSERT_EQ(technique.stages.size(), 2u);
    EXPECT_EQ(technique.stages[0].texture.kind, TextureSource::Kind::File);
    EXPECT_EQ(technique.stages[0].texture.path, "textures/wall_albedo.png");
    EXPECT_EQ(technique.stages[1].texture.path, "textures/wall_occlusion.png");
}

TEST(TechniqueJson, ExtraPassExampleIsABPlusCD) {
    const Technique technique = readTechniqueFile(std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR) /
                                                  "extra_pass_ab_plus_cd.json");
    ASSERT_EQ(technique.stages.size(), 3u);
    EXPECT_EQ(technique.stages[1].mode, EnvMode::Modulate);
    EXPECT_EQ(technique.stages[2].mode, EnvMode::Add);
    EXPECT_EQ(technique.stages[2].texture.kind, TextureSource::Kind::Pass);
    EXPECT_EQ(technique.stages[2].texture.pass, "cd");
    ASSERT_EQ(technique.passes.size(), 1u);
    ASSERT_EQ(technique.passes[0].stages.size(), 2u);
    EXPECT_EQ(technique.passes[0].stages[1].mode, EnvMode::Modulate);
}

// The alpha-mapping keys: a FOLIAGE texture, coverage-preserving mips with their cutoff, alpha-to-coverage.
TEST(TechniqueJson, AlphaMappingKeysReadAndRoundTrip) {
    const auto examples = std::filesystem::path(TEXGRAPH_TECHNIQUE_EXAMPLES_DIR);
    const Technique mips = readTechniqueFile(examples / "alpha_test_coverage_mips.json");
    ASSERT_EQ(mips.stages.size(), 1u);
    EXPECT_EQ(mips.stages[0].texture.procedural.kind, ProceduralKind::Foliage);
    EXPECT_EQ(mips.stages[0].texture.mipOptions.alpha, MipAlpha::PreserveCoverage);
    EXPECT_EQ(mips.stages[0].texture.mipOptions.coverageCutoff, 0.5f);
    EXPECT_FALSE(mips.alphaTest.alphaToCoverage);
    const Technique coverage = readTechniqueFile(examples / "alpha_to_coverage.json");
    EXPECT_TRUE(coverage.alphaTest.alphaToCoverage);
    EXPECT_EQ(coverage.stages.at(0).texture.mipOptions, MipOptions{}) << "plain mips by default";

    const std::string text = serializeTechnique(mips);
    EXPECT_NE(text.find("\"mipAlpha\": \"PRESERVE_COVERAGE\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"kind\": \"FOLIAGE\""), std::string::npos) << text;
    EXPECT_NE(serializeTechnique(coverage).find("\"alphaToCoverage\": true"), std::string::npos);
    EXPECT_TRUE(parseTechnique(text, "mips.json") == mips);
}

TEST(TechniqueJson, MinimalTechniqueTakesEveryDefault) {
    EXPECT_TRUE(parseTechnique(R"({"stages":[{}]})", "minimal.json") == Technique{.stages = {Stage{}}});
    EXPECT_TRUE(parseTechnique("{}", "empty.json") == Technique{});
}

TEST(TechniqueJson, OmittedFieldsKeepTheirDefaults) {
    const Technique technique = parseTechnique(
        R"({"stages":[{"sampler":{"wrap":"CLAMP_TO_EDGE","wrapV":"REPEAT"},"constant":[1,0,0],
            "combine":{"alpha":{"function":"ADD"}},"texCoord":{"planes":[[0,0,1,0]]}}]})",
        "partial.json");
    const Stage& stage = technique.stages.at(0);
    EXPECT_EQ(stage.sampler.wrapU, Wrap::ClampToEdge);
    EXPECT_EQ(stage.sampler.wrapV, Wrap::Repeat) << "a per-axis key overrides \"wrap\"";
    EXPECT_EQ(stage.sampler.wrapW, Wrap::ClampToEdge);
    EXPECT_EQ(stage.sampler.magFilter, SamplerDesc{}.magFilter);
    EXPECT_EQ(stage.constant, glm::vec4(1, 0, 0, 1)) << "an RGB colour is opaque";
    EXPECT_EQ(stage.combine.alpha.function, CombineFunction::Add);
    EXPECT_TRUE(stage.combine.alpha.operands == Combine{}.alpha.operands) << "alpha keeps SRC_ALPHA operands";
    EXPECT_EQ(stage.texCoord.planes[0], glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(stage.texCoord.planes[1], TexCoordDesc{}.planes[1]);
}

TEST(TechniqueJson, TextureMatrixObjectEqualsTextureMatrixFrom) {
    const Technique technique = parseTechnique(
        R"({"stages":[{"textureMatrix":{"offset":[0.25,-0.5],"scale":[2,3],"rotate":30}},
                      {"textureMatrix":{"rotate":90}},
                      {"textureMatrix":[2,0,0,0, 0,1,0,0, 0,0,1,0, 0.5,0,0,1]}]})",
        "matrix.json");
    EXPECT_EQ(technique.stages[0].textureMatrix, textureMatrixFrom({0.25f, -0.5f}, {2.0f, 3.0f}, 30.0f));
    EXPECT_EQ(technique.stages[1].textureMatrix, textureMatrixFrom({0.0f, 0.0f}, {1.0f, 1.0f}, 90.0f));
    const glm::mat4 columnMajor = technique.stages[2].textureMatrix;
    EXPECT_EQ(columnMajor[0][0], 2.0f);
    EXPECT_EQ(columnMajor[3][0], 0.5f) << "elements 12..14 are the translation column";
}

TEST(TechniqueJsonTextureMatrix, RotatesAndScalesAboutTheCentre) {
    auto apply = [](const glm::mat4& matrix, float u, float v) {
        return glm::vec2(matrix * glm::vec4(u, v, 0, 1));
    };
    const glm::mat4 rotate = textureMatrixFrom({0, 0}, {1, 1}, 90);
    EXPECT_NEAR(glm::distance(apply(rotate, 0.5f, 0.5f), glm::vec2(0.5f, 0.5f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(apply(rotate, 1.0f, 0.5f), glm::vec2(0.5f, 1.0f)), 0.0f, 1e-6f);
    const glm::mat4 scale = textureMatrixFrom({0, 0}, {2, 4}, 0);
    EXPECT_NEAR(glm::distance(apply(scale, 0.5f, 0.5f), glm::vec2(0.5f, 0.5f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(apply(scale, 0.75f, 0.75f), glm::vec2(1.0f, 1.5f)), 0.0f, 1e-6f);
    const glm::mat4 offset = textureMatrixFrom({0.25f, -0.5f}, {2, 2}, 0);
    EXPECT_NEAR(glm::distance(apply(offset, 0.5f, 0.5f), glm::vec2(0.75f, 0.0f)), 0.0f, 1e-6f);
    EXPECT_EQ(textureMatrixFrom({0, 0}, {1, 1}, 0), glm::mat4(1.0f));
}

TEST(TechniqueJsonErrors, UnknownFunctionListsTheNames) {
    EXPECT_EQ(
        errorOf(R"({"stages":[{},{},{"mode":"COMBINE","combine":{"rgb":{"function":"MODULTE"}}}]})"),
        "wall.json: stages[2].combine.rgb.function: unknown function \"MODULTE\" (expected one of REPLACE, "
        "MODULATE, ADD, ADD_SIGNED, INTERPOLATE, SUBTRACT, DOT3_RGB, DOT3_RGBA, METALLIC_ROUGHNESS, "
        "SPECULAR_METALLIC_ROUGHNESS, TRANSMITTED_METALLIC_ROUGHNESS, SHEEN, CLEARCOAT)");
}

TEST(TechniqueJsonErrors, AlphaMappingValuesAreChecked) {
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"mipAlpha":"COVERAGE"}}]})"),
              "wall.json: stages[0].texture.mipAlpha: unknown mip alpha \"COVERAGE\" (expected one of PLAIN, "
              "PRESERVE_COVERAGE)");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"coverageCutoff":1.5}}]})"),
              "wall.json: stages[0].texture.coverageCutoff: must be in [0, 1], got 1.5");
    EXPECT_EQ(errorOf(R"({"alphaTest":{"alphaToCoverage":"yes"}})"),
              "wall.json: alphaTest.alphaToCoverage: expected a boolean, got a string");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"procedural":{"kind":"TREE"}}}]})"),
              "wall.json: stages[0].texture.procedural.kind: unknown procedural kind \"TREE\" (expected one "
              "of CHECKER, BRICKS, NOISE, FOLIAGE, SINE_BUMPS)");
}

TEST(TechniqueJsonErrors, WrongTypeNamesBothTypes) {
    EXPECT_EQ(errorOf(R"({"stages":[{"sampler":{"maxAnisotropy":"4"}}]})"),
              "wall.json: stages[0].sampler.maxAnisotropy: expected a number, got a string");
    EXPECT_EQ(errorOf(R"({"depth":{"write":1}})"),
              "wall.json: depth.write: expected a boolean, got a number");
    EXPECT_EQ(errorOf(R"({"stages":{}})"),
              "wall.json: stages: expected an array of at most 32 stages, got an object");
    EXPECT_EQ(errorOf(R"([])"), "wall.json: expected an object, got an array");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"procedural":{"cells":2.5}}}]})"),
              "wall.json: stages[0].texture.procedural.cells: expected an integer, got 2.5");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"procedural":{"seed":-1}}}]})"),
              "wall.json: stages[0].texture.procedural.seed: must be in [0, 4294967295], got -1");
}

TEST(TechniqueJsonErrors, UnknownKeyIsAnError) {
    EXPECT_EQ(errorOf(R"({"stages":[{},{"texure":{}}]})"), "wall.json: stages[1]: unknown key \"texure\"");
    EXPECT_EQ(errorOf(R"({"stage":[{}]})"), "wall.json: unknown key \"stage\"");
    EXPECT_EQ(errorOf(R"({"passes":[{"name":"p","stages":[{"sampler":{"wrapX":"REPEAT"}}]}]})"),
              "wall.json: passes[0].stages[0].sampler: unknown key \"wrapX\"");
}

TEST(TechniqueJsonErrors, MalformedJsonGivesLineAndColumn) {
    const std::string error = errorOf("{\n  \"stages\": [\n    {\"mode\": }\n  ]\n}\n");
    EXPECT_EQ(error.rfind("wall.json:3:14: syntax error: ", 0), 0u) << error;
    EXPECT_NE(error.find("unexpected '}'"), std::string::npos) << error;
    EXPECT_EQ(errorOf("{\"stages\": [{}] x").rfind("wall.json:1:17: syntax error: ", 0), 0u)
        << errorOf("{\"stages\": [{}] x");
    EXPECT_EQ(errorOf("{\n").rfind("wall.json:2:1: syntax error: ", 0), 0u) << errorOf("{\n");
    EXPECT_EQ(errorOf(R"({"stages":[{"constant":[1e999,0,0]}]})"),
              "wall.json: invalid JSON: number overflow parsing '1e999'");
}

TEST(TechniqueJsonErrors, FixedFunctionStateIsChecked) {
    EXPECT_EQ(errorOf(R"({"cull":"BOTH"})"),
              "wall.json: cull: unknown cull mode \"BOTH\" (expected one of NONE, BACK, FRONT)");
    EXPECT_EQ(errorOf(R"({"cull":"NONE","lightModel":{"twoSide":true}})"), "no error");
    EXPECT_EQ(errorOf(R"({"lightModel":{"twoSided":true}})"),
              "wall.json: lightModel: unknown key \"twoSided\"");
    EXPECT_EQ(
        errorOf(R"({"light":{"position":[0,0,1,0.5]}})"),
        "wall.json: light.position: w must be 0 (a direction towards the light) or 1 (a position), got 0.5");
    EXPECT_EQ(errorOf(R"({"light":{"position":[0,0,0,0]}})"),
              "wall.json: light.position: a direction towards the light needs a length");
    EXPECT_EQ(errorOf(R"({"light":{"diffuse":[1,1]}})").rfind("wall.json: light.diffuse: ", 0), 0u)
        << errorOf(R"({"light":{"diffuse":[1,1]}})");
    EXPECT_EQ(errorOf(R"({"material":{"colorMaterial":1}})"),
              "wall.json: material.colorMaterial: expected a boolean, got a number");
}

TEST(TechniqueJsonErrors, TexgenPerCoordinateIsChecked) {
    EXPECT_EQ(errorOf(R"({"stages":[{"texCoord":{"generate":{"s":"OBJECT_LINEAR","q":"EYE_LINEAR"}}}]})"),
              "no error");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"texCoord":{"generate":{"r":"SPHERE_MAP"}}}]})"),
        "wall.json: stages[0].texCoord.generate.r: SPHERE_MAP does not generate r (SPHERE_MAP: s and t; "
        "REFLECTION_MAP and NORMAL_MAP: s, t and r)");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"texCoord":{"generate":{"q":"NORMAL_MAP"}}}]})"),
        "wall.json: stages[0].texCoord.generate.q: NORMAL_MAP does not generate q (SPHERE_MAP: s and t; "
        "REFLECTION_MAP and NORMAL_MAP: s, t and r)");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"texCoord":{"source":"SPHERE_MAP","generate":{"s":"OBJECT_LINEAR"}}}]})"),
        "wall.json: stages[0].texCoord.source: must be a UV set with texgen per coordinate (the "
        "coordinates left OFF come from it), got SPHERE_MAP");
    EXPECT_EQ(errorOf(R"({"stages":[{"texCoord":{"generate":{"u":"OBJECT_LINEAR"}}}]})"),
              "wall.json: stages[0].texCoord.generate: unknown key \"u\"");
}

TEST(TechniqueJsonErrors, OnlyFramebufferPassesHaveTheirOwnTestAndBlending) {
    EXPECT_EQ(
        errorOf(R"({"passes":[{"name":"p","stages":[{}],"alphaTest":{"function":"LESS"}}]})"),
        "wall.json: passes[0].alphaTest: only a FRAMEBUFFER pass has an alpha test of its own (this pass "
        "is SAME_FRAGMENT)");
    EXPECT_EQ(
        errorOf(R"({"passes":[{"name":"p","target":"CUBE_MAP","stages":[{}],"blending":{"enable":true}}]})"),
        "wall.json: passes[0].blending: only a FRAMEBUFFER pass has blending of its own (this pass is "
        "CUBE_MAP)");
    EXPECT_EQ(errorOf(R"({"passes":[{"name":"f","target":"FRAMEBUFFER","stages":[{}],
                         "alphaTest":{"function":"LESS","reference":2}}]})"),
              "wall.json: passes[0].alphaTest.reference: must be in [0, 1], got 2");
    EXPECT_EQ(
        errorOf(R"({"passes":[{"name":"f","target":"FRAMEBUFFER","stages":[{}],
                         "alphaTest":{"alphaToCoverage":true}}]})"),
        "wall.json: passes[0].alphaTest: alpha to coverage belongs to the technique's own alpha test, not "
        "a FRAMEBUFFER pass's");
    EXPECT_EQ(
        errorOf(
            R"({"stages":[{"texture":{"pass":"f"}}],"passes":[{"name":"f","target":"FRAMEBUFFER","stages":[{}]}]})"),
        "wall.json: stages[0].texture.pass: pass \"f\" is a FRAMEBUFFER pass: it draws into the output "
        "and has no result a stage can read");
    EXPECT_EQ(errorOf(R"({"passes":[{"name":"f","target":"FRAMEBUFFER","stages":[{}],
                         "blending":{"enable":true,"source":"DST_COLOR","destination":"ZERO"}}]})"),
              "no error");
}

TEST(TechniqueJsonErrors, ScaleMustBeOneTwoOrFour) {
    EXPECT_EQ(errorOf(R"({"stages":[{"combine":{"rgb":{"scale":3}}}]})"),
              "wall.json: stages[0].combine.rgb.scale: must be 1, 2 or 4, got 3");
    EXPECT_EQ(errorOf(R"({"stages":[{"combine":{"alpha":{"scale":4},"rgb":{"scale":2}}}]})"), "no error");
}

TEST(TechniqueJsonErrors, AlphaOperandsAreAlphaOnly) {
    EXPECT_EQ(
        errorOf(R"({"stages":[{"combine":{"alpha":{"operands":["SRC_ALPHA","SRC_COLOR","SRC_ALPHA"]}}}]})"),
        "wall.json: stages[0].combine.alpha.operands[1]: an alpha operand must be SRC_ALPHA or "
        "ONE_MINUS_SRC_ALPHA, got SRC_COLOR");
    EXPECT_EQ(
        errorOf(
            R"({"stages":[{"combine":{"rgb":{"operands":["SRC_COLOR","SRC_ALPHA","ONE_MINUS_SRC_COLOR"]}}}]})"),
        "no error");
}

TEST(TechniqueJsonErrors, TextureUnitMustNameAStageOfItsChain) {
    EXPECT_EQ(
        errorOf(R"({"stages":[{},{"combine":{"rgb":{"sources":["TEXTURE","TEXTURE5","CONSTANT"]}}}]})"),
        "wall.json: stages[1].combine.rgb.sources[1]: TEXTURE5 names stage 5, but this chain has 2 stages");
    EXPECT_EQ(
        errorOf(R"({"stages":[{},{"combine":{"alpha":{"sources":["TEXTURE1","TEXTURE0","CONSTANT"]}}}]})"),
        "no error");
    // An extra pass is its own chain.
    EXPECT_EQ(
        errorOf(
            R"({"stages":[{},{}],"passes":[{"name":"p","stages":[{"combine":{"rgb":{"sources":["TEXTURE1","PREVIOUS","CONSTANT"]}}}]}]})"),
        "wall.json: passes[0].stages[0].combine.rgb.sources[0]: TEXTURE1 names stage 1, but this chain has 1 "
        "stage");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"combine":{"rgb":{"sources":["TEXTURE32","PREVIOUS","CONSTANT"]}}}]})"),
        "wall.json: stages[0].combine.rgb.sources[0]: unknown source \"TEXTURE32\" (expected one of TEXTURE, "
        "TEXTURE0..TEXTURE31, CONSTANT, PRIMARY_COLOR, PREVIOUS)");
}

TEST(TechniqueJsonErrors, PassTextureMustNameAnExtraPass) {
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"pass":"cdx"}}],"passes":[{"name":"cd","stages":[{}]}]})"),
              "wall.json: stages[0].texture.pass: unknown pass \"cdx\" (extra passes: cd)");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"pass":"cd"}}]})"),
              "wall.json: stages[0].texture.pass: unknown pass \"cd\" (there are no extra passes)");
    EXPECT_EQ(errorOf(R"({"passes":[{"name":"cd"},{"name":"cd"}]})"),
              "wall.json: passes[1].name: duplicate pass name \"cd\" (also passes[0])");
}

TEST(TechniqueJsonErrors, CycleBetweenPassesIsReportedByName) {
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"pass":"a"}}],"passes":[
                            {"name":"a","stages":[{},{"texture":{"pass":"b"}}]},
                            {"name":"b","stages":[{"texture":{"pass":"a"}}]}]})"),
              "wall.json: passes: cycle between extra passes: a -> b -> a");
    EXPECT_EQ(errorOf(R"({"passes":[{"name":"self","stages":[{"texture":{"pass":"self"}}]}]})"),
              "wall.json: passes: cycle between extra passes: self -> self");
    EXPECT_EQ(errorOf(R"({"passes":[{"name":"entry","stages":[{"texture":{"pass":"x"}}]},
                                    {"name":"x","stages":[{"texture":{"pass":"y"}}]},
                                    {"name":"y","stages":[{"texture":{"pass":"x"}}]}]})"),
              "wall.json: passes: cycle between extra passes: x -> y -> x");
    // Two passes reading the same third one is a diamond, not a cycle.
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"pass":"l"}},{"texture":{"pass":"r"}}],"passes":[
                            {"name":"l","stages":[{"texture":{"pass":"base"}}]},
                            {"name":"r","stages":[{"texture":{"pass":"base"}}]},
                            {"name":"base","stages":[{}]}]})"),
              "no error");
}

TEST(TechniqueJsonErrors, Dot3IsNotAnAlphaFunction) {
    EXPECT_EQ(
        errorOf(R"({"stages":[{"mode":"COMBINE","combine":{"alpha":{"function":"DOT3_RGB"}}}]})"),
        "wall.json: stages[0].combine.alpha.function: DOT3_RGB is an RGB function only; COMBINE_ALPHA has "
        "no DOT3");
    EXPECT_EQ(errorOf(R"({"stages":[{"mode":"COMBINE","combine":{"rgb":{"function":"DOT3_RGBA"}}}]})"),
              "no error");
}

// The glTF material's lit colour reads from JSON like every function, and lights RGB only.
TEST(TechniqueJsonErrors, MetallicRoughnessIsAnRgbFunction) {
    EXPECT_EQ(errorOf(R"({"stages":[{},{"mode":"COMBINE","combine":{"rgb":{"function":"METALLIC_ROUGHNESS",
                            "sources":["PREVIOUS","TEXTURE","CONSTANT"]}}}]})"),
              "no error");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"mode":"COMBINE","combine":{"alpha":{"function":"METALLIC_ROUGHNESS"}}}]})"),
        "wall.json: stages[0].combine.alpha.function: METALLIC_ROUGHNESS is an RGB function only: it lights "
        "a "
        "colour, and alpha is not one");
}

TEST(TechniqueJsonErrors, ValuesOutOfRange) {
    EXPECT_EQ(errorOf(R"({"stages":[{"sampler":{"maxAnisotropy":32}}]})"),
              "wall.json: stages[0].sampler.maxAnisotropy: must be in [1, 16], got 32");
    EXPECT_EQ(errorOf(R"({"stages":[{"sampler":{"maxAnisotropy":0.5}}]})"),
              "wall.json: stages[0].sampler.maxAnisotropy: must be in [1, 16], got 0.5");
    EXPECT_EQ(errorOf(R"({"alphaTest":{"reference":1.5}})"),
              "wall.json: alphaTest.reference: must be in [0, 1], got 1.5");
    EXPECT_EQ(errorOf(R"({"stages":[{"constant":[1e300,0,0]}]})"),
              "wall.json: stages[0].constant[0]: number out of range: 1e+300");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"procedural":{"size":0}}}]})"),
              "wall.json: stages[0].texture.procedural.size: must be at least 1, got 0");
}

TEST(TechniqueJsonErrors, SharpenedCoverageNeedsCoverageAndARisingTest) {
    EXPECT_EQ(errorOf(R"({"alphaTest":{"function":"GREATER","reference":0.5,"sharpenCoverage":true}})"),
              "wall.json: alphaTest.sharpenCoverage: needs alphaToCoverage: it shapes the coverage");
    EXPECT_EQ(
        errorOf(R"({"alphaTest":{"function":"LESS","alphaToCoverage":true,"sharpenCoverage":true}})"),
        "wall.json: alphaTest.sharpenCoverage: needs function GREATER or GEQUAL: the edge it antialiases "
        "is where alpha rises past the reference");
    EXPECT_EQ(errorOf(R"({"alphaTest":{"function":"GEQUAL","alphaToCoverage":true,"sharpenCoverage":true}})"),
              "no error");
}

TEST(TechniqueJsonErrors, BumpMappingNeedsPerPixelLightingAndSoundNumbers) {
    EXPECT_EQ(
        errorOf(R"({"primary":"LIGHTING_PER_VERTEX","bump":{"variant":"PRECOMPUTED"}})"),
        "wall.json: primary: LIGHTING_PER_VERTEX lights at the vertices, where a bump map has no effect: use "
        "a per-pixel primary with bump mapping");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"texture":{"environment":{"map":"DUAL_PARABOLOID","layer":2}}}]})"),
        "wall.json: stages[0].texture.environment.layer: must be in [0, 1] for a DUAL_PARABOLOID map, got 2");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"environment":{"from":"CUBE_FACES"}}}]})"),
              "wall.json: stages[0].texture.environment.path: must name the folder to make the map from");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"environment":{"size":0}}}]})"),
              "wall.json: stages[0].texture.environment.size: must be in [1, 4096], got 0");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"texture":{"environment":{"map":"MIRROR"}}}]})"),
        "wall.json: stages[0].texture.environment.map: unknown environment map \"MIRROR\" (expected one of "
        "CUBE, SPHERE, LAT_LONG, DUAL_PARABOLOID)");
    EXPECT_EQ(errorOf(R"({"displacement":{"tessellationLevel":65}})"),
              "wall.json: displacement.tessellationLevel: must be in [0, 64], got 65");
    EXPECT_EQ(errorOf(R"({"displacement":{"tessellationLevel":4,"height":{"pass":"p"}}})"),
              "wall.json: displacement.height: must be a file or a procedural texture, not a pass");
    EXPECT_EQ(errorOf(R"({"displacement":{"level":4}})"), "wall.json: displacement: unknown key \"level\"");
    EXPECT_EQ(errorOf(R"({"bump":{"variant":"SUPPLIED_NORMAL_MAP","normalMap":{"pass":"p"}}})"),
              "wall.json: bump.normalMap: must be a file or a procedural texture, not a pass");
    EXPECT_EQ(errorOf(R"({"bump":{"variant":"BLINN"}})"),
              "wall.json: bump.variant: unknown bump variant \"BLINN\" (expected one of NONE, PRECOMPUTED, "
              "FORWARD_DIFFERENCE, CENTRAL_DIFFERENCE, NORMAL_MAP, SUPPLIED_NORMAL_MAP)");
    EXPECT_EQ(errorOf(R"({"bump":{"variant":"NORMAL_MAP","normalMapUvLength":0}})"),
              "wall.json: bump.normalMapUvLength: must be a positive number, got 0");
    EXPECT_EQ(errorOf(R"({"bump":{"variant":"NORMAL_MAP","storage":"RG4"}})"),
              "wall.json: bump.storage: unknown bump storage \"RG4\" (expected one of RG8, RG16F, RG32F)");
    EXPECT_EQ(errorOf(R"({"primary":"SURFACE_NORMAL","bump":{"variant":"CENTRAL_DIFFERENCE","scale":0.5}})"),
              "no error");
}

TEST(TechniqueJsonErrors, ColoursVectorsAndMatricesHaveTheirSizes) {
    EXPECT_EQ(errorOf(R"({"stages":[{"constant":[1,2,3,4,5]}]})"),
              "wall.json: stages[0].constant: expected an array of 3 or 4 numbers, got 5 elements");
    EXPECT_EQ(errorOf(R"({"stages":[{"constant":[1,"x",3]}]})"),
              "wall.json: stages[0].constant[1]: expected a number, got a string");
    EXPECT_EQ(errorOf(R"({"material":{"specular":[1,1,1,1]}})"),
              "wall.json: material.specular: expected an array of 3 numbers, got 4 elements");
    EXPECT_EQ(
        errorOf(R"({"stages":[{"textureMatrix":[1,0,0,0]}]})"),
        "wall.json: stages[0].textureMatrix: expected an array of 16 numbers (column-major), got 4 elements");
    EXPECT_EQ(errorOf(R"({"stages":[{"textureMatrix":{"offset":[1,0],"shift":[0,0]}}]})"),
              "wall.json: stages[0].textureMatrix: unknown key \"shift\"");
    EXPECT_EQ(errorOf(R"({"stages":[{"texCoord":{"planes":[[1,0,0]]}}]})"),
              "wall.json: stages[0].texCoord.planes[0]: expected an array of 4 numbers, got 3 elements");
}

TEST(TechniqueJsonErrors, TextureHasOneOrigin) {
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"file":"a.png","pass":"p"}}],"passes":[{"name":"p"}]})"),
              "wall.json: stages[0].texture: a texture has one of \"file\", \"procedural\", \"pass\" or "
              "\"environment\", not several");
    EXPECT_EQ(errorOf(R"({"stages":[{"texture":{"file":""}}]})"),
              "wall.json: stages[0].texture.file: must name an image file");
}

TEST(TechniqueJsonErrors, UnreadableFileNamesThePath) {
    const auto missing = outputDir() / "does-not-exist.json";
    try {
        readTechniqueFile(missing);
        FAIL() << "no error";
    } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()).rfind(missing.string() + ": cannot open technique file", 0), 0u)
            << error.what();
    }
}

namespace texgraph {
namespace {

// A stage that reads the map rendered from the scene: SCENE needs no path, and reads back as written.
TEST(TechniqueJson, SceneEnvironmentsReadWithoutAPath) {
    const Technique technique = parseTechnique(
        R"({"name": "mirror", "stages": [{"texture": {"environment": {"map": "SPHERE", "from": "SCENE"}},
                                          "texCoord": {"source": "ENV_SPHERE"}}]})",
        "scene.json");
    const EnvironmentSource& source = technique.stages.at(0).texture.environment;
    EXPECT_EQ(source.from, EnvironmentOrigin::Scene);
    EXPECT_EQ(source.map, EnvironmentMapKind::Sphere);
    EXPECT_TRUE(parseTechnique(serializeTechnique(technique), "again.json") == technique);
}

} // namespace
} // namespace texgraph
