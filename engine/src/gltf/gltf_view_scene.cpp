// loadViewScene: a glTF file read, checked and reduced to what its scene draws, with only the images that
// the drawn materials use decoded, each once.
#include "gltf/gltf_images.hpp"
#include "gltf/gltf_view_parts.hpp"
#include "texgraph/error.hpp"
#include "texgraph/view_analysis.hpp"

#include <algorithm>
#include <future>
#include <limits>

namespace texgraph {
namespace {

bool supported(const std::string& extension) {
    return gltfExtensionSupport(extension) != nullptr;
}

void checkExtensions(const tinygltf::Model& model, const std::string& source,
                     std::vector<std::string>& warnings) {
    std::string missing;
    for (const auto& extension : model.extensionsRequired)
        if (!supported(extension)) missing += (missing.empty() ? "" : ", ") + extension;
    if (!missing.empty())
        throw Error(source + ": extensionsRequired: texgraph does not implement " + missing);
    for (const auto& extension : model.extensionsUsed)
        if (!supported(extension))
            warnings.push_back(source + ": extensionsUsed: " + extension +
                               " is not implemented and is ignored");
}

// Adds the file's name to a message that names only a JSON path.
template <typename Read>
auto named(const std::string& source, Read read) {
    try {
        return read();
    } catch (const Error& e) {
        throw Error(source + ": " + e.what());
    }
}

} // namespace

const GltfExtensionSupport* gltfExtensionSupport(std::string_view name) {
    for (const auto& extension : kSupportedGltfExtensions)
        if (extension.name == name) return &extension;
    return nullptr;
}

std::string_view alphaModeName(AlphaMode mode) {
    switch (mode) {
    case AlphaMode::Opaque:
        return "OPAQUE";
    case AlphaMode::Mask:
        return "MASK";
    case AlphaMode::Blend:
        return "BLEND";
    }
    return "?";
}

std::string_view materialSlotName(MaterialSlot slot) {
    static constexpr std::string_view names[kMaterialSlotCount] = {
        "baseColor",    "metallicRoughness",  "normal",          "occlusion",  "emissive",
        "clearcoat",    "clearcoatRoughness", "clearcoatNormal", "sheenColor", "sheenRoughness",
        "transmission", "specular",           "specularColor"};
    return names[static_cast<std::size_t>(slot)];
}

ColorSpace materialSlotColorSpace(MaterialSlot slot) {
    return slot == MaterialSlot::BaseColor || slot == MaterialSlot::Emissive ||
                   slot == MaterialSlot::SheenColor || slot == MaterialSlot::SpecularColor
               ? ColorSpace::Srgb
               : ColorSpace::Linear;
}

const ViewMaterial& ViewScene::materialOf(const ViewPrimitive& primitive) const {
    static const ViewMaterial defaultMaterial{.name = "(default material)"};
    return primitive.material >= 0 ? materials[static_cast<std::size_t>(primitive.material)]
                                   : defaultMaterial;
}

void ViewScene::sortBackToFront(std::vector<int>& order, const glm::mat4& view) const {
    const auto viewDepth = [&](int p) {
        const ViewPrimitive& primitive = primitives[static_cast<std::size_t>(p)];
        return (view * glm::vec4(0.5f * (primitive.boundsMin + primitive.boundsMax), 1.0f)).z;
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return viewDepth(a) < viewDepth(b); });
}

void selectMaterialVariant(ViewScene& scene, int variant) {
    scene.materialVariant = variant;
    for (ViewPrimitive& primitive : scene.primitives)
        primitive.material =
            variant >= 0 && static_cast<std::size_t>(variant) < primitive.variantMaterials.size()
                ? primitive.variantMaterials[static_cast<std::size_t>(variant)]
                : primitive.fileMaterial;
}

namespace {

std::vector<std::string> variantNames(const tinygltf::Model& model) {
    std::vector<std::string> names;
    const auto found = model.extensions.find("KHR_materials_variants");
    if (found == model.extensions.end()) return names;
    const auto& variants = found->second.Get("variants");
    for (std::size_t v = 0; v < variants.ArrayLen(); ++v) {
        const auto& name = variants.Get(static_cast<int>(v)).Get("name");
        names.push_back(name.IsString() ? name.Get<std::string>() : "variant " + std::to_string(v));
    }
    return names;
}

// A variant by name, else by index; throws listing the file's variants.
int variantIndex(const ViewScene& scene, const std::string& wanted, const std::string& source) {
    for (std::size_t v = 0; v < scene.materialVariants.size(); ++v)
        if (scene.materialVariants[v] == wanted) return static_cast<int>(v);
    if (!wanted.empty() && wanted.size() < 7 && wanted.find_first_not_of("0123456789") == std::string::npos &&
        std::stoi(wanted) < static_cast<int>(scene.materialVariants.size()))
        return std::stoi(wanted);
    std::string names;
    for (std::size_t v = 0; v < scene.materialVariants.size(); ++v)
        names += (names.empty() ? "" : ", ") + std::to_string(v) + " \"" + scene.materialVariants[v] + "\"";
    throw Error(source + ": has no material variant \"" + wanted + "\" (" +
                (names.empty() ? std::string("it has no KHR_materials_variants") : "variants: " + names) +
                ")");
}

} // namespace

ViewScene loadViewScene(const std::filesystem::path& path, const LoadProgressCallback& progress,
                        const ViewLoadOptions& options) {
    ViewScene scene;
    scene.path = path;
    const auto document = readGltfFile(path, &scene.warnings, false);
    const std::string& source = document->name;
    const tinygltf::Model& model = document->model;
    checkExtensions(model, source, scene.warnings);
    scene.textures = named(source, [&] { return viewTextures(model); });
    scene.materials = named(source, [&] { return viewMaterials(model); });
    scene.cameras = viewCameras(model, source);
    scene.lights = viewLights(model, source);
    scene.primitives = viewPrimitives(*document, scene.warnings);
    if (scene.primitives.empty()) throw Error(source + ": the scene draws no triangles");
    scene.nodes = viewNodes(model, scene.nodeOrder);
    for (std::size_t c = 0; c < scene.cameras.size(); ++c)
        scene.nodes[static_cast<std::size_t>(scene.cameras[c].node)].camera = static_cast<int>(c);
    scene.skins = viewSkins(model, source);
    scene.animations = viewAnimations(model, source, scene.warnings);
    scene.extensionsUsed = model.extensionsUsed;
    scene.extensionsRequired = model.extensionsRequired;
    scene.materialVariants = variantNames(model);
    const int variant =
        options.materialVariant.empty() ? -1 : variantIndex(scene, options.materialVariant, source);

    for (std::size_t i = 0; i < model.images.size(); ++i)
        scene.images.push_back(
            {.label = gltfImageLabel(source, model.images[i], static_cast<int>(i)), .pixels = {}});
    // What the scene needs decides what is decoded and which meshes get tangents; the shading does not
    // change which textures are read.
    // With every variant, what any of them needs.
    std::vector<int> variants{variant};
    if (options.everyVariant)
        for (int v = -1; v < static_cast<int>(scene.materialVariants.size()); ++v)
            if (v != variant) variants.push_back(v);
    ViewAnalysis analysis;
    for (std::size_t k = 0; k < variants.size(); ++k) {
        selectMaterialVariant(scene, variants[k]);
        const ViewAnalysis of = analyseViewScene(scene, ViewShading::Pbr);
        for (std::size_t p = 0; p < scene.primitives.size(); ++p)
            if (of.keyOf(p).has(MaterialSlot::Normal)) ensureTangents(scene.primitives[p]);
        if (k == 0) {
            analysis = of;
            continue;
        }
        for (std::size_t i = 0; i < scene.images.size(); ++i) {
            analysis.imagesUsed[i] = analysis.imagesUsed[i] || of.imagesUsed[i];
            analysis.imagesAsColor[i] = analysis.imagesAsColor[i] || of.imagesAsColor[i];
        }
    }
    selectMaterialVariant(scene, variant);
    // What a pose starts from: each deformed mesh as read, with its tangents.
    for (auto& primitive : scene.primitives)
        if (primitive.deformation) {
            auto deformation = std::make_shared<PrimitiveDeformation>(*primitive.deformation);
            deformation->rest = primitive.mesh.vertices;
            primitive.deformation = std::move(deformation);
        }
    poseViewScene(scene, 0.0, kNoAnimation); // skins and morph weights at rest; the scene's bounds
    // The used images decoded on every core at once; each result lands in its own slot.
    std::vector<std::pair<std::size_t, std::future<Image>>> decoding;
    for (std::size_t i = 0; i < scene.images.size(); ++i) {
        if (!analysis.imagesUsed[i]) continue;
        const auto& bytes = document->encodedImages[i];
        if (bytes.empty()) throw Error(scene.images[i].label + ": no image data");
        // Tagged with the colour space of its use (colour where it has one), so that the renderer can
        // upload it as it is; the values are the file's either way.
        const ColorSpace space = analysis.imagesAsColor[i] ? ColorSpace::Srgb : ColorSpace::Linear;
        decoding.emplace_back(
            i, std::async(std::launch::async, [&image = model.images[i], data = bytes.data(),
                                               size = bytes.size(), &label = scene.images[i].label, space] {
                return decodeGltfImage(image, data, size, label, space);
            }));
    }
    const auto report = [&] {
        if (progress)
            progress({.step = "decoding images",
                      .done = static_cast<std::size_t>(scene.decodedImages),
                      .total = decoding.size()});
    };
    report();
    for (auto& [i, image] : decoding) {
        scene.images[i].pixels = image.get(); // rethrows the decoder's error, the first in image order
        ++scene.decodedImages;
        report();
    }
    return scene;
}

} // namespace texgraph
