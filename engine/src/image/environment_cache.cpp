#include "texgraph/environment_cache.hpp"

#include "texgraph/mipmap.hpp"
#include "util/hash.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace texgraph {
namespace {

// Bumped whenever prefilterEnvironment or this file's layout changes what a file holds, so that files
// written before are never read as today's result.
constexpr std::uint64_t kFilterVersion = 1;
constexpr std::array<char, 8> kMagic = {'T', 'G', 'E', 'N', 'V', 'P', 'F', '2'};

using Key = std::array<char, 32>; // Fnv1a128's hex digest

struct Header {
    std::array<char, 8> magic = kMagic;
    Key key{};
    std::int32_t size = 0, samples = 0, levels = 0, padding = 0;
};

Key keyOf(const EnvironmentImages& map, int size, int samples) {
    Fnv1a128 hash;
    const auto addNumber = [&](std::int64_t value) { hash.addField(std::to_string(value)); };
    addNumber(static_cast<std::int64_t>(kFilterVersion));
    addNumber(static_cast<std::int64_t>(map.kind));
    addNumber(size);
    addNumber(samples);
    for (const Image& layer : map.layers) {
        for (const int field : {layer.width, layer.height, layer.channels, static_cast<int>(layer.colorSpace),
                                static_cast<int>(layer.precision)})
            addNumber(field);
        hash.addField(
            {reinterpret_cast<const char*>(layer.pixels.data()), layer.pixels.size() * sizeof(float)});
    }
    const std::string digest = hash.hexDigest();
    Key key{};
    std::copy_n(digest.begin(), std::min(digest.size(), key.size()), key.begin());
    return key;
}

// The file's levels, or nothing when it is missing or does not match in every respect.
std::optional<PrefilteredEnvironment> read(const std::filesystem::path& file, const Key& key, int size,
                                           int samples) {
    std::ifstream in(file, std::ios::binary);
    Header header;
    if (!in.read(reinterpret_cast<char*>(&header), sizeof header)) return std::nullopt;
    if (header.magic != kMagic || header.key != key || header.size != size || header.samples != samples ||
        header.levels != fullMipLevelCount(size, size))
        return std::nullopt;
    PrefilteredEnvironment result;
    for (auto& face : result.faces)
        for (int level = 0; level < header.levels; ++level) {
            std::array<std::int32_t, 5> shape{}; // width, height, channels, colour space, precision
            if (!in.read(reinterpret_cast<char*>(shape.data()), sizeof shape)) return std::nullopt;
            const int expected = std::max(1, size >> level);
            if (shape[0] != expected || shape[1] != expected || shape[2] < 1 || shape[2] > 4 ||
                (shape[3] != static_cast<int>(ColorSpace::Srgb) &&
                 shape[3] != static_cast<int>(ColorSpace::Linear)) ||
                shape[4] < static_cast<int>(Precision::U8) || shape[4] > static_cast<int>(Precision::S8))
                return std::nullopt;
            Image image(shape[0], shape[1], shape[2], static_cast<ColorSpace>(shape[3]),
                        static_cast<Precision>(shape[4]));
            if (!in.read(reinterpret_cast<char*>(image.pixels.data()),
                         static_cast<std::streamsize>(image.pixels.size() * sizeof(float))))
                return std::nullopt;
            face.push_back(std::move(image));
        }
    if (!in.read(reinterpret_cast<char*>(result.irradiance.data()), sizeof result.irradiance))
        return std::nullopt;
    if (in.peek() != std::ifstream::traits_type::eof()) return std::nullopt;
    return result;
}

void write(const std::filesystem::path& file, const Key& key, int size, int samples,
           const PrefilteredEnvironment& result) {
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    if (error) return;
    // Named by process and thread, so that no two writers share a partial file.
    const auto partial =
        file.parent_path() / (file.filename().string() + "." + std::to_string(getpid()) + "." +
                              std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())));
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        const Header header{.key = key, .size = size, .samples = samples, .levels = result.levelCount()};
        out.write(reinterpret_cast<const char*>(&header), sizeof header);
        for (const auto& face : result.faces)
            for (const Image& level : face) {
                const std::array<std::int32_t, 5> shape = {level.width, level.height, level.channels,
                                                           static_cast<std::int32_t>(level.colorSpace),
                                                           static_cast<std::int32_t>(level.precision)};
                out.write(reinterpret_cast<const char*>(shape.data()), sizeof shape);
                out.write(reinterpret_cast<const char*>(level.pixels.data()),
                          static_cast<std::streamsize>(level.pixels.size() * sizeof(float)));
            }
        out.write(reinterpret_cast<const char*>(result.irradiance.data()), sizeof result.irradiance);
        out.close(); // the last flush can fail too (a full disk)
        if (out.fail()) {
            std::filesystem::remove(partial, error);
            return;
        }
    }
    std::filesystem::rename(partial, file, error);
    if (error) std::filesystem::remove(partial, error);
}

std::filesystem::path fileFor(const Key& key, const std::filesystem::path& cacheDir) {
    return cacheDir / "environments" / (std::string(key.begin(), key.end()) + ".bin");
}

} // namespace

std::filesystem::path environmentCacheFile(const EnvironmentImages& map, int size, int samples,
                                           const std::filesystem::path& cacheDir) {
    return fileFor(keyOf(map, size, samples), cacheDir);
}

PrefilteredEnvironment prefilterEnvironmentCached(const EnvironmentImages& map, int size,
                                                  const std::optional<std::filesystem::path>& cacheDir,
                                                  int samples) {
    if (!cacheDir) return prefilterEnvironment(map, size, samples);
    const Key key = keyOf(map, size, samples);
    const auto file = fileFor(key, *cacheDir);
    if (auto cached = read(file, key, size, samples)) return std::move(*cached);
    PrefilteredEnvironment result = prefilterEnvironment(map, size, samples);
    write(file, key, size, samples, result);
    return result;
}

} // namespace texgraph
