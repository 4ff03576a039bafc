// Environment maps from files and from each other (environment_sources.hpp): every representation converted
// into every other and back stays close to the closed-form environment; the six cube faces and the cross
// made of them load to the same map, seamless across cube edges (a face turned the wrong way is not); an
// equirectangular HDR loads with its sky up. File tests skip where ../shared is absent.
#include "directions.hpp"
#include "image_compare.hpp"
#include "texgraph/environment_sources.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>

namespace texgraph {
namespace {

namespace fs = std::filesystem;

const fs::path kEnvmaps = fs::path(TEXGRAPH_SHARED_DIR) / "assets" / "envmaps";

std::vector<glm::dvec3> directions(int count, unsigned seed = 11) {
    return testing::randomUnitDirections(count, seed);
}

// RMS over the three channels of the difference of two radiance functions over `sample`.
double rmsDifference(const Radiance& a, const Radiance& b, const std::vector<glm::dvec3>& sample) {
    double sumSquares = 0.0;
    for (const glm::dvec3& d : sample) {
        const glm::dvec3 e = a(d) - b(d);
        sumSquares += glm::dot(e, e) / 3.0;
    }
    return std::sqrt(sumSquares / static_cast<double>(sample.size()));
}

// The closed-form environment clamped to [0, 1]: the sun's HDR peak would otherwise dominate every figure.
glm::dvec3 environment(const glm::dvec3& d) {
    return glm::clamp(proceduralEnvironment(d), 0.0, 1.0);
}

TEST(EnvironmentConversion, EveryRepresentationConvertsToEveryOtherAndBack) {
    const auto sample = directions(3000);
    for (const EnvironmentMapKind from : kEnvironmentMapKinds) {
        const EnvironmentImages source = makeEnvironmentImages(from, 128, environment);
        const double sourceError = rmsDifference(radianceOf(source), environment, sample);
        for (const EnvironmentMapKind to : kEnvironmentMapKinds) {
            if (to == from) continue;
            const EnvironmentImages converted = convertEnvironment(source, to, 128);
            const EnvironmentImages direct = makeEnvironmentImages(to, 128, environment);
            const EnvironmentImages back = convertEnvironment(converted, from, 128);
            const double convertedError = rmsDifference(radianceOf(converted), environment, sample);
            const double directError = rmsDifference(radianceOf(direct), environment, sample);
            const double backError = rmsDifference(radianceOf(back), environment, sample);
            std::cout << environmentMapKindName(from) << " -> " << environmentMapKindName(to) << ": RMS "
                      << convertedError << " (made directly " << directError << "), and back " << backError
                      << " (the source " << sourceError << ")\n";
            // A conversion adds one more resampling: its error stays within the two maps' own errors.
            EXPECT_LT(convertedError, 1.5 * (sourceError + directError)) << environmentMapKindName(to);
            EXPECT_LT(backError, 2.0 * (sourceError + directError)) << environmentMapKindName(to);
        }
    }
}

// Across a cube edge, the lookups just either side come from two faces: on a seamless map they differ about
// as much as two lookups the same small step apart inside a face do.
double edgeJump(const EnvironmentImages& cube) {
    double sum = 0.0;
    int count = 0;
    for (const glm::dvec3& d : directions(2000, 5)) {
        // Push the direction onto the nearest cube edge: its two largest components made equal.
        glm::dvec3 a = glm::abs(d);
        int major = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        int second =
            major == 0 ? (a.y >= a.z ? 1 : 2) : (major == 1 ? (a.x >= a.z ? 0 : 2) : (a.x >= a.y ? 0 : 1));
        glm::dvec3 edge = d;
        edge[second] = std::copysign(a[major], d[second]);
        glm::dvec3 step(0.0);
        step[second] = std::copysign(2e-3, d[second]);
        const glm::dvec3 across = sampleEnvironment(cube, edge + step) - sampleEnvironment(cube, edge - step);
        sum += glm::length(across);
        ++count;
    }
    return sum / count;
}

double interiorStep(const EnvironmentImages& cube) {
    double sum = 0.0;
    int count = 0;
    for (const glm::dvec3& d : directions(2000, 6)) {
        glm::dvec3 a = glm::abs(d);
        const int major = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        glm::dvec3 centre = d / a[major];
        glm::dvec3 step(0.0);
        step[(major + 1) % 3] = 2e-3;
        sum += glm::length(sampleEnvironment(cube, centre + step) - sampleEnvironment(cube, centre - step));
        ++count;
    }
    return sum / count;
}

TEST(EnvironmentFiles, SixFacesAndTheirCrossLoadSeamlessly) {
    const fs::path folder = kEnvmaps / "industrial_pipe_and_valve_01_cube";
    if (!fs::exists(folder)) GTEST_SKIP() << folder.string() << ": ../shared is absent";
    const EnvironmentImages faces = loadCubeFaces(folder);
    ASSERT_EQ(faces.layers.size(), 6u);
    EXPECT_EQ(faces.layers[0].width, 512);

    // The cross the asset's notes describe: +y above +z; -x +z +x -z across; -y below +z.
    const char* names[] = {"px", "nx", "py", "ny", "pz", "nz"};
    const glm::ivec2 cells[] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    Image cross(4 * 512, 3 * 512, 4, ColorSpace::Linear, Precision::F32);
    for (int f = 0; f < 6; ++f) {
        const Image face = readImage(folder / (std::string(names[f]) + ".png"), ColorSpace::Srgb);
        for (int y = 0; y < 512; ++y)
            for (int x = 0; x < 512; ++x) {
                for (int c = 0; c < 3; ++c)
                    cross.at(cells[f].x * 512 + x, cells[f].y * 512 + y, c) = srgbToLinear(face.at(x, y, c));
                cross.at(cells[f].x * 512 + x, cells[f].y * 512 + y, 3) = 1.0f;
            }
    }
    const fs::path crossFile = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "environment-cross.exr";
    fs::create_directories(crossFile.parent_path());
    writeImage(crossFile, cross);
    const EnvironmentImages fromCross = loadCubeCross(crossFile);
    double largest = 0.0;
    for (int f = 0; f < 6; ++f)
        for (std::size_t i = 0; i < faces.layers[f].pixels.size(); ++i)
            largest = std::max(largest, static_cast<double>(std::abs(faces.layers[f].pixels[i] -
                                                                     fromCross.layers[f].pixels[i])));
    EXPECT_LT(largest, 1e-3) << "the cross and the six faces are one map";

    const double jump = edgeJump(faces), step = interiorStep(faces);
    EnvironmentImages turned = faces;
    for (int y = 0; y < 512; ++y) // one face upside down: the mistake the check must see
        for (int x = 0; x < 512; ++x)
            for (int c = 0; c < 4; ++c)
                turned.layers[4].at(x, y, c) = faces.layers[4].at(x, 511 - y, c);
    const double wrongJump = edgeJump(turned);
    std::cout << "across cube edges " << jump << ", the same step inside a face " << step
              << "; with one face turned " << wrongJump << "\n";
    EXPECT_LT(jump, 3.0 * step);
    EXPECT_GT(wrongJump, 1.5 * jump);
}

TEST(EnvironmentFiles, AnEquirectangularHdrLoadsWithItsSkyUp) {
    const fs::path file = kEnvmaps / "venice_sunset_1k" / "venice_sunset_1k.hdr";
    if (!fs::exists(file)) GTEST_SKIP() << file.string() << ": ../shared is absent";
    const Radiance venice = equirectangularRadiance(file);
    glm::dvec3 up(0.0), down(0.0);
    for (const glm::dvec3& d : directions(4000))
        (d.z > 0.0 ? up : down) += venice(d);
    std::cout << "mean radiance above the horizon " << (up.x + up.y + up.z) << ", below "
              << (down.x + down.y + down.z) << "\n";
    EXPECT_GT(up.x + up.y + up.z, down.x + down.y + down.z) << "the sky is the map's +z";
    // As a cube map and back to lat/long: the sun stays where it was.
    const EnvironmentImages cube = makeEnvironmentImages(EnvironmentMapKind::Cube, 128, venice);
    const EnvironmentImages latLong = convertEnvironment(cube, EnvironmentMapKind::LatLong, 128);
    for (const EnvironmentMapKind kind : kEnvironmentMapKinds) { // to look at: each representation of it
        const EnvironmentImages map = convertEnvironment(cube, kind, 128);
        for (std::size_t layer = 0; layer < map.layers.size(); ++layer) {
            Image shown = map.layers[layer];
            for (float& v : shown.pixels)
                v = linearToSrgb(std::clamp(v * 0.5f, 0.0f, 1.0f));
            testing::saveForViewing(shown, "environment-venice",
                                    std::string(environmentMapKindName(kind)) + "-" + std::to_string(layer));
        }
    }
    glm::dvec3 brightestDirect(0.0), brightestConverted(0.0);
    double peakDirect = -1.0, peakConverted = -1.0;
    for (const glm::dvec3& d : directions(20000, 3)) {
        const glm::dvec3 a = venice(d), b = sampleEnvironment(latLong, d);
        if (a.x + a.y + a.z > peakDirect) peakDirect = a.x + a.y + a.z, brightestDirect = d;
        if (b.x + b.y + b.z > peakConverted) peakConverted = b.x + b.y + b.z, brightestConverted = d;
    }
    const double degrees =
        glm::degrees(std::acos(std::clamp(glm::dot(brightestDirect, brightestConverted), -1.0, 1.0)));
    std::cout << "the sun at elevation " << glm::degrees(std::asin(brightestDirect.z))
              << " degrees; after cube and "
              << "lat/long " << degrees << " degrees away\n";
    EXPECT_LT(degrees, 5.0);
    EXPECT_GT(brightestDirect.z, -0.1) << "the sun is not below the horizon";
}

TEST(EnvironmentFiles, MissingAndMisshapenFilesNameThemselves) {
    const fs::path dir = fs::path(TEXGRAPH_TEST_OUTPUT_DIR) / "environment-bad";
    fs::remove_all(dir);
    fs::create_directories(dir);
    try {
        loadCubeFaces(dir);
        FAIL() << "no faces";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("no cube face \"px\""), std::string::npos) << error.what();
    }
    writeImage(dir / "cross.png", Image(30, 20, 4, ColorSpace::Srgb, Precision::U8));
    try {
        loadCubeCross(dir / "cross.png");
        FAIL() << "not a cross";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("4 x 3 square faces, got 30x20"), std::string::npos)
            << error.what();
    }
}

} // namespace
} // namespace texgraph
