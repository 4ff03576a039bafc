// The lecture's "but what about the order?": overlapping trees at different depths drawn in a shuffled and
// in a back-to-front order. The alpha test and alpha-to-coverage give the same image in both orders, byte
// for byte, in both forms; blending does not (a tree drawn after a nearer one is hidden by the nearer quad's
// transparent texels, which wrote depth, and blended edges take the wrong colour behind them).
#include "gpu_test.hpp"
#include "texgraph/gpu/draw_order.hpp"
#include "texgraph/gpu/render_target.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

constexpr std::array<float, 4> kSky{0.62f, 0.75f, 0.88f, 1.0f};

enum class Use { Test, Blend, Coverage };

Technique tree(Use use) {
    Stage stage;
    stage.texture.procedural = {.kind = ProceduralKind::Foliage,
                                .size = 64,
                                .cells = 6,
                                .colorA = {0.25f, 0.55f, 0.2f, 1.0f},
                                .colorB = {0.4f, 0.26f, 0.13f, 1.0f},
                                .seed = 3};
    stage.sampler = SamplerDesc::trilinear(Wrap::ClampToEdge);
    stage.mode = EnvMode::Replace;
    Technique technique{.name = "forest", .stages = {stage}};
    if (use == Use::Test) technique.alphaTest = {.function = CompareFunction::Greater, .reference = 0.5f};
    if (use == Use::Blend) technique.blending = {.enable = true}; // SRC_ALPHA, ONE_MINUS_SRC_ALPHA
    if (use == Use::Coverage) technique.alphaTest.alphaToCoverage = true;
    return technique;
}

// Four upright trees, 3 to 9 units from the camera, each overlapping the next on screen.
struct Forest {
    Camera camera{.eye = {0.0f, -4.0f, 1.2f}, .target = {0.0f, 0.0f, 1.0f}};
    std::vector<TechniqueDraw> draws;
};

Forest forest(const GpuMesh& quad) {
    Forest forest;
    for (const glm::vec2 place :
         {glm::vec2(-0.6f, -1.0f), glm::vec2(0.3f, 0.5f), glm::vec2(-0.1f, 2.5f), glm::vec2(0.9f, 5.0f)}) {
        glm::mat4 model = glm::translate(glm::mat4(1.0f), {place.x, place.y, 1.0f});
        model = glm::rotate(model, glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f)); // stand up, face -y
        forest.draws.push_back({.mesh = &quad, .model = model});
    }
    return forest;
}

class AlphaOrder : public GpuTest {
protected:
    Image render(Use use, Form form, const std::vector<std::size_t>& order, const std::string& name) {
        const Technique technique = tree(use);
        const GpuMesh quad(context(), makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f)));
        const Forest scene = forest(quad);
        TechniqueRenderer renderer = engine().techniqueRenderer();
        const RenderTarget target(context(), {.width = 128,
                                              .height = 96,
                                              .format = TargetFormat::Rgba8Srgb,
                                              .samples = use == Use::Coverage ? 4u : 1u});
        const Plan plan = compile(technique, {.form = form, .intermediate = IntermediatePrecision::Rgba16F},
                                  context().capabilities());
        renderInOrder(renderer, plan, technique, scene.draws, order,
                      {.camera = scene.camera, .clearColor = kSky}, target);
        Image image = readback(context(), target);
        Image opaque = image; // to look at: the target's alpha is not part of the picture
        for (std::size_t i = 3; i < opaque.pixels.size(); i += 4)
            opaque.pixels[i] = 1.0f;
        const auto file = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "alpha-order" / (name + ".png");
        std::filesystem::create_directories(file.parent_path());
        writeImage(file, opaque);
        return image;
    }

    std::vector<std::size_t> sorted() {
        const GpuMesh quad(context(), makePlane(1.0f, glm::vec2(0.0f), glm::vec2(1.0f)));
        const Forest scene = forest(quad);
        return backToFrontOrder(scene.draws, scene.camera);
    }
};

// Pixels that are not the sky: how much of the image the trees cover (a blank render cannot pass).
double treeFraction(const Image& image) {
    std::size_t trees = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            trees += std::abs(image.at(x, y, 2) - linearToSrgb(kSky[2])) > 2.5f / 255.0f;
    return static_cast<double>(trees) / (image.width * image.height);
}

struct Difference {
    int largest255 = 0;
    std::size_t pixels = 0;
};

Difference difference(const Image& a, const Image& b) {
    Difference d;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int largest = 0;
            for (int c = 0; c < 3; ++c)
                largest = std::max(
                    largest, static_cast<int>(std::lround(std::abs(a.at(x, y, c) - b.at(x, y, c)) * 255)));
            d.largest255 = std::max(d.largest255, largest);
            d.pixels += largest > 0;
        }
    return d;
}

TEST_F(AlphaOrder, TheSortedOrderIsBackToFrontAndTheShuffledOneDiffers) {
    EXPECT_EQ(sorted(), (std::vector<std::size_t>{3, 2, 1, 0}));
    const auto shuffled = shuffledOrder(4, 7);
    EXPECT_NE(shuffled, sorted());
    auto asSet = shuffled;
    std::sort(asSet.begin(), asSet.end());
    EXPECT_EQ(asSet, (std::vector<std::size_t>{0, 1, 2, 3})) << "a permutation";
    EXPECT_EQ(shuffledOrder(4, 7), shuffled) << "deterministic";
}

TEST_F(AlphaOrder, AlphaTestAndAlphaToCoverageDoNotDependOnTheOrderBlendingDoes) {
    const auto shuffled = shuffledOrder(4, 7);
    const auto backToFront = sorted();
    for (const Form form : {Form::MultiTexture, Form::MultiPass}) {
        const std::string formText(formName(form));
        for (const auto& [use, label] : {std::pair{Use::Test, "test"}, std::pair{Use::Coverage, "coverage"},
                                         std::pair{Use::Blend, "blend"}}) {
            const Image unordered =
                render(use, form, shuffled, std::string(label) + "-" + formText + "-shuffled");
            const Image ordered =
                render(use, form, backToFront, std::string(label) + "-" + formText + "-sorted");
            const Difference d = difference(unordered, ordered);
            std::cout << label << ", " << formText << ": trees cover " << 100.0 * treeFraction(ordered)
                      << "% of the image; shuffled vs sorted: max " << d.largest255 << "/255 over "
                      << d.pixels << " pixels\n";
            EXPECT_GT(treeFraction(ordered), 0.15) << label << ": the trees are missing";
            if (use == Use::Blend) {
                EXPECT_GE(d.largest255, 64) << "blending must depend on the order";
                EXPECT_GE(d.pixels, 200u);
            } else {
                EXPECT_EQ(d.largest255, 0) << label << " " << formText << " must not depend on the order";
            }
        }
    }
}

} // namespace
} // namespace texgraph::testing
