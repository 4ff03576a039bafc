// Rebasing as a user meets it: texgraph-wrap draws its four wrap modes over uv in [-1, 2] moved by 1e5, and
// the samples' shared path rebases each tile's coordinates by itself, so REPEAT and MIRRORED_REPEAT (the top
// row) draw what they draw at offset 0 (1e5 is even, MIRRORED_REPEAT's period). With --no-rebase the same
// coordinates lose their fraction on the device, which the comparison must see. The clamping modes (bottom
// row) keep their coordinates: clamped at 1e5, they show the edge.
#include "image_compare.hpp"
#include "run_program.hpp"
#include "texgraph/image_io.hpp"

#include <gtest/gtest.h>
#include <iostream>

namespace texgraph::testing {
namespace {

Image topRow(const Image& sheet) {
    Image row(sheet.width, sheet.height / 2, sheet.channels, sheet.colorSpace, sheet.precision);
    for (int y = 0; y < row.height; ++y)
        for (int x = 0; x < row.width; ++x)
            for (int c = 0; c < row.channels; ++c)
                row.at(x, y, c) = sheet.at(x, y, c);
    return row;
}

TEST(SampleRebasing, FarCoordinatesDrawAsNearOnesUnlessAskedNotTo) {
    const auto dir = freshOutputDirectory("sample-rebasing");
    auto render = [&](const std::string& name, std::vector<std::string> arguments) {
        const auto out = dir / (name + ".png");
        arguments.insert(arguments.end(), {"--size", "256x256", "--out", out.string()});
        const auto result = runProgram("texgraph-wrap", arguments);
        EXPECT_EQ(result.exitCode, 0) << result.output;
        return topRow(readImage(out, ColorSpace::Srgb));
    };
    const Image nearOrigin = render("offset-0", {});
    const Image rebased = render("offset-1e5", {"--uv-offset", "100000"});
    const Image plain = render("offset-1e5-plain", {"--uv-offset", "100000", "--no-rebase"});
    const ImageStats same = compareImages(rebased, nearOrigin, {.maxDiff = 1.0});
    const ImageStats lost = compareImages(plain, nearOrigin, {.maxDiff = 1.0});
    std::cout << "uv + 1e5, rebased: " << same.describe() << "\nuv + 1e5, --no-rebase: " << lost.describe()
              << "\n";
    EXPECT_LE(same.max * 255.0, 1.0) << "rebased, the far tiles are the near ones";
    EXPECT_GT(lost.max * 255.0, 20.0) << "without rebasing the device's loss must show";
}

} // namespace
} // namespace texgraph::testing
