// The image-diff harness itself: tolerances pass what they should and fail what they should, golden cases
// read their tiers, and a missing golden is a failure that says how to create one on purpose.
#include "golden.hpp"
#include "image_compare.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace texgraph::testing {
namespace {

Image grey(int size, float value) {
    Image image(size, size, 4, ColorSpace::Srgb, Precision::U8);
    for (float& v : image.pixels)
        v = value;
    quantizeToPrecision(image); // what an 8-bit golden file holds
    return image;
}

// `count` pixels of `image` raised by `steps`/255 in channel 0.
Image withDifference(Image image, int count, int steps) {
    for (int i = 0; i < count; ++i)
        image.at(i % image.width, i / image.width, 0) += static_cast<float>(steps) / 255.0f;
    return image;
}

const Tolerance kTypical{.maxDiff = 2, .fraction = 0.001, .hardFail = 8};

TEST(Harness, OneStepDifferencePassesUnderATolerance) {
    const Image expected = grey(64, 100.0f / 255);
    const Image actual = withDifference(expected, 64 * 64, 1); // every pixel off by 1/255
    const auto stats = compareImages(actual, expected, kTypical);
    EXPECT_NEAR(stats.max * 255, 1.0, 1e-3);
    EXPECT_NEAR(stats.mean * 255, 0.25, 1e-3); // one channel of four
    EXPECT_TRUE(judge(stats, kTypical).pass) << stats.describe();
}

TEST(Harness, TenStepDifferenceFails) {
    const Image expected = grey(64, 100.0f / 255);
    const Image actual = withDifference(expected, 1, 10); // a single pixel off by 10/255
    const auto stats = compareImages(actual, expected, kTypical);
    EXPECT_NEAR(stats.max * 255, 10.0, 1e-3);
    EXPECT_EQ(stats.maxX, 0);
    EXPECT_EQ(stats.maxY, 0);
    const auto verdict = judge(stats, kTypical);
    EXPECT_FALSE(verdict.pass);
    EXPECT_NE(verdict.reason.find("hard-fail"), std::string::npos) << verdict.reason;
}

TEST(Harness, FractionAboveToleranceIsBounded) {
    const Image expected = grey(100, 0.5f);
    const Tolerance tolerance{.maxDiff = 2, .fraction = 0.01, .hardFail = 20};
    EXPECT_TRUE(
        judge(compareImages(withDifference(expected, 100, 5), expected, tolerance), tolerance).pass); // 1 %
    const auto stats = compareImages(withDifference(expected, 101, 5), expected, tolerance);
    EXPECT_NEAR(stats.fractionAbove, 0.0101, 1e-6);
    EXPECT_FALSE(judge(stats, tolerance).pass);
}

TEST(Harness, ExactToleranceRejectsAnyDifference) {
    const Image expected = grey(8, 0.5f);
    EXPECT_TRUE(judge(compareImages(expected, expected, {}), {}).pass);
    EXPECT_FALSE(judge(compareImages(withDifference(expected, 1, 1), expected, {}), {}).pass);
}

TEST(Harness, SizeMismatchFails) {
    EXPECT_FALSE(judge(compareImages(grey(8, 0.5f), grey(9, 0.5f), kTypical), kTypical).pass);
}

TEST(Harness, StatisticsArePrinted) {
    const auto text = compareImages(withDifference(grey(8, 0.5f), 1, 3), grey(8, 0.5f), kTypical).describe();
    for (const char* part : {"mean", "rms", "PSNR", "max", "(0,0)"})
        EXPECT_NE(text.find(part), std::string::npos) << text;
}

class GoldenStoreTest : public ::testing::Test {
protected:
    void SetUp() override {
        unsetenv("TEXGRAPH_UPDATE_GOLDEN");
        root_ = std::filesystem::temp_directory_path() /
                ("texgraph-golden-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(root_);
        std::filesystem::create_directories(root_ / "golden");
        std::ofstream(root_ / "golden" / "tolerances.json") << R"({
            "soft": {"tier": "tolerant", "max_diff": 2, "fraction": 0.0, "hard_fail": 4},
            "pinned": {"tier": "exact", "other_driver": {"max_diff": 3, "fraction": 0.0, "hard_fail": 12}}
        })";
        std::ofstream(root_ / "golden" / "ENVIRONMENT.json") << R"({"driver": "Mesa X", "GALLIVM_PERF": ""})";
    }
    void TearDown() override { std::filesystem::remove_all(root_); }
    GoldenStore store() const { return GoldenStore(root_ / "golden", root_ / "out"); }
    std::filesystem::path root_;
};

TEST_F(GoldenStoreTest, MissingGoldenFailsAndExplainsHowToCreateOne) {
    const auto outcome = store().check("soft", grey(8, 0.5f), "Mesa X");
    EXPECT_FALSE(outcome.verdict.pass);
    EXPECT_NE(outcome.verdict.reason.find("--update-golden"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(root_ / "golden" / "soft.png")) << "a failure never writes a golden";
    EXPECT_TRUE(std::filesystem::exists(root_ / "out" / "soft-actual.png"));
}

TEST_F(GoldenStoreTest, TolerantTierAndFailureImages) {
    writeImage(root_ / "golden" / "soft.png", grey(8, 0.5f));
    EXPECT_TRUE(store().check("soft", withDifference(grey(8, 0.5f), 3, 2), "Mesa X").verdict.pass);
    const auto failed = store().check("soft", withDifference(grey(8, 0.5f), 1, 10), "Mesa X");
    EXPECT_FALSE(failed.verdict.pass);
    for (const char* suffix : {"-actual.png", "-expected.png", "-diff.png"}) {
        EXPECT_TRUE(std::filesystem::exists(root_ / "out" / (std::string("soft") + suffix))) << suffix;
        EXPECT_NE(failed.report.find(std::string("soft") + suffix), std::string::npos) << failed.report;
    }
}

TEST_F(GoldenStoreTest, ExactTierIsByteExactOnTheRecordedDriverOnly) {
    writeImage(root_ / "golden" / "pinned.png", grey(8, 0.5f));
    const Image oneOff = withDifference(grey(8, 0.5f), 1, 1);
    EXPECT_FALSE(store().check("pinned", oneOff, "Mesa X").verdict.pass);
    EXPECT_TRUE(store().check("pinned", grey(8, 0.5f), "Mesa X").verdict.pass);
    const auto elsewhere = store().check("pinned", oneOff, "Mesa Y");
    EXPECT_TRUE(elsewhere.verdict.pass) << elsewhere.report;
    EXPECT_NE(elsewhere.report.find("another driver"), std::string::npos) << elsewhere.report;
}

TEST_F(GoldenStoreTest, UpdateWritesGoldenAndEnvironmentOnlyWhenAsked) {
    setenv("TEXGRAPH_UPDATE_GOLDEN", "1", 1);
    const auto outcome = store().check("soft", grey(8, 0.25f), "Mesa Z");
    unsetenv("TEXGRAPH_UPDATE_GOLDEN");
    EXPECT_TRUE(outcome.updated);
    EXPECT_TRUE(std::filesystem::exists(root_ / "golden" / "soft.png"));
    EXPECT_EQ(store().recordedDriver(), "Mesa Z");
    EXPECT_TRUE(store().check("soft", grey(8, 0.25f), "Mesa Z").verdict.pass);
}

TEST_F(GoldenStoreTest, UnknownCaseIsAnError) {
    EXPECT_THROW(store().caseFor("no-such-case"), Error);
}

} // namespace
} // namespace texgraph::testing
