// glTF materials, textures, samplers and cameras as the viewer's plain data, every index checked and every
// error named by its JSON path.
#include "gltf/gltf_view_parts.hpp"
#include "texgraph/error.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <optional>
#include <sstream>

namespace texgraph {
namespace {

std::string at(const std::string& array, std::size_t index) {
    return array + "[" + std::to_string(index) + "]";
}

Wrap wrapOf(int glWrap, const std::string& path) {
    switch (glWrap) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT:
        return Wrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return Wrap::MirroredRepeat;
    default:
        throw Error(path + ": unknown wrap mode " + std::to_string(glWrap));
    }
}

// glTF's sampler as a SamplerDesc; filters it leaves undefined (-1) are trilinear, its wraps default to
// REPEAT.
SamplerDesc samplerOf(const tinygltf::Sampler& sampler, const std::string& path) {
    SamplerDesc desc = SamplerDesc::trilinear();
    desc.wrapU = wrapOf(sampler.wrapS, path + ".wrapS");
    desc.wrapV = wrapOf(sampler.wrapT, path + ".wrapT");
    switch (sampler.magFilter) {
    case -1:
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
        desc.magFilter = Filter::Nearest;
        break;
    default:
        throw Error(path + ".magFilter: unknown filter " + std::to_string(sampler.magFilter));
    }
    switch (sampler.minFilter) {
    case -1:
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
        desc.minFilter = Filter::Nearest, desc.mipMode = MipMode::None;
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
        desc.mipMode = MipMode::None;
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        desc.minFilter = Filter::Nearest, desc.mipMode = MipMode::Nearest;
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
        desc.mipMode = MipMode::Nearest;
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        desc.minFilter = Filter::Nearest;
        break;
    default:
        throw Error(path + ".minFilter: unknown filter " + std::to_string(sampler.minFilter));
    }
    return desc;
}

double number(const tinygltf::Value& value, const std::string& path) {
    if (!value.IsNumber()) throw Error(path + ": expected a number");
    const double result = value.GetNumberAsDouble();
    if (!std::isfinite(result)) throw Error(path + ": is not finite");
    return result;
}

glm::vec2 pair(const tinygltf::Value& value, const std::string& path) {
    if (!value.IsArray() || value.ArrayLen() != 2) throw Error(path + ": expected an array of 2 numbers");
    return {static_cast<float>(number(value.Get(0), path + "[0]")),
            static_cast<float>(number(value.Get(1), path + "[1]"))};
}

// A textureInfo: its index checked, KHR_texture_transform as a matrix (translation * rotation * scale, as
// the extension defines it) and its texCoord override.
MaterialTexture textureOf(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                          std::size_t textureCount, const std::string& path) {
    MaterialTexture result;
    if (index < 0) return result;
    if (static_cast<std::size_t>(index) >= textureCount)
        throw Error(path + ".index: texture " + std::to_string(index) + " does not exist");
    if (texCoord < 0) throw Error(path + ".texCoord: " + std::to_string(texCoord) + " is negative");
    result.texture = index;
    result.texCoord = texCoord;
    const auto found = extensions.find("KHR_texture_transform");
    if (found == extensions.end()) return result;
    const tinygltf::Value& transform = found->second;
    const std::string extensionPath = path + ".extensions.KHR_texture_transform";
    glm::vec2 offset(0.0f), scale(1.0f);
    float rotation = 0.0f;
    if (transform.Has("offset")) offset = pair(transform.Get("offset"), extensionPath + ".offset");
    if (transform.Has("scale")) scale = pair(transform.Get("scale"), extensionPath + ".scale");
    if (transform.Has("rotation"))
        rotation = static_cast<float>(number(transform.Get("rotation"), extensionPath + ".rotation"));
    if (transform.Has("texCoord")) {
        const double set = number(transform.Get("texCoord"), extensionPath + ".texCoord");
        if (set < 0 || set != std::floor(set) || set > 64)
            throw Error(extensionPath + ".texCoord: " + std::to_string(set) +
                        " is not a texture coordinate set");
        result.texCoord = static_cast<int>(set);
    }
    const float c = std::cos(rotation), s = std::sin(rotation);
    const glm::mat3 translationMatrix(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1); // glm: column by column
    const glm::mat3 rotationMatrix(c, -s, 0, s, c, 0, 0, 0, 1);
    const glm::mat3 scaleMatrix(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    result.transform = translationMatrix * rotationMatrix * scaleMatrix;
    result.transformed = true;
    return result;
}

// A number as a message shows it: "1.5", "0", "1e+06".
std::string shown(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

// The material extensions texgraph-view does not implement, each with the textures it names (members
// that are objects with an "index"), which are therefore never loaded.
std::vector<std::string> notImplemented(const tinygltf::ExtensionMap& extensions) {
    std::vector<std::string> lines;
    for (const auto& [name, value] : extensions) {
        if (gltfExtensionSupport(name)) continue;
        std::string textures;
        if (value.IsObject())
            for (const std::string& key : value.Keys())
                if (value.Get(key).IsObject() && value.Get(key).Has("index"))
                    textures += (textures.empty() ? "" : ", ") + key;
        lines.push_back(name + " is not implemented" +
                        (textures.empty() ? "" : ": " + textures + " not loaded"));
    }
    return lines;
}

float factor(double value, const std::string& path, double low, double high) {
    if (!std::isfinite(value) || value < low || value > high)
        throw Error(path + ": " + shown(value) + " is outside [" + shown(low) + ", " + shown(high) + "]");
    return static_cast<float>(value);
}

// A material extension's object as TinyGLTF leaves it (plain JSON values), read member by member with each
// member's JSON path in its errors.
class ExtensionReader {
public:
    ExtensionReader(const tinygltf::Value& value, std::string path, std::size_t textureCount)
        : value_(value), path_(std::move(path)), textureCount_(textureCount) {
        if (!value_.IsObject()) throw Error(path_ + ": expected an object");
    }
    float number(const char* key, float fallback, double low, double high) const {
        if (!value_.Has(key)) return fallback;
        const std::string path = path_ + "." + key;
        return factor(texgraph::number(value_.Get(key), path), path, low, high);
    }
    glm::vec3 color(const char* key, glm::vec3 fallback, double high) const {
        if (!value_.Has(key)) return fallback;
        const std::string path = path_ + "." + key;
        const tinygltf::Value& array = value_.Get(key);
        if (!array.IsArray() || array.ArrayLen() != 3) throw Error(path + ": expected an array of 3 numbers");
        glm::vec3 result;
        for (int c = 0; c < 3; ++c)
            result[c] =
                factor(texgraph::number(array.Get(c), path + "[" + std::to_string(c) + "]"), path, 0, high);
        return result;
    }
    // A textureInfo member: its index, texCoord and KHR_texture_transform; `scale` receives a normal
    // texture's scale.
    MaterialTexture texture(const char* key, float* scale = nullptr) const {
        if (!value_.Has(key)) return {};
        const std::string path = path_ + "." + key;
        const tinygltf::Value& info = value_.Get(key);
        if (!info.IsObject() || !info.Has("index"))
            throw Error(path + ": expected a textureInfo with an index");
        const auto whole = [&](const char* member) {
            const double value = texgraph::number(info.Get(member), path + "." + member);
            if (value != std::floor(value) || value < 0 || value > 1e9)
                throw Error(path + "." + member + ": " + shown(value) + " is not an index");
            return static_cast<int>(value);
        };
        tinygltf::ExtensionMap extensions;
        if (info.Has("extensions") && info.Get("extensions").IsObject())
            for (const std::string& name : info.Get("extensions").Keys())
                extensions[name] = info.Get("extensions").Get(name);
        if (scale && info.Has("scale"))
            *scale = factor(texgraph::number(info.Get("scale"), path + ".scale"), path + ".scale", -1e6, 1e6);
        return textureOf(whole("index"), info.Has("texCoord") ? whole("texCoord") : 0, extensions,
                         textureCount_, path);
    }

private:
    const tinygltf::Value& value_;
    std::string path_;
    std::size_t textureCount_;
};

// KHR_materials_clearcoat, _sheen, _transmission, _specular and _volume: their factors and textures.
void readLayerExtensions(const tinygltf::ExtensionMap& extensions, const std::string& path,
                         std::size_t textureCount, ViewMaterial& material) {
    const auto reader = [&](const char* name) -> std::optional<ExtensionReader> {
        const auto found = extensions.find(name);
        if (found == extensions.end()) return std::nullopt;
        return ExtensionReader(found->second, path + ".extensions." + name, textureCount);
    };
    auto& slots = material.textures;
    const auto slot = [&](MaterialSlot s) -> MaterialTexture& { return slots[static_cast<std::size_t>(s)]; };
    if (const auto coat = reader("KHR_materials_clearcoat")) {
        ViewMaterial::Clearcoat& c = material.clearcoat.emplace();
        c.factor = coat->number("clearcoatFactor", 0.0f, 0, 1);
        c.roughness = coat->number("clearcoatRoughnessFactor", 0.0f, 0, 1);
        slot(MaterialSlot::Clearcoat) = coat->texture("clearcoatTexture");
        slot(MaterialSlot::ClearcoatRoughness) = coat->texture("clearcoatRoughnessTexture");
        slot(MaterialSlot::ClearcoatNormal) = coat->texture("clearcoatNormalTexture", &c.normalScale);
    }
    if (const auto sheen = reader("KHR_materials_sheen")) {
        ViewMaterial::Sheen& s = material.sheen.emplace();
        s.color = sheen->color("sheenColorFactor", glm::vec3(0.0f), 1);
        s.roughness = sheen->number("sheenRoughnessFactor", 0.0f, 0, 1);
        slot(MaterialSlot::SheenColor) = sheen->texture("sheenColorTexture");
        slot(MaterialSlot::SheenRoughness) = sheen->texture("sheenRoughnessTexture");
    }
    if (const auto transmission = reader("KHR_materials_transmission")) {
        material.transmission = transmission->number("transmissionFactor", 0.0f, 0, 1);
        slot(MaterialSlot::Transmission) = transmission->texture("transmissionTexture");
    }
    if (const auto specular = reader("KHR_materials_specular")) {
        ViewMaterial::Specular& s = material.specular.emplace();
        s.factor = specular->number("specularFactor", 1.0f, 0, 1);
        s.color = specular->color("specularColorFactor", glm::vec3(1.0f), 1e6);
        slot(MaterialSlot::Specular) = specular->texture("specularTexture");
        slot(MaterialSlot::SpecularColor) = specular->texture("specularColorTexture");
    }
    if (const auto volume = reader("KHR_materials_volume")) {
        ViewMaterial::Volume& v = material.volume.emplace();
        v.thickness = volume->number("thicknessFactor", 0.0f, 0, 1e30);
        v.attenuationDistance = volume->number("attenuationDistance", 0.0f, 0, 1e30);
        v.attenuationColor = volume->color("attenuationColor", glm::vec3(1.0f), 1);
    }
}

} // namespace

std::vector<ViewTexture> viewTextures(const tinygltf::Model& model) {
    std::vector<ViewTexture> textures;
    for (std::size_t t = 0; t < model.textures.size(); ++t) {
        const auto& texture = model.textures[t];
        const std::string path = at("textures", t);
        ViewTexture result;
        // EXT_texture_webp: OpenImageIO decodes WebP, so its image is taken over the fallback in `source`.
        std::string sourcePath = path + ".source";
        int source = texture.source;
        if (const auto webp = texture.extensions.find("EXT_texture_webp"); webp != texture.extensions.end()) {
            const auto& value = webp->second.Get("source");
            sourcePath = path + ".extensions.EXT_texture_webp.source";
            source = value.IsNumber() ? value.GetNumberAsInt() : -1;
        }
        if (source < 0 || static_cast<std::size_t>(source) >= model.images.size())
            throw Error(sourcePath + ": image " + std::to_string(source) + " does not exist");
        result.image = source;
        if (texture.sampler >= 0) {
            if (static_cast<std::size_t>(texture.sampler) >= model.samplers.size())
                throw Error(path + ".sampler: sampler " + std::to_string(texture.sampler) +
                            " does not exist");
            result.sampler = samplerOf(model.samplers[static_cast<std::size_t>(texture.sampler)],
                                       at("samplers", static_cast<std::size_t>(texture.sampler)));
        } else {
            result.sampler = SamplerDesc::trilinear();
        }
        textures.push_back(result);
    }
    return textures;
}

std::vector<ViewMaterial> viewMaterials(const tinygltf::Model& model) {
    std::vector<ViewMaterial> materials;
    const std::size_t textureCount = model.textures.size();
    for (std::size_t m = 0; m < model.materials.size(); ++m) {
        const tinygltf::Material& source = model.materials[m];
        const std::string path = at("materials", m);
        const auto& pbr = source.pbrMetallicRoughness;
        ViewMaterial material;
        material.name = source.name;
        if (pbr.baseColorFactor.size() != 4)
            throw Error(path + ".pbrMetallicRoughness.baseColorFactor: expected 4 numbers");
        for (int c = 0; c < 4; ++c)
            material.baseColorFactor[c] = factor(pbr.baseColorFactor[static_cast<std::size_t>(c)],
                                                 path + ".pbrMetallicRoughness.baseColorFactor", 0, 1);
        material.metallicFactor =
            factor(pbr.metallicFactor, path + ".pbrMetallicRoughness.metallicFactor", 0, 1);
        material.roughnessFactor =
            factor(pbr.roughnessFactor, path + ".pbrMetallicRoughness.roughnessFactor", 0, 1);
        if (source.emissiveFactor.size() != 3) throw Error(path + ".emissiveFactor: expected 3 numbers");
        float emissiveStrength = 1.0f;
        if (const auto found = source.extensions.find("KHR_materials_emissive_strength");
            found != source.extensions.end() && found->second.Has("emissiveStrength"))
            emissiveStrength =
                factor(number(found->second.Get("emissiveStrength"),
                              path + ".extensions.KHR_materials_emissive_strength.emissiveStrength"),
                       path + ".extensions.KHR_materials_emissive_strength.emissiveStrength", 0, 1e6);
        for (int c = 0; c < 3; ++c)
            material.emissiveFactor[c] =
                factor(source.emissiveFactor[static_cast<std::size_t>(c)], path + ".emissiveFactor", 0, 1) *
                emissiveStrength;
        material.unlit = source.extensions.count("KHR_materials_unlit") > 0;
        if (const auto found = source.extensions.find("KHR_materials_ior");
            found != source.extensions.end() && found->second.Has("ior"))
            material.ior =
                factor(number(found->second.Get("ior"), path + ".extensions.KHR_materials_ior.ior"),
                       path + ".extensions.KHR_materials_ior.ior", 1.0, 10.0);
        if (source.alphaMode == "OPAQUE" || source.alphaMode.empty())
            material.alphaMode = AlphaMode::Opaque;
        else if (source.alphaMode == "MASK")
            material.alphaMode = AlphaMode::Mask;
        else if (source.alphaMode == "BLEND")
            material.alphaMode = AlphaMode::Blend;
        else
            throw Error(path + ".alphaMode: unknown mode \"" + source.alphaMode + "\"");
        material.alphaCutoff = factor(source.alphaCutoff, path + ".alphaCutoff", 0, 1e30);
        material.doubleSided = source.doubleSided;
        material.normalScale = factor(source.normalTexture.scale, path + ".normalTexture.scale", -1e6, 1e6);
        material.occlusionStrength =
            factor(source.occlusionTexture.strength, path + ".occlusionTexture.strength", 0, 1);
        auto& slots = material.textures;
        slots[static_cast<std::size_t>(MaterialSlot::BaseColor)] = textureOf(
            pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions,
            textureCount, path + ".pbrMetallicRoughness.baseColorTexture");
        slots[static_cast<std::size_t>(MaterialSlot::MetallicRoughness)] =
            textureOf(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                      pbr.metallicRoughnessTexture.extensions, textureCount,
                      path + ".pbrMetallicRoughness.metallicRoughnessTexture");
        slots[static_cast<std::size_t>(MaterialSlot::Normal)] =
            textureOf(source.normalTexture.index, source.normalTexture.texCoord,
                      source.normalTexture.extensions, textureCount, path + ".normalTexture");
        slots[static_cast<std::size_t>(MaterialSlot::Occlusion)] =
            textureOf(source.occlusionTexture.index, source.occlusionTexture.texCoord,
                      source.occlusionTexture.extensions, textureCount, path + ".occlusionTexture");
        slots[static_cast<std::size_t>(MaterialSlot::Emissive)] =
            textureOf(source.emissiveTexture.index, source.emissiveTexture.texCoord,
                      source.emissiveTexture.extensions, textureCount, path + ".emissiveTexture");
        if (const auto found = source.extensions.find("MOZ_lightmap"); found != source.extensions.end()) {
            const tinygltf::Value& lightmap = found->second;
            const std::string lightmapPath = path + ".extensions.MOZ_lightmap";
            if (!lightmap.IsObject() || !lightmap.Has("index"))
                throw Error(lightmapPath + ": expected an object with an index");
            const auto whole = [&](const char* key, double fallback) {
                if (!lightmap.Has(key)) return fallback;
                const double value = number(lightmap.Get(key), lightmapPath + "." + key);
                if (value != std::floor(value) || value < 0 || value > 1e9)
                    throw Error(lightmapPath + "." + key + ": " + shown(value) + " is not an index");
                return value;
            };
            material.lightmap =
                textureOf(static_cast<int>(whole("index", -1)), static_cast<int>(whole("texCoord", 0)), {},
                          textureCount, lightmapPath);
            if (lightmap.Has("intensity"))
                material.lightmapIntensity =
                    factor(number(lightmap.Get("intensity"), lightmapPath + ".intensity"),
                           lightmapPath + ".intensity", 0, 1e6);
        }
        readLayerExtensions(source.extensions, path, textureCount, material);
        material.notImplemented = notImplemented(source.extensions);
        materials.push_back(std::move(material));
    }
    return materials;
}

std::vector<ViewCamera> viewCameras(const tinygltf::Model& model, const std::string& source) {
    std::vector<ViewCamera> cameras;
    visitSceneNodes(model, source, [&](int node, const glm::dmat4& world) {
        const int index = model.nodes[static_cast<std::size_t>(node)].camera;
        if (index < 0) return;
        const std::string path = "nodes[" + std::to_string(node) + "].camera";
        if (static_cast<std::size_t>(index) >= model.cameras.size())
            throw Error(source + ": " + path + ": camera " + std::to_string(index) + " does not exist");
        const tinygltf::Camera& camera = model.cameras[static_cast<std::size_t>(index)];
        const std::string cameraPath = source + ": " + at("cameras", static_cast<std::size_t>(index));
        ViewCamera result;
        result.name = camera.name.empty() ? "camera " + std::to_string(index) : camera.name;
        result.world = glm::mat4(world);
        result.node = node;
        if (camera.type == "perspective") {
            const auto& p = camera.perspective;
            result.yfovRadians = factor(p.yfov, cameraPath + ".perspective.yfov", 1e-6, 3.14159);
            result.aspectRatio = factor(p.aspectRatio, cameraPath + ".perspective.aspectRatio", 0, 1e6);
            result.znear = factor(p.znear, cameraPath + ".perspective.znear", 1e-9, 1e30);
            result.zfar = factor(p.zfar, cameraPath + ".perspective.zfar", 0, 1e30);
        } else if (camera.type == "orthographic") {
            const auto& o = camera.orthographic;
            result.orthographic = true;
            result.xmag = factor(std::abs(o.xmag), cameraPath + ".orthographic.xmag", 1e-9, 1e30);
            result.ymag = factor(std::abs(o.ymag), cameraPath + ".orthographic.ymag", 1e-9, 1e30);
            result.znear = factor(o.znear, cameraPath + ".orthographic.znear", 0, 1e30);
            result.zfar = factor(o.zfar, cameraPath + ".orthographic.zfar", 1e-9, 1e30);
        } else {
            throw Error(cameraPath + ".type: unknown camera type \"" + camera.type + "\"");
        }
        if (result.zfar != 0.0f && result.zfar <= result.znear)
            throw Error(cameraPath + ": zfar " + std::to_string(result.zfar) + " is not beyond znear " +
                        std::to_string(result.znear));
        cameras.push_back(result);
    });
    return cameras;
}

std::vector<ViewLight> viewLights(const tinygltf::Model& model, const std::string& source) {
    std::vector<ViewLight> lights;
    visitSceneNodes(model, source, [&](int node, const glm::dmat4&) {
        const auto& extensions = model.nodes[static_cast<std::size_t>(node)].extensions;
        const auto found = extensions.find("KHR_lights_punctual");
        if (found == extensions.end()) return;
        const std::string path = "nodes[" + std::to_string(node) + "].extensions.KHR_lights_punctual.light";
        const auto& value = found->second.Get("light");
        const int index = value.IsNumber() ? value.GetNumberAsInt() : -1;
        if (index < 0 || static_cast<std::size_t>(index) >= model.lights.size())
            throw Error(source + ": " + path + ": light " + std::to_string(index) + " does not exist");
        const tinygltf::Light& file = model.lights[static_cast<std::size_t>(index)];
        const std::string lightPath =
            source + ": extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
        ViewLight light{.name = file.name.empty() ? "light " + std::to_string(index) : file.name,
                        .light = {},
                        .node = node};
        PunctualLight& l = light.light;
        if (file.type == "directional")
            l.type = PunctualLight::Type::Directional;
        else if (file.type == "point")
            l.type = PunctualLight::Type::Point;
        else if (file.type == "spot")
            l.type = PunctualLight::Type::Spot;
        else
            throw Error(lightPath + ".type: \"" + file.type + "\" is not directional, point or spot");
        if (file.color.size() == 3)
            for (int c = 0; c < 3; ++c)
                l.color[c] = factor(file.color[static_cast<std::size_t>(c)], lightPath + ".color", 0, 1);
        l.intensity = factor(file.intensity, lightPath + ".intensity", 0, 1e12);
        l.range = file.range > 0.0 ? factor(file.range, lightPath + ".range", 1e-9, 1e30) : 0.0f;
        if (l.type == PunctualLight::Type::Spot) {
            const double inner =
                factor(file.spot.innerConeAngle, lightPath + ".spot.innerConeAngle", 0, 1.5707964);
            const double outer =
                factor(file.spot.outerConeAngle, lightPath + ".spot.outerConeAngle", 0, 1.5707964);
            if (inner >= outer)
                throw Error(lightPath + ".spot: innerConeAngle " + std::to_string(inner) +
                            " is not below outerConeAngle " + std::to_string(outer));
            setSpotCone(l, inner, outer);
        }
        lights.push_back(light);
    });
    return lights;
}

} // namespace texgraph
