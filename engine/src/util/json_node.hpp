// Typed, checked access to a parsed JSON value that knows its file and path, so that a reader states what it
// expects and gets `wall.json: stages[0].sampler.maxAnisotropy: expected a number, got a string` for free.
// Nothing here knows about techniques.
#pragma once

#include "util/json_path.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace texgraph {

// Ordered, so that documents keep the key order people wrote (and the writer's schema order).
using Json = nlohmann::ordered_json;

std::string describeJsonType(const Json& value); // "a string", "an array", "null", ...

class JsonNode {
public:
    // `value` and `sourceName` must outlive the node and every node made from it.
    JsonNode(const Json& value, const std::string& sourceName, std::string path)
        : value_(&value), sourceName_(&sourceName), path_(std::move(path)) {}

    const std::string& path() const { return path_; }
    bool isArray() const { return value_->is_array(); }
    bool isObject() const { return value_->is_object(); }
    std::string typeName() const { return describeJsonType(*value_); }

    [[noreturn]] void fail(std::string_view message) const;

    // Checks that this is an object whose keys are all among `allowedKeys`: typos must not pass silently.
    void expectObject(std::initializer_list<std::string_view> allowedKeys) const;
    // The member, or nullopt when absent (the field keeps its default). Call on an object only.
    std::optional<JsonNode> member(std::string_view key) const;
    // Checks that this is an array of `minSize` to `maxSize` elements; `expected` describes it for messages
    // ("an array of 3 or 4 numbers").
    std::vector<JsonNode> elements(std::size_t minSize, std::size_t maxSize, std::string_view expected) const;

    bool boolean() const;
    std::string string() const;
    float number() const;                                           // finite, and within float's range
    std::int64_t integer(std::int64_t min, std::int64_t max) const; // an integral number in [min, max]

    // The value whose name is this string; an unknown name lists the allowed ones. `what` names the kind of
    // value for the message: `unknown function "MODULTE" (expected one of REPLACE, MODULATE, ...)`.
    template <typename Enum>
    Enum enumValue(std::string_view what, std::span<const Enum> values,
                   std::string_view (*name)(Enum)) const {
        const std::string text = string();
        for (Enum value : values)
            if (name(value) == text) return value;
        std::string allowed;
        for (Enum value : values)
            allowed += (allowed.empty() ? "" : ", ") + std::string(name(value));
        failUnknownName(what, text, allowed);
    }

    [[noreturn]] void failUnknownName(std::string_view what, std::string_view text,
                                      std::string_view allowed) const;

private:
    const Json* value_;
    const std::string* sourceName_;
    std::string path_;
};

} // namespace texgraph
