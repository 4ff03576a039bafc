// The on-disk prefiltered environment: the same bits as filtering afresh, one file per distinct input, and
// a damaged or foreign file ignored and replaced rather than read.
#include "texgraph/environment_cache.hpp"
#include "texgraph/environment_sources.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace texgraph {
namespace {

namespace fs = std::filesystem;

fs::path freshDirectory(const std::string& name) {
    const auto dir = fs::temp_directory_path() / ("texgraph-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    return dir;
}

void expectSameBits(const PrefilteredEnvironment& a, const PrefilteredEnvironment& b) {
    ASSERT_EQ(a.levelCount(), b.levelCount());
    for (std::size_t f = 0; f < 6; ++f)
        for (std::size_t level = 0; level < a.faces[f].size(); ++level) {
            const Image& x = a.faces[f][level];
            const Image& y = b.faces[f][level];
            ASSERT_EQ(x.width, y.width);
            ASSERT_EQ(x.channels, y.channels);
            EXPECT_EQ(x.colorSpace, y.colorSpace);
            EXPECT_EQ(x.precision, y.precision);
            EXPECT_EQ(0, std::memcmp(x.pixels.data(), y.pixels.data(), x.pixels.size() * sizeof(float)))
                << "face " << f << " level " << level;
        }
    EXPECT_EQ(0, std::memcmp(a.irradiance.data(), b.irradiance.data(), sizeof a.irradiance));
}

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const EnvironmentImages& sky() {
    static const EnvironmentImages map =
        makeEnvironment(EnvironmentMapKind::Cube, 16, EnvironmentOrigin::Procedural, {});
    return map;
}

TEST(EnvironmentCache, StoredLevelsReadBackAsTheSameBits) {
    const auto dir = freshDirectory("environment-cache");
    const auto fresh = prefilterEnvironment(sky(), 16, 8);
    const auto file = environmentCacheFile(sky(), 16, 8, dir);
    EXPECT_FALSE(fs::exists(file));
    expectSameBits(prefilterEnvironmentCached(sky(), 16, dir, 8), fresh);
    ASSERT_TRUE(fs::exists(file)) << "the first call stores the result";
    const auto written = fs::last_write_time(file);
    expectSameBits(prefilterEnvironmentCached(sky(), 16, dir, 8), fresh);
    EXPECT_EQ(fs::last_write_time(file), written) << "the second call reads the file, it does not rewrite it";
    expectSameBits(prefilterEnvironmentCached(sky(), 16, std::nullopt, 8), fresh);
    fs::remove_all(dir);
}

TEST(EnvironmentCache, EveryInputNamesItsOwnFile) {
    const auto dir = freshDirectory("environment-cache-keys");
    EnvironmentImages brighter = sky();
    brighter.layers[3].pixels[5] += 0.25f;
    const fs::path files[] = {environmentCacheFile(sky(), 16, 8, dir), environmentCacheFile(sky(), 8, 8, dir),
                              environmentCacheFile(sky(), 16, 16, dir),
                              environmentCacheFile(brighter, 16, 8, dir)};
    for (std::size_t i = 0; i < std::size(files); ++i)
        for (std::size_t j = i + 1; j < std::size(files); ++j)
            EXPECT_NE(files[i], files[j]) << i << " and " << j;
}

TEST(EnvironmentCache, DamagedFilesAreReplacedNotRead) {
    const auto dir = freshDirectory("environment-cache-damaged");
    const auto fresh = prefilterEnvironment(sky(), 16, 8);
    const auto file = environmentCacheFile(sky(), 16, 8, dir);
    (void)prefilterEnvironmentCached(sky(), 16, dir, 8);
    const auto whole = fs::file_size(file);
    const std::string original = contents(file);
    for (const auto damage : {whole / 2, whole - 1, whole + 4, std::uintmax_t{0}}) {
        if (damage > whole) {
            std::ofstream(file, std::ios::binary | std::ios::app) << "junk";
        } else {
            fs::resize_file(file, damage);
        }
        expectSameBits(prefilterEnvironmentCached(sky(), 16, dir, 8), fresh);
        EXPECT_EQ(contents(file), original) << "a damaged file (" << damage << " bytes) is written anew";
    }
    // A whole file whose header names other inputs (its key altered) is not read either.
    {
        std::fstream edit(file, std::ios::binary | std::ios::in | std::ios::out);
        edit.seekp(8);
        edit.put(static_cast<char>(original[8] ^ 0x5a));
    }
    ASSERT_NE(contents(file), original);
    expectSameBits(prefilterEnvironmentCached(sky(), 16, dir, 8), fresh);
    EXPECT_EQ(contents(file), original) << "a file with another key is written anew";
    fs::remove_all(dir);
}

} // namespace
} // namespace texgraph
