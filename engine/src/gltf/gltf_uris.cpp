#include "gltf/gltf_uris.hpp"

#include "gltf/gltf_document.hpp"
#include "texgraph/error.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace texgraph {
namespace {

namespace fs = std::filesystem;

// The document's JSON: a .gltf whole, or a .glb's JSON chunk (the first chunk after the 12-byte header) when
// its declared length fits the file, read without the binary chunk that follows (which may be large, and
// which TinyGLTF reads anyway).
std::optional<std::string> documentJson(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    char header[20] = {};
    in.read(header, sizeof header);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got < 4 || std::memcmp(header, "glTF", 4) != 0) {
        in.clear();
        in.seekg(0);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    std::uint32_t length = 0, type = 0;
    std::memcpy(&length, header + 12, 4);
    std::memcpy(&type, header + 16, 4);
    if (got < sizeof header || ec || type != 0x4E4F534Au || length > size - sizeof header)
        return std::nullopt;
    std::string json(length, '\0');
    in.read(json.data(), length);
    if (static_cast<std::size_t>(in.gcount()) != length) return std::nullopt;
    return json;
}

bool inside(const fs::path& folder, const fs::path& target) {
    const fs::path relative = target.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

void checkUris(const nlohmann::json& document, const char* member, const fs::path& path) {
    const auto found = document.find(member);
    if (found == document.end() || !found->is_array()) return;
    std::error_code ec;
    // absolute() of the file, then its folder: a bare file name has an empty parent, which absolute() refuses.
    const fs::path folder = fs::weakly_canonical(fs::absolute(path).parent_path(), ec);
    for (std::size_t i = 0; i < found->size(); ++i) {
        const auto& entry = (*found)[i];
        if (!entry.is_object() || !entry.contains("uri") || !entry["uri"].is_string()) continue;
        const std::string uri = entry["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) continue;
        const std::string where =
            path.string() + ": " + member + "[" + std::to_string(i) + "].uri: \"" + uri + "\"";
        const std::string decoded = percentDecoded(uri);
        // A scheme other than data: (file:, http:) would read from wherever it says.
        const auto colon = decoded.find(':'), slash = decoded.find('/');
        if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
            throw Error(where + " is not a relative file URI or a data URI");
        if (fs::path(decoded).is_absolute())
            throw Error(where + " is an absolute path; only relative URIs are read");
        const fs::path target = fs::weakly_canonical(folder / decoded, ec);
        if (ec || !inside(folder, target))
            throw Error(where + " leads outside the model's folder (" + folder.string() + ")");
        if (!fs::is_regular_file(target, ec)) throw Error(where + ": no such file");
    }
}

} // namespace

void checkExternalUris(const fs::path& path) {
    const auto text = documentJson(path);
    if (!text) return;
    const nlohmann::json document = nlohmann::json::parse(*text, nullptr, false);
    if (document.is_discarded() || !document.is_object()) return;
    checkUris(document, "buffers", path);
    checkUris(document, "images", path);
}

} // namespace texgraph
