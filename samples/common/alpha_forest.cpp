#include "alpha_forest.hpp"

#include "texgraph/gpu/auto_form.hpp"
#include "texgraph/gpu/draw_order.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/gpu/technique_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>

namespace texgraph::program {

std::optional<AlphaUse> alphaUseFromName(std::string_view name) {
    if (name == "test") return AlphaUse::Test;
    if (name == "blend") return AlphaUse::Blend;
    if (name == "coverage") return AlphaUse::Coverage;
    if (name == "sharpened") return AlphaUse::Sharpened;
    return std::nullopt;
}

TextureSource treeTexture(MipAlpha mips) {
    TextureSource texture;
    texture.procedural = {.kind = ProceduralKind::Foliage,
                          .size = 128,
                          .cells = 8,
                          .colorA = {0.25f, 0.55f, 0.2f, 1.0f},
                          .colorB = {0.4f, 0.26f, 0.13f, 1.0f},
                          .seed = 3};
    texture.mipOptions = {.alpha = mips, .coverageCutoff = kTreeCutoff};
    return texture;
}

Technique treeTechnique(AlphaUse use, MipAlpha mips) {
    Stage stage;
    stage.texture = treeTexture(mips);
    stage.sampler = SamplerDesc::trilinear(Wrap::ClampToEdge);
    stage.mode = EnvMode::Replace;
    Technique technique;
    technique.name = use == AlphaUse::Test       ? "tree_alpha_test"
                     : use == AlphaUse::Blend    ? "tree_blend"
                     : use == AlphaUse::Coverage ? "tree_coverage"
                                                 : "tree_sharpened_coverage";
    technique.stages = {stage};
    if (use == AlphaUse::Test || use == AlphaUse::Sharpened)
        technique.alphaTest = {.function = CompareFunction::Greater, .reference = kTreeCutoff};
    if (use == AlphaUse::Blend) technique.blending = {.enable = true};
    if (use == AlphaUse::Coverage || use == AlphaUse::Sharpened) technique.alphaTest.alphaToCoverage = true;
    technique.alphaTest.sharpenCoverage = use == AlphaUse::Sharpened;
    return technique;
}

Forest makeForest() {
    Forest forest;
    // From above the trees, looking down over them: farther trees stand higher in the image, partly behind
    // the nearer ones' crowns.
    forest.camera = Camera{.eye = {0.0f, -5.0f, 3.2f}, .target = {0.0f, 6.0f, 0.6f}};
    // (x, distance from the camera's plane); every tree stands on z = 0 and is 2 units tall.
    const glm::vec2 places[] = {{-0.9f, 4.0f},  {0.6f, 5.0f},  {-0.3f, 7.0f},  {1.5f, 9.0f},
                                {-2.2f, 12.0f}, {3.0f, 16.0f}, {-0.8f, 22.0f}, {1.0f, 30.0f}};
    for (const glm::vec2 place : places) {
        glm::mat4 model = glm::translate(glm::mat4(1.0f), {place.x, place.y - 5.0f, 1.0f});
        // makePlane lies in z = 0 facing +z with its top at +y: stand it up, facing the camera (-y).
        model = glm::rotate(model, glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
        forest.models.push_back(model);
    }
    return forest;
}

Image renderForest(Engine& engine, const Technique& technique, AlphaUse use, const Forest& forest,
                   const std::vector<std::size_t>& order, Form form, IntermediatePrecision intermediate,
                   std::uint32_t width, std::uint32_t height) {
    const auto& context = engine.context();
    TechniqueRenderer renderer = engine.techniqueRenderer();
    const RenderTarget target(context,
                              {.width = width,
                               .height = height,
                               .format = TargetFormat::Rgba8Srgb,
                               .samples = use == AlphaUse::Coverage || use == AlphaUse::Sharpened ? 4u : 1u});
    const GpuMesh quad(context, makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f)));
    std::vector<TechniqueDraw> draws;
    for (const auto& model : forest.models)
        draws.push_back({.mesh = &quad, .model = model});
    const TechniqueFrame frame{.camera = forest.camera, .clearColor = {0.62f, 0.75f, 0.88f, 1.0f}};
    if (form == Form::Auto) {
        const auto choice = chooseFormByMeasurement(context, renderer, technique, draws, frame, target,
                                                    {.intermediate = intermediate});
        std::cout << "AUTO chose " << formName(choice.form) << ": " << choice.why << "\n";
        form = choice.form;
    }
    const Plan plan =
        compile(technique, {.form = form, .intermediate = intermediate}, context.capabilities());
    renderInOrder(renderer, plan, technique, draws, order, frame, target);
    return readback(context, target);
}

ImageDifference differenceOf(const Image& a, const Image& b, float gain) {
    if (a.width != b.width || a.height != b.height || a.channels != 4 || b.channels != 4)
        throw Error("differenceOf: the images differ in size or are not RGBA");
    ImageDifference result{.scaled = Image(a.width, a.height, 4, ColorSpace::Srgb, Precision::U8)};
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int largest = 0;
            for (int c = 0; c < 3; ++c) {
                const float d = std::abs(a.at(x, y, c) - b.at(x, y, c));
                largest = std::max(largest, static_cast<int>(std::lround(d * 255.0f)));
                result.scaled.at(x, y, c) = std::min(1.0f, d * gain);
            }
            result.scaled.at(x, y, 3) = 1.0f;
            result.largest255 = std::max(result.largest255, largest);
            if (largest > 0) ++result.pixels;
        }
    return result;
}

} // namespace texgraph::program
