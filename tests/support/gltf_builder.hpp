// A glTF document assembled by a test, accessor by accessor: each call appends raw values to one binary
// buffer (4-byte aligned) with its buffer view and accessor, so that a test can state exactly what a file
// holds (quantized attributes, skins, morph targets, animation keys) and what reading it must give.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace texgraph::testing {

class GltfBuilder {
public:
    GltfBuilder();
    nlohmann::json& document() { return document_; }

    // Appends `values` as an accessor of `type` ("SCALAR", "VEC3", ...) and `componentType` (5120 byte ...
    // 5126 float); the values' C++ type must be that component type. Returns the accessor's index.
    template <typename T>
    int accessor(const std::vector<T>& values, int componentType, const std::string& type,
                 bool normalized = false) {
        std::string bytes(values.size() * sizeof(T), '\0');
        if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
        return addAccessor(bytes, values.size(), componentType, type, normalized);
    }

    // Writes dir/<name>.gltf and dir/<name>.bin; returns the .gltf.
    std::filesystem::path write(const std::filesystem::path& dir, const std::string& name = "scene") const;

private:
    int addAccessor(const std::string& bytes, std::size_t values, int componentType, const std::string& type,
                    bool normalized);
    nlohmann::json document_;
    std::string bin_;
};

// What loadViewScene says of `file`: its error's message, or "no error" where it loads.
std::string loadViewSceneError(const std::filesystem::path& file);

} // namespace texgraph::testing
