#include "vulkan_state.hpp"

namespace texgraph {

vk::BlendFactor toVk(BlendFactor factor) {
    switch (factor) {
    case BlendFactor::Zero:
        return vk::BlendFactor::eZero;
    case BlendFactor::One:
        return vk::BlendFactor::eOne;
    case BlendFactor::SrcColor:
        return vk::BlendFactor::eSrcColor;
    case BlendFactor::OneMinusSrcColor:
        return vk::BlendFactor::eOneMinusSrcColor;
    case BlendFactor::DstColor:
        return vk::BlendFactor::eDstColor;
    case BlendFactor::OneMinusDstColor:
        return vk::BlendFactor::eOneMinusDstColor;
    case BlendFactor::SrcAlpha:
        return vk::BlendFactor::eSrcAlpha;
    case BlendFactor::OneMinusSrcAlpha:
        return vk::BlendFactor::eOneMinusSrcAlpha;
    case BlendFactor::DstAlpha:
        return vk::BlendFactor::eDstAlpha;
    case BlendFactor::OneMinusDstAlpha:
        return vk::BlendFactor::eOneMinusDstAlpha;
    case BlendFactor::ConstantColor:
        return vk::BlendFactor::eConstantColor;
    case BlendFactor::OneMinusConstantColor:
        return vk::BlendFactor::eOneMinusConstantColor;
    }
    return vk::BlendFactor::eOne;
}

vk::BlendOp toVk(BlendOp op) {
    switch (op) {
    case BlendOp::Add:
        return vk::BlendOp::eAdd;
    case BlendOp::Subtract:
        return vk::BlendOp::eSubtract;
    case BlendOp::ReverseSubtract:
        return vk::BlendOp::eReverseSubtract;
    }
    return vk::BlendOp::eAdd;
}

vk::CullModeFlags toVk(CullMode cull) {
    switch (cull) {
    case CullMode::None:
        return vk::CullModeFlagBits::eNone;
    case CullMode::Back:
        return vk::CullModeFlagBits::eBack;
    case CullMode::Front:
        return vk::CullModeFlagBits::eFront;
    }
    return vk::CullModeFlagBits::eBack;
}

vk::CompareOp toVk(CompareFunction function) {
    switch (function) {
    case CompareFunction::Never:
        return vk::CompareOp::eNever;
    case CompareFunction::Less:
        return vk::CompareOp::eLess;
    case CompareFunction::Equal:
        return vk::CompareOp::eEqual;
    case CompareFunction::LessOrEqual:
        return vk::CompareOp::eLessOrEqual;
    case CompareFunction::Greater:
        return vk::CompareOp::eGreater;
    case CompareFunction::NotEqual:
        return vk::CompareOp::eNotEqual;
    case CompareFunction::GreaterOrEqual:
        return vk::CompareOp::eGreaterOrEqual;
    case CompareFunction::Always:
        return vk::CompareOp::eAlways;
    }
    return vk::CompareOp::eLess;
}

TargetFormat targetFormatFor(IntermediatePrecision precision) {
    switch (precision) {
    case IntermediatePrecision::Rgba8:
        return TargetFormat::Rgba8Unorm;
    case IntermediatePrecision::Rgba16F:
        return TargetFormat::Rgba16F;
    case IntermediatePrecision::Rgba32F:
        return TargetFormat::Rgba32F;
    }
    return TargetFormat::Rgba16F;
}

} // namespace texgraph
