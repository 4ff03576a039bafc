#include "texgraph/gpu/context.hpp"

#include "texgraph/error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <iostream>
#include <link.h>
#include <sstream>

namespace texgraph {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool validationRequestedByEnvironment() {
    const char* value = std::getenv("TEXGRAPH_VALIDATION");
    return value != nullptr && std::string(value) == "1";
}

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT types,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* counter = static_cast<ValidationCounter*>(user);
    const std::string id = data->pMessageIdName ? data->pMessageIdName : "";
    // The loader reports its own layer handling through the messenger; that is not a validation finding.
    const bool loaderChatter =
        id == "Loader Message" || (types == VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT &&
                                   severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT);
    if (loaderChatter) return VK_FALSE;
    std::string message = std::string("[") + id + "] " + (data->pMessage ? data->pMessage : "");
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        std::cerr << "texgraph: validation error: " << message << "\n";
        counter->recordError(std::move(message));
    } else if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        std::cerr << "texgraph: validation warning: " << message << "\n";
        counter->recordWarning(std::move(message));
    }
    return VK_FALSE;
}

vk::DebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationCounter* counter) {
    return vk::DebugUtilsMessengerCreateInfoEXT{
        .messageSeverity = vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning |
                           vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
        .messageType = vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral |
                       vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation |
                       vk::DebugUtilsMessageTypeFlagBitsEXT::ePerformance,
        .pfnUserCallback = &onDebugMessage,
        .pUserData = counter,
    };
}

bool hasLayer(const vk::raii::Context& loader, const char* name) {
    for (const auto& layer : loader.enumerateInstanceLayerProperties())
        if (std::string_view(layer.layerName.data()) == name) return true;
    return false;
}

bool hasDeviceExtension(const vk::raii::PhysicalDevice& device, std::string_view name) {
    for (const auto& ext : device.enumerateDeviceExtensionProperties())
        if (std::string_view(ext.extensionName.data()) == name) return true;
    return false;
}

std::string lowercase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

// LeakSanitizer reports at exit, when the Vulkan loader has already unloaded the driver and the layers: a
// leak inside them then shows as "<unknown module>", which no suppression can name. With
// TEXGRAPH_KEEP_VULKAN_MODULES=1 (./texgraph test --sanitize sets it) the loaded drivers and layers are
// marked never to be unloaded, so their reports carry their names.
void keepVulkanModulesLoaded() {
    const char* keep = std::getenv("TEXGRAPH_KEEP_VULKAN_MODULES");
    if (!keep || std::string_view(keep) != "1") return;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const char* name = info->dlpi_name;
            if (name && (std::strstr(name, "libvulkan_") || std::strstr(name, "libVkLayer_")))
                (void)dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE); // a reference never released
            return 0;
        },
        nullptr);
}

vk::raii::Instance createInstance(const vk::raii::Context& loader, ValidationCounter* counter,
                                  const std::vector<std::string>& extraExtensions = {}) {
    const vk::ApplicationInfo app{.pApplicationName = "texgraph",
                                  .applicationVersion = 1,
                                  .pEngineName = "texgraph",
                                  .engineVersion = 1,
                                  .apiVersion = VK_API_VERSION_1_3};
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    const auto messenger = messengerInfo(counter);
    if (counter) {
        if (!hasLayer(loader, kValidationLayer))
            throw Error("validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                        "(Debian package vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    for (const auto& extension : extraExtensions)
        extensions.push_back(extension.c_str());
    const vk::InstanceCreateInfo info{.pNext = counter ? &messenger : nullptr,
                                      .pApplicationInfo = &app,
                                      .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
                                      .ppEnabledLayerNames = layers.data(),
                                      .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
                                      .ppEnabledExtensionNames = extensions.data()};
    try {
        return vk::raii::Instance(loader, info);
    } catch (const vk::IncompatibleDriverError&) {
        // The loader found no driver at all (none installed, or VK_DRIVER_FILES points nowhere).
        throw Error("no Vulkan driver found: install lavapipe (Debian package mesa-vulkan-drivers) or a GPU "
                    "driver, and check VK_DRIVER_FILES / VK_ICD_FILENAMES if they are set");
    } catch (const vk::SystemError& e) {
        throw Error(std::string("cannot create a Vulkan instance: ") + e.what());
    }
}

std::vector<vk::raii::PhysicalDevice> enumerateDevices(const vk::raii::Instance& instance) {
    try {
        vk::raii::PhysicalDevices devices(instance);
        // Every path that touches a device comes here, including those that end before a Context is made
        // (--list-devices, an unknown --device): by now the loader has loaded the drivers and the layers.
        keepVulkanModulesLoaded();
        return devices;
    } catch (const vk::SystemError&) {
        return {}; // VK_ERROR_INITIALIZATION_FAILED when no ICD works: same as "no device"
    }
}

std::string describeDevices(const std::vector<vk::raii::PhysicalDevice>& devices) {
    if (devices.empty()) return "none";
    std::string names;
    for (const auto& device : devices) {
        if (!names.empty()) names += ", ";
        names += std::string("\"") + device.getProperties().deviceName.data() + "\"";
    }
    return names;
}

vk::raii::PhysicalDevice choosePhysicalDevice(const vk::raii::Instance& instance, const std::string& wanted) {
    auto devices = enumerateDevices(instance);
    for (auto& device : devices) {
        const auto props =
            device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
        const auto& base = props.get<vk::PhysicalDeviceProperties2>().properties;
        const auto& driver = props.get<vk::PhysicalDeviceDriverProperties>();
        const bool match =
            wanted.empty() ? driver.driverID == vk::DriverId::eMesaLlvmpipe
                           : lowercase(base.deviceName.data()).find(lowercase(wanted)) != std::string::npos;
        if (!match) continue;
        if (base.apiVersion < VK_API_VERSION_1_3)
            throw Error(std::string("Vulkan device \"") + base.deviceName.data() +
                        "\" supports only Vulkan " + std::to_string(VK_API_VERSION_MAJOR(base.apiVersion)) +
                        "." + std::to_string(VK_API_VERSION_MINOR(base.apiVersion)) + "; texgraph needs 1.3");
        return std::move(device);
    }
    if (wanted.empty())
        throw Error(
            "no lavapipe Vulkan device found (Debian package mesa-vulkan-drivers); devices available: " +
            describeDevices(devices) + ". Use --device NAME to pick one.");
    throw Error("no Vulkan device matches \"" + wanted +
                "\"; devices available: " + describeDevices(devices));
}

std::uint32_t findGraphicsQueueFamily(const vk::raii::PhysicalDevice& device) {
    const auto families = device.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size(); ++i)
        if (families[i].queueFlags & vk::QueueFlagBits::eGraphics) return i;
    throw Error(std::string("Vulkan device \"") + device.getProperties().deviceName.data() +
                "\" has no graphics queue");
}

DeviceCapabilities readCapabilities(const vk::raii::PhysicalDevice& device, std::uint32_t queueFamily) {
    const auto props =
        device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties,
                              vk::PhysicalDevicePushDescriptorPropertiesKHR>();
    const auto& base = props.get<vk::PhysicalDeviceProperties2>().properties;
    const auto& driver = props.get<vk::PhysicalDeviceDriverProperties>();
    const auto features = device.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                                              vk::PhysicalDeviceCustomBorderColorFeaturesEXT>();
    const auto& core = features.get<vk::PhysicalDeviceFeatures2>().features;
    DeviceCapabilities caps;
    caps.deviceName = base.deviceName.data();
    caps.driverName = driver.driverName.data();
    caps.driverInfo = driver.driverInfo.data();
    caps.apiVersion = base.apiVersion;
    caps.maxImageDimension2D = base.limits.maxImageDimension2D;
    caps.maxImageDimensionCube = std::min(base.limits.maxImageDimensionCube, base.limits.maxImageDimension2D);
    caps.maxPerStageSamplers = base.limits.maxPerStageDescriptorSamplers;
    caps.maxPushConstantsSize = base.limits.maxPushConstantsSize;
    caps.subTexelPrecisionBits = base.limits.subTexelPrecisionBits;
    caps.mipmapPrecisionBits = base.limits.mipmapPrecisionBits;
    caps.maxPushDescriptors = props.get<vk::PhysicalDevicePushDescriptorPropertiesKHR>().maxPushDescriptors;
    caps.maxSamplerAnisotropy = core.samplerAnisotropy ? base.limits.maxSamplerAnisotropy : 1.0f;
    caps.timestampPeriodNs = base.limits.timestampPeriod;
    caps.timestamps = device.getQueueFamilyProperties()[queueFamily].timestampValidBits > 0;
    caps.customBorderColor =
        hasDeviceExtension(device, VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME) &&
        features.get<vk::PhysicalDeviceCustomBorderColorFeaturesEXT>().customBorderColors &&
        features.get<vk::PhysicalDeviceCustomBorderColorFeaturesEXT>().customBorderColorWithoutFormat;
    caps.tessellation = core.tessellationShader;
    caps.geometryShader = core.geometryShader;
    caps.shaderOutputLayer = features.get<vk::PhysicalDeviceVulkan12Features>().shaderOutputLayer;
    caps.msaa4 = static_cast<bool>(base.limits.framebufferColorSampleCounts &
                                   base.limits.framebufferDepthSampleCounts & vk::SampleCountFlagBits::e4);
    return caps;
}

vk::raii::Device createDevice(const vk::raii::PhysicalDevice& physical, std::uint32_t queueFamily,
                              const DeviceCapabilities& caps, bool presentation) {
    const auto supported =
        physical.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan13Features>();
    if (!supported.get<vk::PhysicalDeviceVulkan13Features>().dynamicRendering ||
        !supported.get<vk::PhysicalDeviceVulkan13Features>().synchronization2)
        throw Error("Vulkan device \"" + caps.deviceName + "\" lacks dynamicRendering or synchronization2");
    if (!hasDeviceExtension(physical, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME))
        throw Error("Vulkan device \"" + caps.deviceName + "\" lacks VK_KHR_push_descriptor");

    const auto& core = supported.get<vk::PhysicalDeviceFeatures2>().features;
    vk::StructureChain<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                       vk::PhysicalDeviceVulkan13Features, vk::PhysicalDeviceCustomBorderColorFeaturesEXT>
        enabled;
    auto& features = enabled.get<vk::PhysicalDeviceFeatures2>().features;
    features.samplerAnisotropy = core.samplerAnisotropy;
    features.tessellationShader = core.tessellationShader;
    features.geometryShader = core.geometryShader;
    features.fillModeNonSolid = core.fillModeNonSolid;
    features.independentBlend = core.independentBlend;
    features.sampleRateShading = core.sampleRateShading;
    features.imageCubeArray = core.imageCubeArray;
    enabled.get<vk::PhysicalDeviceVulkan12Features>().shaderOutputLayer = caps.shaderOutputLayer;
    enabled.get<vk::PhysicalDeviceVulkan13Features>().dynamicRendering = true;
    enabled.get<vk::PhysicalDeviceVulkan13Features>().synchronization2 = true;
    std::vector<const char*> extensions{VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (presentation) {
        if (!hasDeviceExtension(physical, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
            throw Error("Vulkan device \"" + caps.deviceName +
                        "\" cannot present to windows (no VK_KHR_swapchain)");
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    if (caps.customBorderColor) {
        extensions.push_back(VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
        enabled.get<vk::PhysicalDeviceCustomBorderColorFeaturesEXT>().customBorderColors = true;
        enabled.get<vk::PhysicalDeviceCustomBorderColorFeaturesEXT>().customBorderColorWithoutFormat = true;
    } else {
        enabled.unlink<vk::PhysicalDeviceCustomBorderColorFeaturesEXT>();
    }
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queueInfo{
        .queueFamilyIndex = queueFamily, .queueCount = 1, .pQueuePriorities = &priority};
    const vk::DeviceCreateInfo info{.pNext = &enabled.get<vk::PhysicalDeviceFeatures2>(),
                                    .queueCreateInfoCount = 1,
                                    .pQueueCreateInfos = &queueInfo,
                                    .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
                                    .ppEnabledExtensionNames = extensions.data()};
    return vk::raii::Device(physical, info);
}

} // namespace

std::vector<std::string> listDeviceNames() {
    vk::raii::Context loader;
    auto instance = createInstance(loader, nullptr);
    std::vector<std::string> names;
    for (const auto& device : enumerateDevices(instance))
        names.emplace_back(device.getProperties().deviceName.data());
    return names;
}

Context::Context(const ContextOptions& options) {
    if (options.validation.value_or(validationRequestedByEnvironment()))
        validation_ = std::make_unique<ValidationCounter>();
    instance_ = createInstance(loader_, validation_.get(), options.instanceExtensions);
    if (validation_)
        messenger_ = vk::raii::DebugUtilsMessengerEXT(instance_, messengerInfo(validation_.get()));
    physicalDevice_ = choosePhysicalDevice(instance_, options.deviceName);
    queueFamily_ = findGraphicsQueueFamily(physicalDevice_);
    capabilities_ = readCapabilities(physicalDevice_, queueFamily_);
    device_ = createDevice(physicalDevice_, queueFamily_, capabilities_, options.presentation);
    queue_ = vk::raii::Queue(device_, queueFamily_, 0);
    commandPool_ = vk::raii::CommandPool(
        device_, vk::CommandPoolCreateInfo{.flags = vk::CommandPoolCreateFlagBits::eTransient,
                                           .queueFamilyIndex = queueFamily_});
}

Context::~Context() = default;

void Context::destroyDevice() {
    if (*device_) device_.waitIdle();
    commandPool_ = nullptr;
    queue_ = nullptr;
    device_ = nullptr;
}

void Context::submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record) const {
    submitAndWait(record, SubmitSync{});
}

void Context::submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record,
                            const SubmitSync& sync) const {
    vk::raii::CommandBuffers buffers(device_,
                                     vk::CommandBufferAllocateInfo{.commandPool = *commandPool_,
                                                                   .level = vk::CommandBufferLevel::ePrimary,
                                                                   .commandBufferCount = 1});
    const auto& cmd = buffers.front();
    cmd.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    record(cmd);
    cmd.end();
    vk::raii::Fence fence(device_, vk::FenceCreateInfo{});
    const vk::CommandBufferSubmitInfo cmdInfo{.commandBuffer = *cmd};
    const vk::SemaphoreSubmitInfo waitInfo{.semaphore = sync.wait, .stageMask = sync.waitStage};
    const vk::SemaphoreSubmitInfo signalInfo{.semaphore = sync.signal,
                                             .stageMask = vk::PipelineStageFlagBits2::eAllCommands};
    queue_.submit2(vk::SubmitInfo2{.waitSemaphoreInfoCount = sync.wait ? 1u : 0u,
                                   .pWaitSemaphoreInfos = &waitInfo,
                                   .commandBufferInfoCount = 1,
                                   .pCommandBufferInfos = &cmdInfo,
                                   .signalSemaphoreInfoCount = sync.signal ? 1u : 0u,
                                   .pSignalSemaphoreInfos = &signalInfo},
                   *fence);
    if (device_.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
        throw Error("waiting for a Vulkan submission failed");
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, vk::MemoryPropertyFlags properties) const {
    const auto memory = physicalDevice_.getMemoryProperties();
    for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & properties) == properties)
            return i;
    throw Error("no Vulkan memory type with the required properties");
}

bool Context::supportsSampledLinear(vk::Format format) const {
    const auto props = physicalDevice_.getFormatProperties(format);
    const auto needed = vk::FormatFeatureFlagBits::eSampledImage |
                        vk::FormatFeatureFlagBits::eSampledImageFilterLinear |
                        vk::FormatFeatureFlagBits::eTransferDst;
    return (props.optimalTilingFeatures & needed) == needed;
}

} // namespace texgraph
