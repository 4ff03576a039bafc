// A bake's files, written as a set: all of them, or (after a failure) none of those this call wrote.
#include "texgraph/atomic_file.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image_io.hpp"
#include "texgraph/lightmap_outputs.hpp"

#include <fstream>
#include <iterator>

namespace texgraph::lightmap {
namespace {

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    return std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec) &&
           std::filesystem::equivalent(a, b, ec);
}

std::vector<std::byte> readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot read");
    std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::byte> bytes(chars.size());
    std::transform(chars.begin(), chars.end(), bytes.begin(),
                   [](char c) { return static_cast<std::byte>(c); });
    return bytes;
}

std::span<const std::byte> textBytes(const std::string& text) {
    return {reinterpret_cast<const std::byte*>(text.data()), text.size()};
}

} // namespace

std::vector<std::string> lightmapFileNames(const std::string& stem, int atlasCount,
                                           const std::string& extension) {
    std::vector<std::string> names;
    for (int k = 0; k < atlasCount; ++k) {
        std::string name = stem + "_lightmap";
        if (atlasCount > 1) { // appended piecewise: GCC 12 misreports "_" + std::string as an overflow
            name += '_';
            name += std::to_string(k);
        }
        names.push_back(name + extension);
    }
    return names;
}

std::vector<std::filesystem::path> writeBakeOutputs(const std::filesystem::path& folder,
                                                    const std::string& stem, const BakeResult& result,
                                                    const GltfDocument& document) {
    const int atlasCount = static_cast<int>(result.atlases.size());
    const auto exrNames = lightmapFileNames(stem, atlasCount, ".exr");
    const auto pngNames = lightmapFileNames(stem, atlasCount, ".png");
    const auto textureNames = lightmapFileNames(stem, atlasCount, "_texture.png");
    std::vector<LightmapTexture> textures;
    std::vector<LightmapFiles> lightmaps;
    for (int k = 0; k < atlasCount; ++k) {
        textures.push_back(lightmapTexture(result.atlases[static_cast<std::size_t>(k)]));
        lightmaps.push_back({.exr = exrNames[static_cast<std::size_t>(k)],
                             .png = textureNames[static_cast<std::size_t>(k)],
                             .intensity = textures.back().scale});
    }
    const GltfFiles gltf = document.withLightmapUvs(result.meshes, lightmaps, stem);

    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> copies;
    for (const auto& [relative, source] : gltf.copies)
        if (!sameFile(folder / relative, source)) copies.emplace_back(folder / relative, source);
    std::vector<std::filesystem::path> planned;
    for (int k = 0; k < atlasCount; ++k) {
        planned.push_back(folder / exrNames[static_cast<std::size_t>(k)]);
        planned.push_back(folder / pngNames[static_cast<std::size_t>(k)]);
        planned.push_back(folder / textureNames[static_cast<std::size_t>(k)]);
    }
    for (const auto& copy : copies)
        planned.push_back(copy.first);
    if (!gltf.binName.empty()) planned.push_back(folder / gltf.binName);
    planned.push_back(folder / gltf.gltfName);
    for (const auto& output : planned)
        for (const auto& input : document.inputFiles())
            if (sameFile(output, input))
                throw Error(output.string() + ": would replace an input file of " + document.path().string() +
                            " (choose another output folder)");

    std::vector<std::filesystem::path> written;
    try {
        for (int k = 0; k < atlasCount; ++k) {
            const Atlas& atlas = result.atlases[static_cast<std::size_t>(k)];
            writeImage(folder / exrNames[static_cast<std::size_t>(k)], atlas.irradiance);
            written.push_back(folder / exrNames[static_cast<std::size_t>(k)]);
            writeImage(folder / pngNames[static_cast<std::size_t>(k)], previewImage(atlas));
            written.push_back(folder / pngNames[static_cast<std::size_t>(k)]);
            writeImage(folder / textureNames[static_cast<std::size_t>(k)],
                       textures[static_cast<std::size_t>(k)].image);
            written.push_back(folder / textureNames[static_cast<std::size_t>(k)]);
        }
        for (const auto& [destination, source] : copies) {
            writeFileAtomically(destination, readBytes(source));
            written.push_back(destination);
        }
        if (!gltf.binName.empty()) {
            writeFileAtomically(folder / gltf.binName, gltf.bin);
            written.push_back(folder / gltf.binName);
        }
        // The document last: whoever finds it finds everything it references.
        writeFileAtomically(folder / gltf.gltfName, textBytes(gltf.gltfText));
        written.push_back(folder / gltf.gltfName);
    } catch (...) {
        std::error_code ignored;
        for (const auto& path : written)
            std::filesystem::remove(path, ignored);
        throw;
    }
    return written;
}

} // namespace texgraph::lightmap
