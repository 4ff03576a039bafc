// How a texture is sampled, as plain data (a technique's stages hold one each). Wrap modes are per axis:
//   REPEAT drops the integer part, MIRRORED_REPEAT mirrors every other repetition, CLAMP_TO_EDGE never reads
//   outside the image, CLAMP_TO_BORDER returns `borderColor` outside it (any colour:
//   VK_EXT_custom_border_color).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace texgraph {

enum class Filter { Nearest, Linear };
enum class MipMode { None, Nearest, Linear }; // None: level 0 only, even when the texture has mips
enum class Wrap { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder };

struct SamplerDesc {
    Filter magFilter = Filter::Linear;
    Filter minFilter = Filter::Linear;
    MipMode mipMode = MipMode::Linear;
    float maxAnisotropy = 1.0f; // 1..16; 1 turns anisotropic filtering off
    float lodBias = 0.0f;
    float minLod = 0.0f;
    float maxLod = 1000.0f;
    Wrap wrapU = Wrap::Repeat;
    Wrap wrapV = Wrap::Repeat;
    Wrap wrapW = Wrap::Repeat;
    std::array<float, 4> borderColor{0.0f, 0.0f, 0.0f, 0.0f}; // RGBA, used by ClampToBorder

    bool operator==(const SamplerDesc&) const = default;

    static SamplerDesc nearest(Wrap wrap = Wrap::Repeat);
    static SamplerDesc bilinear(Wrap wrap = Wrap::Repeat);  // linear, no mips
    static SamplerDesc trilinear(Wrap wrap = Wrap::Repeat); // linear, linear between mips
};

std::size_t hashSamplerDesc(const SamplerDesc& desc);

// The names used in JSON and on command lines: "REPEAT", "MIRRORED_REPEAT", "CLAMP_TO_EDGE",
// "CLAMP_TO_BORDER"; "NEAREST", "LINEAR"; mip "NONE", "NEAREST", "LINEAR".
std::string_view wrapName(Wrap wrap);
std::optional<Wrap> wrapFromName(std::string_view name);
std::string_view filterName(Filter filter);
std::optional<Filter> filterFromName(std::string_view name);
std::string_view mipModeName(MipMode mode);
std::optional<MipMode> mipModeFromName(std::string_view name);

} // namespace texgraph
