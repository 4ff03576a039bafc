// The device's limits and features that lowering and loading depend on, as plain data: the Context reads them
// from Vulkan (gpu/context.hpp), and plans can be compiled for a device described by hand, with no device.
#pragma once

#include <cstdint>
#include <string>

namespace texgraph {

// What the device can do, as far as texgraph needs to know when lowering and loading.
struct DeviceCapabilities {
    std::string deviceName;
    std::string driverName; // e.g. "llvmpipe"
    std::string driverInfo; // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    std::uint32_t apiVersion = 0;
    std::uint32_t maxImageDimension2D = 0;
    std::uint32_t maxImageDimensionCube = 0; // clamped to the 2D limit (lavapipe over-reports)
    std::uint32_t maxPerStageSamplers = 0;
    std::uint32_t maxPushConstantsSize = 0;
    std::uint32_t maxPushDescriptors = 0;
    float maxSamplerAnisotropy = 1.0f;
    // Filtering precision the device guarantees: bilinear weights in steps of 2^-subTexelPrecisionBits of a
    // texel, the blend between mip levels in steps of 2^-mipmapPrecisionBits (Vulkan's minimum is 4 each).
    std::uint32_t subTexelPrecisionBits = 4;
    std::uint32_t mipmapPrecisionBits = 4;
    float timestampPeriodNs = 1.0f;
    bool timestamps = false;
    bool customBorderColor = false;
    bool tessellation = false;
    bool geometryShader = false;
    bool shaderOutputLayer = false;
    bool msaa4 = false;
};

} // namespace texgraph
