// The limits plans are compiled against in tests that compile without a device: lavapipe's, so that the
// plans are the ones the device tests draw.
#pragma once

#include "texgraph/device_capabilities.hpp"

namespace texgraph::testing {

inline DeviceCapabilities lavapipeLimits() {
    DeviceCapabilities caps;
    caps.maxPerStageSamplers = 32;
    caps.maxPushDescriptors = 32;
    return caps;
}

} // namespace texgraph::testing
