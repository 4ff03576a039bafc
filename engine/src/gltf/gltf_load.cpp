// Reading a glTF document: TinyGLTF parses it, and the scene's triangle primitives are taken to world space.
#include "gltf/gltf_accessor.hpp"
#include "gltf/gltf_document.hpp"
#include "gltf/gltf_draco.hpp"
#include "gltf/gltf_images.hpp"
#include "gltf/gltf_meshopt.hpp"
#include "gltf/gltf_prepass.hpp"
#include "gltf/gltf_uris.hpp"
#include "texgraph/error.hpp"
#include "texgraph/image.hpp"
#include "texgraph/image_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

namespace texgraph {
namespace {

// TinyGLTF's messages come as lines ending in "\n"; one line each.
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) result.push_back(line);
    return result;
}

std::string joined(const std::vector<std::string>& parts) {
    std::string text;
    for (const auto& part : parts)
        text += (text.empty() ? "" : "; ") + part;
    return text.empty() ? "unknown error" : text;
}

bool isDataUri(const std::string& uri) {
    return uri.rfind("data:", 0) == 0;
}

const char* modeName(int mode) {
    static const char* const names[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                        "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
    return mode >= 0 && mode <= 6 ? names[mode] : "unknown";
}

int attribute(const tinygltf::Primitive& primitive, const std::string& name) {
    const auto found = primitive.attributes.find(name);
    return found == primitive.attributes.end() ? -1 : found->second;
}

std::filesystem::path resolveUri(const std::filesystem::path& document, const std::string& uri) {
    return document.parent_path() / percentDecoded(uri);
}

// The image file a material's texture reads, where it is one (an embedded image is not): empty otherwise.
std::filesystem::path textureFile(const GltfDocument::Impl& impl, int textureIndex) {
    const auto& model = impl.model;
    if (textureIndex < 0 || textureIndex >= static_cast<int>(model.textures.size())) return {};
    const int source = model.textures[static_cast<std::size_t>(textureIndex)].source;
    if (source < 0 || source >= static_cast<int>(model.images.size())) return {};
    const std::string& uri = model.images[static_cast<std::size_t>(source)].uri;
    if (uri.empty() || isDataUri(uri)) return {};
    return resolveUri(impl.path, uri);
}

lightmap::SceneMesh worldMesh(const GltfDocument::Impl& impl, const GltfInstance& instance) {
    const tinygltf::Primitive& primitive = impl.model.meshes[static_cast<std::size_t>(instance.mesh)]
                                               .primitives[static_cast<std::size_t>(instance.primitive)];
    const std::string what = impl.primitiveName(instance);
    if (primitive.mode != TINYGLTF_MODE_TRIANGLES)
        throw Error(what + ": mode " + std::to_string(primitive.mode) + " (" + modeName(primitive.mode) +
                    ") is not supported: only triangle lists (mode 4) can be light-mapped");
    const int positionAccessor = attribute(primitive, "POSITION");
    if (positionAccessor < 0) throw Error(what + ": has no POSITION attribute");
    const std::vector<glm::vec3> positions =
        readVec3(impl.model, positionAccessor, AccessorUse::Position, what + " POSITION");
    auto sameCount = [&](std::size_t count, const char* name) {
        if (count != positions.size())
            throw Error(what + " " + name + ": " + std::to_string(count) + " elements, but POSITION has " +
                        std::to_string(positions.size()));
    };
    std::vector<glm::vec3> normals;
    if (const int a = attribute(primitive, "NORMAL"); a >= 0) {
        normals = readVec3(impl.model, a, AccessorUse::Normal, what + " NORMAL");
        sameCount(normals.size(), "NORMAL");
    }
    // TEXCOORD_0 .. TEXCOORD_3 into the mesh's four UV sets.
    std::array<std::vector<glm::vec2>, kUvSets> uvs;
    for (int set = 0; set < kUvSets; ++set) {
        const std::string name = "TEXCOORD_" + std::to_string(set);
        if (const int a = attribute(primitive, name); a >= 0) {
            uvs[static_cast<std::size_t>(set)] = readTexCoords(impl.model, a, what + " " + name);
            sameCount(uvs[static_cast<std::size_t>(set)].size(), name.c_str());
        }
    }
    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = readIndices(impl.model, primitive.indices, positions.size(), what + " indices");
    } else {
        indices.resize(positions.size());
        std::iota(indices.begin(), indices.end(), 0u);
    }
    if (indices.size() % 3 != 0)
        throw Error(what + ": " + std::to_string(indices.size()) + " indices do not make whole triangles");

    lightmap::SceneMesh mesh;
    mesh.name = what;
    const glm::dmat3 linear(instance.world);
    const double determinant = glm::determinant(linear);
    // Normals transform by the inverse transpose; a singular matrix flattens the mesh, and face normals
    // (zero vertex normals) are all that is left.
    const glm::dmat3 normalMatrix =
        determinant != 0.0 ? glm::transpose(glm::inverse(linear)) : glm::dmat3(0.0);
    mesh.geometry.vertices.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        Vertex& vertex = mesh.geometry.vertices[v];
        vertex.position = glm::vec3(instance.world * glm::dvec4(positions[v], 1.0));
        vertex.normal = glm::vec3(0.0f);
        if (!normals.empty()) {
            const glm::dvec3 n = normalMatrix * glm::dvec3(normals[v]);
            const double length = glm::length(n);
            if (length > 0.0) vertex.normal = glm::vec3(n / length);
        }
        for (int set = 0; set < kUvSets; ++set)
            if (!uvs[static_cast<std::size_t>(set)].empty())
                uvSet(vertex, set) = uvs[static_cast<std::size_t>(set)][v];
    }
    mesh.geometry.indices = std::move(indices);
    if (instance.mirrored) // keep triangles counter-clockwise about their front side in world space
        for (std::size_t t = 0; t + 2 < mesh.geometry.indices.size(); t += 3)
            std::swap(mesh.geometry.indices[t + 1], mesh.geometry.indices[t + 2]);
    // The surface's derivatives by uv0 and a tangent frame from them (glTF files often carry no TANGENT).
    if (!uvs[0].empty()) computeSurfaceDerivatives(mesh.geometry, false);
    if (primitive.material >= 0 && primitive.material < static_cast<int>(impl.model.materials.size())) {
        const auto& material = impl.model.materials[static_cast<std::size_t>(primitive.material)];
        mesh.baseColorTexture = textureFile(impl, material.pbrMetallicRoughness.baseColorTexture.index);
        mesh.normalTexture = textureFile(impl, material.normalTexture.index);
        mesh.normalScale = static_cast<float>(material.normalTexture.scale);
        mesh.emissiveTexture = textureFile(impl, material.emissiveTexture.index);
        const auto& pbr = material.pbrMetallicRoughness;
        const auto factor = [](const std::vector<double>& values) {
            return values.size() >= 3 ? glm::dvec3(values[0], values[1], values[2]) : glm::dvec3(1.0);
        };
        mesh.albedo = glm::clamp(factor(pbr.baseColorFactor), 0.0, 1.0) *
                      (1.0 - std::clamp(pbr.metallicFactor, 0.0, 1.0));
        double strength = 1.0;
        if (const auto found = material.extensions.find("KHR_materials_emissive_strength");
            found != material.extensions.end() && found->second.Has("emissiveStrength") &&
            found->second.Get("emissiveStrength").IsNumber())
            strength = std::max(0.0, found->second.Get("emissiveStrength").GetNumberAsDouble());
        mesh.emission = glm::max(factor(material.emissiveFactor), 0.0) * strength;
    }
    return mesh;
}

} // namespace

std::string percentDecoded(const std::string& uri) {
    std::string decoded;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            decoded += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    return decoded;
}

GltfDocument::GltfDocument(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GltfDocument::GltfDocument(GltfDocument&&) noexcept = default;
GltfDocument& GltfDocument::operator=(GltfDocument&&) noexcept = default;
GltfDocument::~GltfDocument() = default;

std::unique_ptr<GltfDocument::Impl> readGltfFile(const std::filesystem::path& path,
                                                 std::vector<std::string>* warnings, bool decodeImages) {
    auto impl = std::make_unique<GltfDocument::Impl>();
    impl->path = path;
    impl->name = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(impl->name + ": no such file");
    checkExternalUris(path); // before TinyGLTF reads any file the document names

    tinygltf::TinyGLTF loader;
    GltfImageReader reader{
        .source = impl->name, .encoded = &impl->encodedImages, .error = {}, .decode = decodeImages};
    loader.SetImageLoader(&readGltfImage, &reader);
    std::string error, warning;
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool binary = extension == ".glb";
    // The file is read once, here: the compression pre-pass looks at it, and TinyGLTF parses it (or the
    // pre-pass's copy) from memory, relative to its folder as its own file loaders would.
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file) throw Error(impl->name + ": cannot read glTF: the file cannot be opened");
    std::string bytes(static_cast<std::size_t>(file.tellg()), '\0');
    file.seekg(0);
    if (!file.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
        throw Error(impl->name + ": cannot read glTF: reading the file failed");
    if (bytes.empty()) throw Error(impl->name + ": cannot read glTF: Empty file.");
    const std::optional<std::string> placeheld = withCompressionPlaceholders(bytes, binary);
    const std::string& text = placeheld ? *placeheld : bytes;
    const auto size = static_cast<unsigned int>(text.size());
    const std::string base = path.parent_path().string();
    const bool loaded =
        binary ? loader.LoadBinaryFromMemory(&impl->model, &error, &warning,
                                             reinterpret_cast<const unsigned char*>(text.data()), size, base)
               : loader.LoadASCIIFromString(&impl->model, &error, &warning, text.data(), size, base);
    if (!reader.error.empty()) throw Error(reader.error);
    if (!loaded) throw Error(impl->name + ": cannot read glTF: " + joined(lines(error)));
    if (warnings)
        for (const auto& line : lines(warning))
            warnings->push_back(impl->name + ": " + line);
    impl->encodedImages.resize(impl->model.images.size());
    // Before anything reads an accessor: a compressed primitive's accessors have no data until decoded.
    decodeMeshoptViews(impl->model, impl->name);
    decodeDracoPrimitives(impl->model, impl->name);

    impl->inputFiles.push_back(path);
    for (const auto& buffer : impl->model.buffers)
        if (!buffer.uri.empty() && !isDataUri(buffer.uri))
            impl->inputFiles.push_back(resolveUri(path, buffer.uri));
    for (const auto& image : impl->model.images)
        if (!image.uri.empty() && !isDataUri(image.uri))
            impl->inputFiles.push_back(resolveUri(path, image.uri));

    impl->instances = sceneInstances(impl->model, impl->name);
    return impl;
}

GltfDocument GltfDocument::load(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    GltfDocument document(readGltfFile(path, warnings, true));
    (void)document.sceneMeshes(); // every error in the meshes now, before anything is baked
    return document;
}

const std::filesystem::path& GltfDocument::path() const {
    return impl_->path;
}

std::vector<std::filesystem::path> GltfDocument::inputFiles() const {
    return impl_->inputFiles;
}

std::vector<lightmap::SceneMesh> GltfDocument::sceneMeshes() const {
    std::vector<lightmap::SceneMesh> meshes;
    for (const GltfInstance& instance : impl_->instances)
        meshes.push_back(worldMesh(*impl_, instance));
    return meshes;
}

lightmap::LightSet GltfDocument::lights() const {
    lightmap::LightSet set;
    const auto& model = impl_->model;
    visitSceneNodes(model, impl_->name, [&](int index, const glm::dmat4& world) {
        const auto& extensions = model.nodes[static_cast<std::size_t>(index)].extensions;
        const auto found = extensions.find("KHR_lights_punctual");
        if (found == extensions.end() || !found->second.Has("light")) return;
        const int light = found->second.Get("light").GetNumberAsInt();
        if (light < 0 || light >= static_cast<int>(model.lights.size()))
            throw Error(impl_->name + ": node " + std::to_string(index) + ": light " + std::to_string(light) +
                        " does not exist");
        const tinygltf::Light& source = model.lights[static_cast<std::size_t>(light)];
        const glm::dvec3 color = source.color.size() == 3
                                     ? glm::dvec3(source.color[0], source.color[1], source.color[2])
                                     : glm::dvec3(1.0);
        const glm::dvec3 position(world * glm::dvec4(0, 0, 0, 1));
        const glm::dvec3 direction = glm::dmat3(world) * glm::dvec3(0, 0, -1); // lights shine down their -z
        if (source.type == "point")
            set.lights.push_back(
                lightmap::PointLight{.position = position, .color = color, .intensity = source.intensity});
        else if (source.type == "spot")
            set.lights.push_back(
                lightmap::SpotLight{.position = position,
                                    .direction = direction,
                                    .innerConeDegrees = glm::degrees(source.spot.innerConeAngle),
                                    .outerConeDegrees = glm::degrees(source.spot.outerConeAngle),
                                    .color = color,
                                    .intensity = source.intensity});
        else if (source.type == "directional")
            set.lights.push_back(lightmap::DirectionalLight{
                .direction = direction, .color = color, .irradiance = source.intensity});
        else
            throw Error(impl_->name + ": light " + std::to_string(light) + ": unknown type \"" + source.type +
                        "\"");
    });
    return set;
}

void applyTextureMeans(std::vector<lightmap::SceneMesh>& meshes, std::vector<std::string>& warnings) {
    std::map<std::filesystem::path, std::optional<glm::dvec3>> means;
    const auto meanOf = [&](const std::filesystem::path& file) -> std::optional<glm::dvec3> {
        if (file.empty()) return std::nullopt;
        if (const auto found = means.find(file); found != means.end()) return found->second;
        std::optional<glm::dvec3> mean;
        try {
            const Image image = readImage(file, ColorSpace::Srgb);
            glm::dvec3 sum(0.0);
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x)
                    for (int c = 0; c < 3; ++c) {
                        const float value = image.at(x, y, std::min(c, image.channels - 1));
                        sum[c] += image.colorSpace == ColorSpace::Srgb ? srgbToLinear(value) : value;
                    }
            const double texels = static_cast<double>(image.width) * image.height;
            if (texels > 0.0) mean = sum / texels;
        } catch (const Error& error) {
            warnings.push_back(std::string(error.what()) + ": its mean colour is taken as 1");
        }
        means.emplace(file, mean);
        return mean;
    };
    for (lightmap::SceneMesh& mesh : meshes) {
        if (mesh.albedo != glm::dvec3(0.0))
            if (const auto mean = meanOf(mesh.baseColorTexture)) mesh.albedo *= *mean;
        if (mesh.emission != glm::dvec3(0.0))
            if (const auto mean = meanOf(mesh.emissiveTexture)) mesh.emission *= *mean;
    }
}

} // namespace texgraph
