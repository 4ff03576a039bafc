#include "shaders/shader_cache.hpp"

#include "shaders/read_file.hpp"
#include "texgraph/atomic_file.hpp"

#include <cstring>
#include <span>
#include <utility>

namespace texgraph::shader {
namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t spirvMagic = 0x07230203;
// A SPIR-V module starts with five header words (magic, version, generator, bound, schema).
constexpr std::size_t spirvHeaderWords = 5;

} // namespace

SpirvDiskCache::SpirvDiskCache(fs::path directory) : directory_(std::move(directory)) {}

fs::path SpirvDiskCache::pathOf(const std::string& key) const {
    return directory_ / (key + ".spv");
}

std::optional<std::vector<std::uint32_t>> SpirvDiskCache::load(const std::string& key) const {
    const auto bytes = readWholeFile(pathOf(key));
    if (!bytes || bytes->size() % sizeof(std::uint32_t) != 0 ||
        bytes->size() < spirvHeaderWords * sizeof(std::uint32_t))
        return std::nullopt;
    // The cache is per machine, so the words are in this machine's byte order, as they were written.
    std::vector<std::uint32_t> words(bytes->size() / sizeof(std::uint32_t));
    std::memcpy(words.data(), bytes->data(), bytes->size());
    if (words.front() != spirvMagic) return std::nullopt;
    return words;
}

void SpirvDiskCache::store(const std::string& key, const std::vector<std::uint32_t>& spirv) const {
    // Other processes may read the entry at any moment: they must see the old file or the whole new one.
    writeFileAtomically(pathOf(key), std::as_bytes(std::span(spirv)));
}

} // namespace texgraph::shader
