// The Vulkan instance, the chosen physical device and its logical device: the object every GPU resource in
// texgraph is created from. Headless (no surface); lavapipe by default, chosen by its driver ID rather than
// by enumeration order; `deviceName` picks another. Validation is on when asked or when
// TEXGRAPH_VALIDATION=1.
#pragma once

#include "texgraph/device_capabilities.hpp"
#include "texgraph/gpu/gpu_memory.hpp"
#include "texgraph/gpu/validation.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

struct ContextOptions {
    // Empty: lavapipe. Otherwise a case-insensitive substring of the device name, e.g. "llvmpipe" or "RTX".
    std::string deviceName;
    // Unset: on when the environment variable TEXGRAPH_VALIDATION is 1.
    std::optional<bool> validation;
    // Instance extensions a window system needs for its surfaces (e.g. from
    // glfwGetRequiredInstanceExtensions).
    std::vector<std::string> instanceExtensions;
    // Enables VK_KHR_swapchain on the device, for presenting to a window (swapchain.hpp).
    bool presentation = false;
};

// Semaphores a submission waits on and signals (acquiring and presenting swapchain images); null ones are
// left out.
struct SubmitSync {
    vk::Semaphore wait = nullptr;
    vk::PipelineStageFlags2 waitStage = vk::PipelineStageFlagBits2::eAllCommands;
    vk::Semaphore signal = nullptr;
};

// Names of the physical devices the loader reports, for messages and --device.
std::vector<std::string> listDeviceNames();

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(Context&&) noexcept = default;
    Context& operator=(Context&&) noexcept = default;

    const vk::raii::Instance& instance() const { return instance_; }
    const vk::raii::PhysicalDevice& physicalDevice() const { return physicalDevice_; }
    const vk::raii::Device& device() const { return device_; }
    const vk::raii::Queue& queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    const DeviceCapabilities& capabilities() const { return capabilities_; }
    bool validationEnabled() const { return validation_ != nullptr; }
    // The validation counter; null when validation is off.
    const ValidationCounter* validation() const { return validation_.get(); }
    // The device memory the resources made from this context hold now, by use (gpu_memory.hpp).
    DeviceMemoryTally& memoryTally() const { return *memoryTally_; }

    // Records commands into a fresh primary command buffer, submits it and waits for completion.
    void submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record) const;
    void submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record,
                       const SubmitSync& sync) const;

    std::uint32_t findMemoryType(std::uint32_t typeBits, vk::MemoryPropertyFlags properties) const;
    bool supportsSampledLinear(vk::Format format) const;

    // Destroys the logical device now (every resource made from it must be gone), keeping the instance and
    // its validation counter alive, so a caller can check that destroying the device reported no leaked
    // object.
    void destroyDevice();

private:
    std::unique_ptr<ValidationCounter> validation_; // heap: the messenger keeps its address
    // Heap: allocations keep its address, and outlive a move of the context.
    std::unique_ptr<DeviceMemoryTally> memoryTally_ = std::make_unique<DeviceMemoryTally>();
    vk::raii::Context loader_;
    vk::raii::Instance instance_{nullptr};
    vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
    vk::raii::PhysicalDevice physicalDevice_{nullptr};
    vk::raii::Device device_{nullptr};
    vk::raii::Queue queue_{nullptr};
    vk::raii::CommandPool commandPool_{nullptr};
    std::uint32_t queueFamily_ = 0;
    DeviceCapabilities capabilities_;
};

} // namespace texgraph
