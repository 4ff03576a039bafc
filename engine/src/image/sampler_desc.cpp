#include "texgraph/sampler_desc.hpp"

#include "util/enum_names.hpp"

#include <bit>
#include <functional>

namespace texgraph {
namespace {

// One table per enumeration: the JSON/CLI spelling of each value.
constexpr EnumName<Wrap> kWrapNames[] = {{Wrap::Repeat, "REPEAT"},
                                         {Wrap::MirroredRepeat, "MIRRORED_REPEAT"},
                                         {Wrap::ClampToEdge, "CLAMP_TO_EDGE"},
                                         {Wrap::ClampToBorder, "CLAMP_TO_BORDER"}};
constexpr EnumName<Filter> kFilterNames[] = {{Filter::Nearest, "NEAREST"}, {Filter::Linear, "LINEAR"}};
constexpr EnumName<MipMode> kMipModeNames[] = {
    {MipMode::None, "NONE"}, {MipMode::Nearest, "NEAREST"}, {MipMode::Linear, "LINEAR"}};

void combine(std::size_t& seed, std::size_t value) {
    seed ^= value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
}

} // namespace

SamplerDesc SamplerDesc::nearest(Wrap wrap) {
    return SamplerDesc{.magFilter = Filter::Nearest,
                       .minFilter = Filter::Nearest,
                       .mipMode = MipMode::None,
                       .wrapU = wrap,
                       .wrapV = wrap,
                       .wrapW = wrap};
}
SamplerDesc SamplerDesc::bilinear(Wrap wrap) {
    return SamplerDesc{.mipMode = MipMode::None, .wrapU = wrap, .wrapV = wrap, .wrapW = wrap};
}
SamplerDesc SamplerDesc::trilinear(Wrap wrap) {
    return SamplerDesc{.mipMode = MipMode::Linear, .wrapU = wrap, .wrapV = wrap, .wrapW = wrap};
}

std::size_t hashSamplerDesc(const SamplerDesc& desc) {
    std::size_t seed = 0;
    combine(seed, static_cast<std::size_t>(desc.magFilter));
    combine(seed, static_cast<std::size_t>(desc.minFilter));
    combine(seed, static_cast<std::size_t>(desc.mipMode));
    for (float value : {desc.maxAnisotropy, desc.lodBias, desc.minLod, desc.maxLod})
        combine(seed, std::hash<float>{}(value));
    combine(seed, static_cast<std::size_t>(desc.wrapU));
    combine(seed, static_cast<std::size_t>(desc.wrapV));
    combine(seed, static_cast<std::size_t>(desc.wrapW));
    for (float value : desc.borderColor)
        combine(seed, std::hash<float>{}(value));
    return seed;
}

std::string_view wrapName(Wrap wrap) {
    return nameOf(kWrapNames, wrap);
}
std::optional<Wrap> wrapFromName(std::string_view name) {
    return valueOf(kWrapNames, name);
}
std::string_view filterName(Filter filter) {
    return nameOf(kFilterNames, filter);
}
std::optional<Filter> filterFromName(std::string_view name) {
    return valueOf(kFilterNames, name);
}
std::string_view mipModeName(MipMode mode) {
    return nameOf(kMipModeNames, mode);
}
std::optional<MipMode> mipModeFromName(std::string_view name) {
    return valueOf(kMipModeNames, name);
}

} // namespace texgraph
