// The lights file: a list of point, spot and directional lights and the ambient-occlusion settings, read
// with the same checked JSON access as technique files, so every mistake names its path.
#include "texgraph/error.hpp"
#include "texgraph/lightmap_lights.hpp"
#include "util/json_node.hpp"

#include <fstream>
#include <limits>
#include <sstream>

namespace texgraph::lightmap {
namespace {

// nlohmann's messages start with "[json.exception.parse_error.101] ", which tells a reader nothing.
std::string withoutExceptionId(const std::string& message) {
    const std::size_t end = message.find("] ");
    return message.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? message.substr(end + 2)
                                                                                 : message;
}

glm::dvec3 vec3(const JsonNode& node) {
    const auto elements = node.elements(3, 3, "an array of 3 numbers");
    return {elements[0].number(), elements[1].number(), elements[2].number()};
}

double nonNegative(const JsonNode& node) {
    const double value = node.number();
    if (value < 0.0) node.fail("must not be negative, got " + formatNumber(static_cast<float>(value)));
    return value;
}

glm::dvec3 color(const JsonNode& light) {
    const auto member = light.member("color");
    if (!member) return glm::dvec3(1.0);
    const glm::dvec3 value = vec3(*member);
    if (value.r < 0.0 || value.g < 0.0 || value.b < 0.0)
        member->fail("colour components must not be negative");
    return value;
}

JsonNode required(const JsonNode& object, std::string_view key) {
    auto member = object.member(key);
    if (!member) object.fail("missing \"" + std::string(key) + "\"");
    return *member;
}

glm::dvec3 direction(const JsonNode& light) {
    const JsonNode node = required(light, "direction");
    const glm::dvec3 value = vec3(node);
    if (glm::length(value) == 0.0) node.fail("must not be the zero vector");
    return value;
}

double coneDegrees(const JsonNode& light, std::string_view key, double fallback) {
    const auto member = light.member(key);
    if (!member) return fallback;
    const double value = member->number();
    if (value < 0.0 || value > 90.0) member->fail("must be in [0, 90] degrees");
    return value;
}

Light parseLight(const JsonNode& node) {
    if (!node.isObject()) node.fail("expected an object, got " + node.typeName());
    const std::string type = required(node, "type").string();
    if (type == "point") {
        node.expectObject({"type", "name", "position", "color", "intensity"});
        return PointLight{.position = vec3(required(node, "position")),
                          .color = color(node),
                          .intensity = nonNegative(required(node, "intensity"))};
    }
    if (type == "spot") {
        node.expectObject({"type", "name", "position", "direction", "innerConeDegrees", "outerConeDegrees",
                           "color", "intensity"});
        SpotLight spot{.position = vec3(required(node, "position")),
                       .direction = direction(node),
                       .innerConeDegrees = coneDegrees(node, "innerConeDegrees", 0.0),
                       .outerConeDegrees = coneDegrees(node, "outerConeDegrees", 45.0),
                       .color = color(node),
                       .intensity = nonNegative(required(node, "intensity"))};
        if (spot.innerConeDegrees > spot.outerConeDegrees)
            required(node, "innerConeDegrees").fail("must not exceed outerConeDegrees");
        return spot;
    }
    if (type == "directional") {
        node.expectObject({"type", "name", "direction", "color", "irradiance"});
        return DirectionalLight{.direction = direction(node),
                                .color = color(node),
                                .irradiance = nonNegative(required(node, "irradiance"))};
    }
    required(node, "type").failUnknownName("light type", type, "point, spot, directional");
}

AmbientOcclusion parseAmbientOcclusion(const JsonNode& node) {
    node.expectObject({"samples", "maxDistance", "color", "irradiance", "seed"});
    AmbientOcclusion ao;
    if (const auto samples = node.member("samples")) ao.samples = static_cast<int>(samples->integer(0, 4096));
    if (const auto distance = node.member("maxDistance")) ao.maxDistance = nonNegative(*distance);
    ao.color = color(node);
    if (const auto irradiance = node.member("irradiance")) ao.irradiance = nonNegative(*irradiance);
    if (const auto seed = node.member("seed"))
        ao.seed = static_cast<std::uint32_t>(seed->integer(0, std::numeric_limits<std::uint32_t>::max()));
    return ao;
}

} // namespace

LightSet parseLights(std::string_view json, const std::string& sourceName) {
    Json document;
    try {
        document = Json::parse(json.begin(), json.end());
    } catch (const nlohmann::json::exception& error) {
        throw Error(sourceName + ": invalid JSON: " + withoutExceptionId(error.what()));
    }
    const JsonNode root(document, sourceName, "");
    root.expectObject({"lights", "ambientOcclusion"});
    LightSet set;
    for (const JsonNode& light : required(root, "lights").elements(0, 4096, "an array of lights"))
        set.lights.push_back(parseLight(light));
    if (const auto ao = root.member("ambientOcclusion")) set.ambientOcclusion = parseAmbientOcclusion(*ao);
    return set;
}

LightSet readLightsFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot read the lights file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseLights(text.str(), path.string());
}

} // namespace texgraph::lightmap
