// Golden images under tests/golden/, with per-case tolerances in tests/golden/tolerances.json and the driver
// that made them in tests/golden/ENVIRONMENT.json. Three tiers:
//   exact     byte-identical on the recorded driver; on another driver the case's "other_driver" tolerance
//   tolerant  max per-channel difference, fraction of pixels allowed above it, hard-fail bound
//   (bounds checks against a CPU reference do not use goldens: see expectWithinBounds)
// Goldens are only written when TEXGRAPH_UPDATE_GOLDEN=1 (./texgraph test --update-golden), never because a
// comparison failed.
#pragma once

#include "image_compare.hpp"
#include "texgraph/image.hpp"

#include <filesystem>
#include <string>

namespace texgraph::testing {

struct GoldenCase {
    bool exact = false;
    Tolerance tolerance;   // tolerant tier
    Tolerance otherDriver; // exact tier on a driver other than the recorded one
};

struct GoldenOutcome {
    Verdict verdict;
    ImageStats stats;
    std::string report; // everything a reader needs: stats, tier, and on failure the paths written
    bool updated = false;
};

class GoldenStore {
public:
    GoldenStore(std::filesystem::path goldenDir, std::filesystem::path outputDir);

    // `driver` identifies the renderer that produced `actual` (Context::capabilities().driverInfo).
    GoldenOutcome check(const std::string& name, const Image& actual, const std::string& driver) const;

    GoldenCase caseFor(const std::string& name) const; // throws when the case has no entry
    std::string recordedDriver() const;
    std::string recordedGallivmPerf() const;

private:
    std::filesystem::path goldenDir_;
    std::filesystem::path outputDir_;
};

bool updatingGoldens();

// GoogleTest front end: compares with the repository's goldens and reports through EXPECT.
void expectMatchesGolden(const std::string& name, const Image& actual, const std::string& driver);

// Writes `actual` (and, with `expected`, it and their difference) under `outputDir` as <name>-actual,
// -expected and -diff; returns the lines that name the files, for a failure report.
std::string writeFailureImages(const std::filesystem::path& outputDir, const std::string& name,
                               const Image& actual, const Image* expected);

// Bounds tier: every value of `actual` within `bound` (in 1/255 units) of `reference`; prints the statistics
// and writes actual/expected/difference images on failure.
void expectWithinBounds(const std::string& name, const Image& actual, const Image& reference, double bound);

} // namespace texgraph::testing
