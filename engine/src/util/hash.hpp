// A small 128-bit non-cryptographic hash (FNV-1a 128) for on-disk cache keys (shaders, prefiltered
// environments): no external dependency, stable across platforms and releases, and wide enough that
// accidental collisions between cache entries are not a practical concern. It is not meant to resist
// deliberate collisions.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace texgraph {

class Fnv1a128 {
public:
    void addBytes(std::string_view bytes);
    // Adds the length before the bytes, so that ("ab", "c") and ("a", "bc") hash differently.
    void addField(std::string_view field);
    // 32 lower-case hex digits.
    std::string hexDigest() const;

private:
    // The FNV-1a 128 offset basis, split into two 64-bit halves.
    std::uint64_t high_ = 0x6c62272e07bb0142ULL;
    std::uint64_t low_ = 0x62b821756295c58dULL;
};

} // namespace texgraph
