// Every TEXTURE_ENV_MODE on every base format, rendered in both forms at every intermediate precision and
// compared pixel by pixel with the double-precision reference; the undefined cells are errors.
#include "gpu_test.hpp"
#include "technique_check.hpp"
#include "texgraph/combine_table.hpp"
#include "texgraph/error.hpp"
#include "texgraph/technique_names.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

bool undefinedCell(EnvMode mode, BaseFormat format) {
    return !envModeAsCombine(mode, format);
}

class EnvModes : public GpuTest, public ::testing::WithParamInterface<EnvMode> {};

TEST_P(EnvModes, EveryBaseFormatMatchesTheReferenceInEveryForm) {
    const QuadView quad{.size = 16}; // 2 pixels per texel: nearest sampling reads exact texels
    for (BaseFormat format : {BaseFormat::Alpha, BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                              BaseFormat::Intensity, BaseFormat::Rgb, BaseFormat::Rgba}) {
        const Technique technique = baseFormatTechnique(GetParam(), format);
        if (undefinedCell(GetParam(), format)) {
            try {
                compile(technique, {}, context().capabilities());
                ADD_FAILURE() << technique.name << " should be refused";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find("stages[1]"), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find("undefined"), std::string::npos) << e.what();
            }
            continue;
        }
        expectFormsMatchReference(engine(), "envmode-" + technique.name, technique, quad);
    }
}

INSTANTIATE_TEST_SUITE_P(AllModes, EnvModes,
                         ::testing::Values(EnvMode::Replace, EnvMode::Modulate, EnvMode::Decal,
                                           EnvMode::Blend, EnvMode::Add),
                         [](const auto& info) { return std::string(envModeName(info.param)); });

} // namespace
} // namespace texgraph::testing
