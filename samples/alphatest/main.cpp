// texgraph-alphatest: alpha mapping, the lecture's "what if we only want the interesting part of it? Say, a
// tree?", and its question "but what about the order?". Eight overlapping trees at different depths are
// drawn twice, once in a shuffled order and once sorted back to front, with the tree's alpha used as --mode
// says: `test` discards fragments whose alpha fails GREATER 0.5 (order-independent: the renders are the
// same), `blend` blends them over what is behind (order-dependent: a tree drawn after a nearer one is hidden
// by the nearer quad's transparent texels, which wrote depth, and edges blend over the wrong colour), and
// `coverage` turns alpha into a share of the samples of a 4x MSAA pixel (alpha-to-coverage: soft edges
// without sorting), and `sharpened` turns the alpha test's edge into that share (an antialiased alpha test).
// --mips picks plain or coverage-preserving mip maps: with plain ones the distant trees thin out, because a
// leaf narrower than a texel of a coarse level averages to an alpha below the cutoff.
// Three tiles: shuffled | sorted | |shuffled - sorted| x 4. Prints both orders, their difference (the
// largest, in 1/255, and over how many pixels), the plan, and the tree texture's coverage per mip level in
// both modes.
#include "alpha_forest.hpp"
#include "technique_sample.hpp"
#include "texgraph/gpu/draw_order.hpp"
#include "texgraph/gpu/technique_renderer.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/mipmap.hpp"

#include <cstdio>
#include <iostream>

using namespace texgraph;

namespace {

// Opaque: the framebuffer's alpha (blended, or averaged over samples) is not part of the picture.
void paste(Image& sheet, const Image& tile, int x0) {
    for (int y = 0; y < tile.height; ++y)
        for (int x = 0; x < tile.width; ++x) {
            for (int c = 0; c < 3; ++c)
                sheet.at(x0 + x, y, c) = tile.at(x, y, c);
            sheet.at(x0 + x, y, 3) = 1.0f;
        }
}

std::string orderText(const std::vector<std::size_t>& order) {
    std::string text;
    for (std::size_t index : order)
        text += (text.empty() ? "" : " ") + std::to_string(index);
    return text;
}

void printCoveragePerLevel() {
    const Image tree = loadTextureSourceImage(program::treeTexture(MipAlpha::Plain), {});
    const auto plain = generateMipChain(tree);
    const auto preserving =
        generateMipChain(tree, {.alpha = MipAlpha::PreserveCoverage, .coverageCutoff = program::kTreeCutoff});
    const auto plainCoverage = alphaCoveragePerLevel(plain, program::kTreeCutoff);
    const auto preservingCoverage = alphaCoveragePerLevel(preserving, program::kTreeCutoff);
    std::cout << "coverage per mip level (texels with alpha > " << program::kTreeCutoff
              << "):\n  level  size     plain  preserving\n";
    for (std::size_t level = 0; level < plain.size(); ++level) {
        char line[96];
        std::snprintf(line, sizeof line, "  %5zu  %4dx%-4d %5.1f%%  %5.1f%%\n", level, plain[level].width,
                      plain[level].height, 100.0 * plainCoverage[level], 100.0 * preservingCoverage[level]);
        std::cout << line;
    }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app("Trees on quads: alpha test, blending and alpha-to-coverage in a shuffled and a sorted draw "
                 "order, with plain or coverage-preserving mip maps",
                 "texgraph-alphatest");
    program::TechniqueSampleOptions options;
    options.size = "768x256";
    program::addTechniqueSampleOptions(app, options, "out/alphatest.png");
    std::string mode = "test", mips = "plain";
    app.add_option("--mode", mode,
                   "How the tree's alpha is used: test, blend, coverage (4x MSAA) or sharpened (4x MSAA "
                   "coverage of the test's edge)")
        ->capture_default_str()
        ->check(CLI::IsMember({"test", "blend", "coverage", "sharpened"}));
    app.add_option("--mips", mips, "Mip maps: plain, or coverage (each level keeps level 0's coverage)")
        ->capture_default_str()
        ->check(CLI::IsMember({"plain", "coverage"}));

    return program::run(app, argc, argv, [&] {
        const auto [width, height] = program::parseSize(options.size);
        if (width < 3) throw Error("--size: the width must hold three tiles, got " + options.size);
        const auto use = *program::alphaUseFromName(mode);
        const auto mipAlpha = mips == "plain" ? MipAlpha::Plain : MipAlpha::PreserveCoverage;
        const Technique technique = program::treeTechnique(use, mipAlpha);
        const auto form = *formFromName(options.form);
        const auto intermediate = *intermediateFromName(options.intermediate);

        auto engine = program::createEngine(options.engine);
        const program::Forest forest = program::makeForest();
        std::vector<TechniqueDraw> placed;
        for (const auto& model : forest.models)
            placed.push_back({.model = model});
        const auto sorted = backToFrontOrder(placed, forest.camera);
        auto shuffled = shuffledOrder(placed.size(), 7);
        if (shuffled == sorted) std::reverse(shuffled.begin(), shuffled.end()); // a different order, always
        const std::uint32_t tileWidth = width / 3;
        std::vector<Image> renders;
        for (const auto& order : {shuffled, sorted})
            renders.push_back(program::renderForest(*engine, technique, use, forest, order, form,
                                                    intermediate, tileWidth, height));
        const auto difference = program::differenceOf(renders[0], renders[1], 4.0f);

        Image sheet(static_cast<int>(width), static_cast<int>(height), 4, ColorSpace::Srgb, Precision::U8);
        for (std::size_t i = 3; i < sheet.pixels.size(); i += 4)
            sheet.pixels[i] = 1.0f; // columns past the three tiles stay black
        paste(sheet, renders[0], 0);
        paste(sheet, renders[1], static_cast<int>(tileWidth));
        paste(sheet, difference.scaled, 2 * static_cast<int>(tileWidth));
        writeImage(options.out, sheet);

        const Plan plan = compile(
            technique, {.form = form == Form::Auto ? Form::MultiTexture : form, .intermediate = intermediate},
            engine->context().capabilities());
        std::cout << plan.text() << "draw order shuffled: " << orderText(shuffled)
                  << "; sorted back to front: " << orderText(sorted) << "\n";
        printCoveragePerLevel();
        std::cout << "texgraph-alphatest: mode " << mode << ", mips " << mips
                  << ": shuffled vs sorted: max difference " << difference.largest255 << "/255 over "
                  << difference.pixels << " pixels\n"
                  << "texgraph-alphatest: wrote " << options.out << " (" << options.size
                  << "): shuffled | sorted | difference x4\n";
    });
}
