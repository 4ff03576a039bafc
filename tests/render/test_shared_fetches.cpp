// Fewer fetches for the same pixels. A stage that reads an image another stage's unit already fetches (the
// same source at the same UV set under the identity matrix, through the same sampler) in a base format that
// unit's view can give takes its texel from that fetch instead of a unit of its own: glTF packs occlusion,
// roughness and metalness into one image, read as LUMINANCE and as RGB. A stage whose texture is one colour
// of zeros and ones (the glTF lowering's white texel for a stage that reads only its constant) reads it as a
// constant. The fused pass then binds fewer units, and every form still draws what the reference computes
// (the multi-pass form, a pass per stage, shares nothing, so it is the unshared twin).
#include "gpu_test.hpp"
#include "plan_limits.hpp"
#include "quad_render.hpp"
#include "shaders/shader_generator.hpp"
#include "technique_check.hpp"
#include "texgraph/base_format.hpp"
#include "texgraph/plan.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

// Units the fused pass of `technique` binds.
std::size_t fusedUnits(const Technique& technique) {
    const Plan plan = compile(technique, {.form = Form::MultiTexture}, lavapipeLimits());
    return generatePass(technique, plan, plan.passes.at(0)).unitSlots.size();
}

struct TwoReads {
    BaseFormat bound; // the first stage's base format: its unit's view
    BaseFormat read;  // the second stage's, of the same image
    ColorSpace space;
    bool shares;
};

std::string nameOf(const TwoReads& reads) {
    return std::string(baseFormatInfo(reads.bound).name) + "-then-" +
           std::string(baseFormatInfo(reads.read).name) +
           (reads.space == ColorSpace::Srgb ? "-srgb" : "-linear");
}

// Stage 0 modulates the material by a checker whose channels all differ; stage 1 reads the same checker in
// another base format, its colour times PREVIOUS and its alpha as is, so every channel it reads shows.
Technique twoReadsOfOneImage(const TwoReads& reads, const SamplerDesc& sampler) {
    Technique technique;
    technique.name = nameOf(reads);
    technique.material.diffuse = {0.8f, 0.6f, 0.4f, 0.7f};
    Stage first;
    first.texture = checkerSource(8, 2, {0.9f, 0.35f, 0.6f, 0.8f}, {0.3f, 0.8f, 0.15f, 0.4f}, reads.bound);
    first.texture.colorSpace = reads.space;
    first.sampler = sampler;
    first.mode = EnvMode::Modulate;
    Stage second = first;
    second.texture.baseFormat = reads.read;
    second.mode = EnvMode::Combine;
    second.combine.rgb.function = CombineFunction::Modulate;
    second.combine.alpha.function = CombineFunction::Replace;
    technique.stages = {first, second};
    return technique;
}

class SharedFetches : public GpuTest, public ::testing::WithParamInterface<TwoReads> {};

TEST_P(SharedFetches, OneFetchWhereTheBoundViewGivesTheTexelAndTheReferencesPixelsEitherWay) {
    const TwoReads reads = GetParam();
    const Technique technique = twoReadsOfOneImage(reads, SamplerDesc::nearest());
    EXPECT_EQ(fusedUnits(technique), reads.shares ? 1u : 2u) << technique.name;
    const QuadView quad{.size = 16}; // 2 pixels per texel: nearest sampling reads exact texels
    // The device decodes 8-bit sRGB within 0.33/255 of the double-precision decode (measured), with or
    // without the shared fetch, so sRGB images give the float forms 0.5/255 instead of float rounding alone.
    FormBounds bounds;
    if (reads.space == ColorSpace::Srgb) bounds.fused = bounds.multipass32 = 0.5;
    expectFormsMatchReference(engine(), "shared-fetch-" + technique.name, technique, quad, bounds);
}

INSTANTIATE_TEST_SUITE_P(
    BaseFormatPairs, SharedFetches,
    ::testing::Values(TwoReads{BaseFormat::Rgb, BaseFormat::Luminance, ColorSpace::Linear, true},
                      TwoReads{BaseFormat::Rgb, BaseFormat::Luminance, ColorSpace::Srgb, true},
                      TwoReads{BaseFormat::Rgba, BaseFormat::Intensity, ColorSpace::Linear, true},
                      // INTENSITY is stored linear: an sRGB view decodes what it does not.
                      TwoReads{BaseFormat::Rgba, BaseFormat::Intensity, ColorSpace::Srgb, false},
                      TwoReads{BaseFormat::Rgba, BaseFormat::LuminanceAlpha, ColorSpace::Srgb, true},
                      // RGB's view has no alpha to give.
                      TwoReads{BaseFormat::Rgb, BaseFormat::LuminanceAlpha, ColorSpace::Linear, false},
                      TwoReads{BaseFormat::Rgb, BaseFormat::Rgba, ColorSpace::Linear, false},
                      TwoReads{BaseFormat::Rgba, BaseFormat::Rgb, ColorSpace::Srgb, true},
                      TwoReads{BaseFormat::Rgba, BaseFormat::Rgba, ColorSpace::Linear, true},
                      // ALPHA of an image without alpha takes its first channel, which no view shows.
                      TwoReads{BaseFormat::Rgba, BaseFormat::Alpha, ColorSpace::Linear, false},
                      // Only an RGB or RGBA view shows the channels another format stores.
                      TwoReads{BaseFormat::Luminance, BaseFormat::Intensity, ColorSpace::Linear, false}),
    [](const ::testing::TestParamInfo<TwoReads>& info) {
        std::string name = nameOf(info.param);
        for (char& c : name)
            if (c == '-') c = '_';
        return name;
    });

TEST(SharedFetchRules, ADifferentSamplerUvSetMatrixOrABorderKeepsItsOwnUnit) {
    const TwoReads reads{BaseFormat::Rgb, BaseFormat::Luminance, ColorSpace::Linear, true};
    EXPECT_EQ(fusedUnits(twoReadsOfOneImage(reads, SamplerDesc::nearest())), 1u);
    Technique otherSampler = twoReadsOfOneImage(reads, SamplerDesc::nearest());
    otherSampler.stages[1].sampler = SamplerDesc::bilinear();
    EXPECT_EQ(fusedUnits(otherSampler), 2u);
    Technique otherUvSet = twoReadsOfOneImage(reads, SamplerDesc::nearest());
    otherUvSet.stages[1].texCoord.source = TexCoordSource::Uv1;
    EXPECT_EQ(fusedUnits(otherUvSet), 2u);
    Technique otherMatrix = twoReadsOfOneImage(reads, SamplerDesc::nearest());
    otherMatrix.stages[1].textureMatrix = textureMatrixFrom({0.5f, 0.0f}, {1.0f, 1.0f}, 0.0f);
    EXPECT_EQ(fusedUnits(otherMatrix), 2u);
    EXPECT_EQ(fusedUnits(twoReadsOfOneImage(reads, SamplerDesc::nearest(Wrap::ClampToBorder))), 2u);
}

// A stage reading only its constant and PREVIOUS through a one-colour texture.
Technique constantTexelTechnique(glm::vec4 color, BaseFormat format, const SamplerDesc& sampler) {
    Technique technique = twoReadsOfOneImage({BaseFormat::Rgba, BaseFormat::Rgba, ColorSpace::Linear, true},
                                             SamplerDesc::nearest());
    technique.name = "one-colour-" + std::string(baseFormatInfo(format).name);
    Stage& constant = technique.stages[1];
    constant.texture = checkerSource(1, 1, color, color, format);
    constant.sampler = sampler;
    constant.mode = EnvMode::Combine;
    constant.combine.rgb.function = CombineFunction::Modulate; // TEXTURE x PREVIOUS
    constant.combine.alpha.function = CombineFunction::Modulate;
    return technique;
}

class ConstantTexels : public GpuTest, public ::testing::WithParamInterface<BaseFormat> {};

TEST_P(ConstantTexels, AOneColourTextureOfZerosAndOnesIsAConstantAndTheReferencesPixels) {
    const BaseFormat format = GetParam();
    // Channels of 1, 0, 1 and 0: each base format keeps some and drops others.
    const Technique technique =
        constantTexelTechnique({1.0f, 0.0f, 1.0f, 0.0f}, format, SamplerDesc::bilinear(Wrap::Repeat));
    EXPECT_EQ(fusedUnits(technique), 1u) << "the checker of stage 0 only";
    expectFormsMatchReference(engine(), "constant-texel-" + technique.name, technique, QuadView{.size = 16});
}

INSTANTIATE_TEST_SUITE_P(EveryBaseFormat, ConstantTexels,
                         ::testing::Values(BaseFormat::Alpha, BaseFormat::Luminance,
                                           BaseFormat::LuminanceAlpha, BaseFormat::Intensity, BaseFormat::Rgb,
                                           BaseFormat::Rgba),
                         [](const ::testing::TestParamInfo<BaseFormat>& info) {
                             return std::string(baseFormatInfo(info.param).name);
                         });

TEST(ConstantTexelRules, OtherColoursBordersAndAnisotropySample) {
    const SamplerDesc plain = SamplerDesc::bilinear(Wrap::Repeat);
    EXPECT_EQ(fusedUnits(constantTexelTechnique(glm::vec4(1.0f), BaseFormat::Rgba, plain)), 1u);
    // 0.5 is stored as an 8-bit step, which a constant would not reproduce.
    EXPECT_EQ(fusedUnits(constantTexelTechnique(glm::vec4(0.5f), BaseFormat::Rgba, plain)), 2u);
    EXPECT_EQ(fusedUnits(constantTexelTechnique(glm::vec4(1.0f), BaseFormat::Rgba,
                                                SamplerDesc::bilinear(Wrap::ClampToBorder))),
              2u);
    SamplerDesc anisotropic = plain;
    anisotropic.maxAnisotropy = 4.0f;
    EXPECT_EQ(fusedUnits(constantTexelTechnique(glm::vec4(1.0f), BaseFormat::Rgba, anisotropic)), 2u);
    Technique twoColours = constantTexelTechnique(glm::vec4(1.0f), BaseFormat::Rgba, plain);
    twoColours.stages[1].texture.procedural.colorB = glm::vec4(0.0f);
    EXPECT_EQ(fusedUnits(twoColours), 2u);
}

} // namespace
} // namespace texgraph::testing
