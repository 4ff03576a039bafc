#include "util/hash.hpp"

namespace texgraph {
namespace {

// The FNV 128-bit prime is 2^88 + 0x13B, so multiplying by it is a shift plus a multiply by a small constant;
// doing it in two 64-bit halves keeps this portable C++ without a 128-bit integer type.
constexpr std::uint64_t primeLowPart = 0x13B;
constexpr int primeShiftIntoHigh = 88 - 64;

} // namespace

void Fnv1a128::addBytes(std::string_view bytes) {
    for (const char c : bytes) {
        low_ ^= static_cast<unsigned char>(c);
        // (high, low) * 0x13B: the carry out of the low half is computed from its 32-bit halves.
        const std::uint64_t lowTop = low_ >> 32;
        const std::uint64_t lowBottom = low_ & 0xffffffffULL;
        const std::uint64_t carry = (lowTop * primeLowPart + ((lowBottom * primeLowPart) >> 32)) >> 32;
        const std::uint64_t newHigh = high_ * primeLowPart + carry + (low_ << primeShiftIntoHigh);
        low_ = low_ * primeLowPart;
        high_ = newHigh;
    }
}

void Fnv1a128::addField(std::string_view field) {
    const std::string length = std::to_string(field.size()) + ":";
    addBytes(length);
    addBytes(field);
}

std::string Fnv1a128::hexDigest() const {
    constexpr char digits[] = "0123456789abcdef";
    std::string hex(32, '0');
    for (int i = 0; i < 16; ++i) {
        hex[15 - i] = digits[(high_ >> (4 * i)) & 0xf];
        hex[31 - i] = digits[(low_ >> (4 * i)) & 0xf];
    }
    return hex;
}

} // namespace texgraph
