// What TinyGLTF would refuse in a file that uses the compression extensions, given placeholders
// (gltf_prepass.hpp).
#include "gltf/gltf_prepass.hpp"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

namespace texgraph {

std::optional<std::string> withCompressionPlaceholders(const std::string& bytes, bool binary) {
    if (bytes.find("KHR_draco_mesh_compression") == std::string::npos &&
        bytes.find("EXT_meshopt_compression") == std::string::npos)
        return std::nullopt;
    // A .glb: a 12-byte header, then the JSON chunk (length, type, text), then the rest as it is.
    std::size_t jsonStart = 0, jsonLength = bytes.size();
    if (binary) {
        if (bytes.size() < 20) return std::nullopt;
        std::uint32_t length = 0;
        std::memcpy(&length, bytes.data() + 12, 4);
        if (length > bytes.size() - 20) return std::nullopt;
        jsonStart = 20, jsonLength = length;
    }
    nlohmann::json document = nlohmann::json::parse(
        bytes.begin() + static_cast<std::ptrdiff_t>(jsonStart),
        bytes.begin() + static_cast<std::ptrdiff_t>(jsonStart + jsonLength), nullptr, false);
    if (document.is_discarded() || !document.is_object()) return std::nullopt; // TinyGLTF reports it
    bool changed = false;
    const auto isArray = [&](const char* key) { return document.contains(key) && document[key].is_array(); };
    nlohmann::json none = nlohmann::json::array();
    for (auto& buffer : isArray("buffers") ? document["buffers"] : none) {
        if (!buffer.is_object() || buffer.contains("uri") || !buffer["byteLength"].is_number_unsigned())
            continue;
        const auto meshopt = buffer.value("extensions", nlohmann::json::object())
                                 .value("EXT_meshopt_compression", nlohmann::json::object());
        if (!meshopt.value("fallback", false)) continue;
        const std::size_t length = buffer["byteLength"].get<std::size_t>();
        if (length > (std::size_t{1} << 31)) continue; // TinyGLTF refuses it, as it should
        // Base64 of zeros: "AAAA" per three bytes, the last one or two padded.
        std::string uri = "data:application/octet-stream;base64,";
        uri.append(length / 3 * 4, 'A');
        if (length % 3 == 1) uri += "AA==";
        if (length % 3 == 2) uri += "AAA=";
        buffer["uri"] = uri;
        changed = true;
    }
    const auto& meshes = isArray("meshes") && isArray("accessors") ? document["meshes"] : none;
    for (const auto& mesh : meshes)
        for (const auto& primitive : mesh.value("primitives", nlohmann::json::array())) {
            if (!primitive.is_object() || !primitive.contains("indices") ||
                !primitive.at("indices").is_number_unsigned())
                continue;
            const auto draco = primitive.value("extensions", nlohmann::json::object())
                                   .value("KHR_draco_mesh_compression", nlohmann::json::object());
            const std::size_t indices = primitive.at("indices").get<std::size_t>();
            if (!draco.contains("bufferView") || indices >= document["accessors"].size()) continue;
            auto& accessor = document["accessors"][indices];
            if (accessor.is_object() && !accessor.contains("bufferView")) {
                accessor["bufferView"] = draco["bufferView"];
                changed = true;
            }
        }
    if (!changed) return std::nullopt;
    std::string json = document.dump();
    if (!binary) return json;
    while (json.size() % 4 != 0)
        json.push_back(' ');
    std::string glb = bytes.substr(0, 12);
    const auto jsonSize = static_cast<std::uint32_t>(json.size());
    glb.append(reinterpret_cast<const char*>(&jsonSize), 4);
    glb.append(bytes, 16, 4); // the chunk type, "JSON"
    glb += json;
    glb.append(bytes, 20 + jsonLength, std::string::npos);
    const auto total = static_cast<std::uint32_t>(glb.size());
    std::memcpy(glb.data() + 8, &total, 4);
    return glb;
}

} // namespace texgraph
