#include "texgraph/environment_cache.hpp"

#include "texgraph/mipmap.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <span>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace texgraph {
namespace {

// Bumped whenever prefilterEnvironment or this file's layout changes what a file holds, so that files
// written before are never read as today's result.
constexpr std::uint64_t kFilterVersion = 1;
constexpr std::array<char, 8> kMagic = {'T', 'G', 'E', 'N', 'V', 'P', 'F', '1'};

// FNV-1a over 8-byte words (the tail byte by byte), 64 bits: a name for the inputs, not a defence against
// anyone; a word at a time keeps a large map's key to a few milliseconds.
struct Hash {
    std::uint64_t value = 1469598103934665603ull;
    void add(std::span<const std::byte> bytes) {
        std::size_t i = 0;
        for (; i + 8 <= bytes.size(); i += 8) {
            std::uint64_t word;
            std::memcpy(&word, bytes.data() + i, 8);
            value = (value ^ word) * 1099511628211ull;
        }
        for (; i < bytes.size(); ++i)
            value = (value ^ static_cast<std::uint64_t>(bytes[i])) * 1099511628211ull;
    }
    template <typename T>
    void add(const T& scalar) {
        add(std::as_bytes(std::span(&scalar, 1)));
    }
};

struct Header {
    std::array<char, 8> magic = kMagic;
    std::uint64_t key = 0;
    std::int32_t size = 0, samples = 0, levels = 0, padding = 0;
};

std::uint64_t keyOf(const EnvironmentImages& map, int size, int samples) {
    Hash hash;
    hash.add(kFilterVersion);
    hash.add(static_cast<std::int32_t>(map.kind));
    hash.add(static_cast<std::int32_t>(size));
    hash.add(static_cast<std::int32_t>(samples));
    for (const Image& layer : map.layers) {
        for (const int field : {layer.width, layer.height, layer.channels, static_cast<int>(layer.colorSpace),
                                static_cast<int>(layer.precision)})
            hash.add(static_cast<std::int32_t>(field));
        hash.add(std::as_bytes(std::span(layer.pixels)));
    }
    return hash.value;
}

// The file's levels, or nothing when it is missing or does not match in every respect.
std::optional<PrefilteredEnvironment> read(const std::filesystem::path& file, std::uint64_t key, int size,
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

void write(const std::filesystem::path& file, std::uint64_t key, int size, int samples,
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

std::filesystem::path fileFor(std::uint64_t key, const std::filesystem::path& cacheDir) {
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.bin", static_cast<unsigned long long>(key));
    return cacheDir / "environments" / name;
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
    const std::uint64_t key = keyOf(map, size, samples);
    const auto file = fileFor(key, *cacheDir);
    if (auto cached = read(file, key, size, samples)) return std::move(*cached);
    PrefilteredEnvironment result = prefilterEnvironment(map, size, samples);
    write(file, key, size, samples, result);
    return result;
}

} // namespace texgraph
