// The one way enumerations get their JSON/CLI spellings: a constant table of (value, name) pairs per
// enumeration, looked up in both directions. Tables are small (at most a few dozen entries), so a linear
// search is the simplest correct lookup.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace texgraph {

template <typename Enum>
using EnumName = std::pair<Enum, std::string_view>;

// "?" for a value the table lacks (a value cast from an out-of-range integer).
template <typename Enum, std::size_t N>
constexpr std::string_view nameOf(const EnumName<Enum> (&table)[N], Enum value) {
    for (const auto& [entry, name] : table)
        if (entry == value) return name;
    return "?";
}

// Names match exactly (case included): the spelling in a file is the one a reader searches for.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> valueOf(const EnumName<Enum> (&table)[N], std::string_view name) {
    for (const auto& [entry, entryName] : table)
        if (entryName == name) return entry;
    return std::nullopt;
}

// The table's values in its order: what "every value" means for listings and tests.
template <typename Enum, std::size_t N>
constexpr std::array<Enum, N> valuesOf(const EnumName<Enum> (&table)[N]) {
    std::array<Enum, N> values{};
    for (std::size_t i = 0; i < N; ++i)
        values[i] = table[i].first;
    return values;
}

} // namespace texgraph
