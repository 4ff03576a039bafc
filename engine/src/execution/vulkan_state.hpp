// The plan's and technique's fixed-function state as Vulkan enums: one table each, used by every pipeline the
// technique renderer makes.
#pragma once

#include "texgraph/gpu/render_target.hpp"
#include "texgraph/plan.hpp"

#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

vk::BlendFactor toVk(BlendFactor factor);
vk::BlendOp toVk(BlendOp op);
vk::CullModeFlags toVk(CullMode cull);
vk::CompareOp toVk(CompareFunction function);
TargetFormat targetFormatFor(IntermediatePrecision precision);

} // namespace texgraph
