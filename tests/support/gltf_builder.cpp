#include "gltf_builder.hpp"

#include "texgraph/error.hpp"
#include "texgraph/view_scene.hpp"

#include <fstream>

namespace texgraph::testing {

namespace {

int componentsOf(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    return 16; // MAT4
}

} // namespace

GltfBuilder::GltfBuilder()
    : document_({{"asset", {{"version", "2.0"}}},
                 {"bufferViews", nlohmann::json::array()},
                 {"accessors", nlohmann::json::array()}}) {}

int GltfBuilder::addAccessor(const std::string& bytes, std::size_t values, int componentType,
                             const std::string& type, bool normalized) {
    while (bin_.size() % 4 != 0)
        bin_.push_back('\0');
    const int view = static_cast<int>(document_["bufferViews"].size());
    document_["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}});
    bin_ += bytes;
    nlohmann::json accessor = {{"bufferView", view},
                               {"componentType", componentType},
                               {"count", values / static_cast<std::size_t>(componentsOf(type))},
                               {"type", type}};
    if (normalized) accessor["normalized"] = true;
    document_["accessors"].push_back(accessor);
    return view;
}

std::filesystem::path GltfBuilder::write(const std::filesystem::path& dir, const std::string& name) const {
    std::filesystem::create_directories(dir);
    nlohmann::json document = document_;
    document["buffers"] = {{{"uri", name + ".bin"}, {"byteLength", bin_.size()}}};
    std::ofstream(dir / (name + ".bin"), std::ios::binary) << bin_;
    const auto file = dir / (name + ".gltf");
    std::ofstream(file) << document.dump(1);
    return file;
}

std::string loadViewSceneError(const std::filesystem::path& file) {
    try {
        loadViewScene(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

} // namespace texgraph::testing
