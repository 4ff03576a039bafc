#include "util/json_node.hpp"

#include <cmath>
#include <limits>

namespace texgraph {

std::string describeJsonType(const Json& value) {
    if (value.is_null()) return "null";
    if (value.is_boolean()) return "a boolean";
    if (value.is_number()) return "a number";
    if (value.is_string()) return "a string";
    if (value.is_array()) return "an array";
    return "an object";
}

void JsonNode::fail(std::string_view message) const {
    throw errorAt(*sourceName_, path_, message);
}

void JsonNode::failUnknownName(std::string_view what, std::string_view text, std::string_view allowed) const {
    fail("unknown " + std::string(what) + " \"" + std::string(text) + "\" (expected one of " +
         std::string(allowed) + ")");
}

void JsonNode::expectObject(std::initializer_list<std::string_view> allowedKeys) const {
    if (!value_->is_object()) fail("expected an object, got " + describeJsonType(*value_));
    for (const auto& [key, member] : value_->items()) {
        bool allowed = false;
        for (std::string_view allowedKey : allowedKeys)
            allowed = allowed || allowedKey == key;
        if (!allowed) fail("unknown key \"" + key + "\"");
    }
}

std::optional<JsonNode> JsonNode::member(std::string_view key) const {
    const auto found = value_->find(key);
    if (found == value_->end()) return std::nullopt;
    return JsonNode(*found, *sourceName_, memberPath(path_, key));
}

std::vector<JsonNode> JsonNode::elements(std::size_t minSize, std::size_t maxSize,
                                         std::string_view expected) const {
    if (!value_->is_array()) fail("expected " + std::string(expected) + ", got " + describeJsonType(*value_));
    const std::size_t size = value_->size();
    if (size < minSize || size > maxSize)
        fail("expected " + std::string(expected) + ", got " + std::to_string(size) +
             (size == 1 ? " element" : " elements"));
    std::vector<JsonNode> nodes;
    nodes.reserve(size);
    for (std::size_t i = 0; i < size; ++i)
        nodes.emplace_back((*value_)[i], *sourceName_, elementPath(path_, i));
    return nodes;
}

bool JsonNode::boolean() const {
    if (!value_->is_boolean()) fail("expected a boolean, got " + describeJsonType(*value_));
    return value_->get<bool>();
}

std::string JsonNode::string() const {
    if (!value_->is_string()) fail("expected a string, got " + describeJsonType(*value_));
    return value_->get<std::string>();
}

float JsonNode::number() const {
    if (!value_->is_number()) fail("expected a number, got " + describeJsonType(*value_));
    const double value = value_->get<double>();
    // JSON numbers are doubles; a float field cannot hold 1e300.
    if (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max())
        fail("number out of range: " + value_->dump());
    return static_cast<float>(value);
}

std::int64_t JsonNode::integer(std::int64_t min, std::int64_t max) const {
    if (!value_->is_number()) fail("expected an integer, got " + describeJsonType(*value_));
    // 2.0 is accepted: JSON has one number type, and writers may print integers that way.
    const double value = value_->get<double>();
    if (value_->is_number_float() && (!std::isfinite(value) || value != std::floor(value)))
        fail("expected an integer, got " + value_->dump());
    if (value < static_cast<double>(min) || value > static_cast<double>(max))
        fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + value_->dump());
    if (value_->is_number_unsigned()) return static_cast<std::int64_t>(value_->get<std::uint64_t>());
    if (value_->is_number_integer()) return value_->get<std::int64_t>();
    return static_cast<std::int64_t>(value);
}

} // namespace texgraph
