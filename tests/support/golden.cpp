#include "golden.hpp"

#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace texgraph::testing {
namespace {

nlohmann::json readJson(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return nlohmann::json::object();
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw Error(file.string() + ": " + e.what());
    }
}

Tolerance toleranceFrom(const nlohmann::json& j) {
    return {.maxDiff = j.value("max_diff", 0.0),
            .fraction = j.value("fraction", 0.0),
            .hardFail = j.value("hard_fail", 0.0)};
}

// Float images are kept as EXR so that no precision is lost; 8- and 16-bit ones as PNG.
std::filesystem::path goldenFile(const std::filesystem::path& dir, const std::string& name,
                                 const Image& image) {
    const bool isFloat = image.precision == Precision::F16 || image.precision == Precision::F32;
    return dir / (name + (isFloat ? ".exr" : ".png"));
}

} // namespace

std::string writeFailureImages(const std::filesystem::path& outputDir, const std::string& name,
                               const Image& actual, const Image* expected) {
    const auto base = outputDir / name;
    const auto extension = goldenFile(outputDir, name, actual).extension().string();
    std::string paths = "\n  actual:     " + (base.string() + "-actual" + extension);
    writeImage(base.string() + "-actual" + extension, actual);
    if (expected) {
        writeImage(base.string() + "-expected" + extension, *expected);
        writeImage(base.string() + "-diff.png", differenceImage(actual, *expected));
        paths += "\n  expected:   " + base.string() + "-expected" + extension +
                 "\n  difference: " + base.string() + "-diff.png";
    }
    return paths;
}

bool updatingGoldens() {
    const char* value = std::getenv("TEXGRAPH_UPDATE_GOLDEN");
    return value && std::string(value) == "1";
}

GoldenStore::GoldenStore(std::filesystem::path goldenDir, std::filesystem::path outputDir)
    : goldenDir_(std::move(goldenDir)), outputDir_(std::move(outputDir)) {}

GoldenCase GoldenStore::caseFor(const std::string& name) const {
    const auto all = readJson(goldenDir_ / "tolerances.json");
    if (!all.contains(name))
        throw Error((goldenDir_ / "tolerances.json").string() + ": no entry for golden case \"" + name +
                    "\"");
    const auto& entry = all.at(name);
    GoldenCase result;
    result.exact = entry.value("tier", "tolerant") == "exact";
    result.tolerance = toleranceFrom(entry);
    if (entry.contains("other_driver")) result.otherDriver = toleranceFrom(entry.at("other_driver"));
    return result;
}

std::string GoldenStore::recordedDriver() const {
    return readJson(goldenDir_ / "ENVIRONMENT.json").value("driver", "");
}

std::string GoldenStore::recordedGallivmPerf() const {
    return readJson(goldenDir_ / "ENVIRONMENT.json").value("GALLIVM_PERF", "");
}

GoldenOutcome GoldenStore::check(const std::string& name, const Image& actual,
                                 const std::string& driver) const {
    const GoldenCase goldenCase = caseFor(name);
    const auto file = goldenFile(goldenDir_, name, actual);
    GoldenOutcome outcome;
    if (updatingGoldens()) {
        writeImage(file, actual);
        const std::string gallivm = std::getenv("GALLIVM_PERF") ? std::getenv("GALLIVM_PERF") : "";
        const nlohmann::json environment = {{"driver", driver}, {"GALLIVM_PERF", gallivm}};
        const std::string text = environment.dump(2) + "\n";
        writeFileAtomically(goldenDir_ / "ENVIRONMENT.json", std::as_bytes(std::span(text)));
        outcome.verdict = {true, "golden updated"};
        outcome.updated = true;
        outcome.report = name + ": golden written to " + file.string();
        return outcome;
    }
    if (!std::filesystem::exists(file)) {
        outcome.verdict = {false, "no golden " + file.string() +
                                      "; create it on purpose with ./texgraph test "
                                      "--update-golden and look at it"};
        outcome.report =
            name + ": " + outcome.verdict.reason + writeFailureImages(outputDir_, name, actual, nullptr);
        return outcome;
    }
    const Image expected = readImage(file, actual.colorSpace);
    std::string tier = "tolerant";
    Tolerance tolerance = goldenCase.tolerance;
    if (goldenCase.exact) {
        const bool sameDriver = driver == recordedDriver();
        tier = sameDriver ? "exact"
                          : "exact tier on another driver (" + driver + " vs recorded " + recordedDriver() +
                                "), so its other_driver tolerance";
        tolerance = sameDriver ? Tolerance{} : goldenCase.otherDriver;
    }
    outcome.stats = compareImages(actual, expected, tolerance);
    outcome.verdict = judge(outcome.stats, tolerance);
    outcome.report = name + " [" + tier + "]: " + outcome.stats.describe();
    if (!outcome.verdict.pass)
        outcome.report +=
            "\n  FAILED: " + outcome.verdict.reason + writeFailureImages(outputDir_, name, actual, &expected);
    return outcome;
}

void expectMatchesGolden(const std::string& name, const Image& actual, const std::string& driver) {
    const GoldenStore store(TEXGRAPH_GOLDEN_DIR, TEXGRAPH_TEST_OUTPUT_DIR);
    const auto outcome = store.check(name, actual, driver);
    std::cout << outcome.report << std::endl;
    EXPECT_TRUE(outcome.verdict.pass) << outcome.report;
}

void expectWithinBounds(const std::string& name, const Image& actual, const Image& reference, double bound) {
    const Tolerance tolerance{.maxDiff = bound, .fraction = 0.0, .hardFail = bound};
    const auto stats = compareImages(actual, reference, tolerance);
    const auto verdict = judge(stats, tolerance);
    std::string report =
        name + " [bounds " + std::to_string(bound) + "/255 vs CPU reference]: " + stats.describe();
    if (!verdict.pass)
        report += "\n  FAILED: " + verdict.reason +
                  writeFailureImages(TEXGRAPH_TEST_OUTPUT_DIR, name, actual, &reference);
    std::cout << report << std::endl;
    EXPECT_TRUE(verdict.pass) << report;
}

} // namespace texgraph::testing
