// A well-mixed 32-bit integer hash (the "lowbias32" finalizer), shared by everything that must look random
// yet be the same on every run and platform (procedural textures, reproducible shuffles): fixed-width
// integer arithmetic only.
#pragma once

#include <cstdint>

namespace texgraph {

inline std::uint32_t mixBits(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

} // namespace texgraph
