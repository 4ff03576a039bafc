// Buffers and images bound to their own device memory. texgraph makes few, large allocations (textures,
// targets, meshes), so one dedicated allocation per resource is simple and well within lavapipe's limits.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vulkan/vulkan_raii.hpp>

namespace texgraph {

class Context;

// What an allocation holds, from its resource's usage: images that are attachments are targets, other
// images textures; buffers of vertices or indices meshes; the rest (uniforms, staging) other.
enum class DeviceMemoryUse { Texture, Target, Mesh, Other };

// The device memory a Context's resources hold now, by use: each allocation's size while it is alive.
class DeviceMemoryTally {
public:
    std::uint64_t bytes(DeviceMemoryUse use) const { return bytes_[static_cast<std::size_t>(use)]; }
    std::uint64_t total() const;
    void add(DeviceMemoryUse use, std::uint64_t bytes) { bytes_[static_cast<std::size_t>(use)] += bytes; }
    void remove(DeviceMemoryUse use, std::uint64_t bytes) { bytes_[static_cast<std::size_t>(use)] -= bytes; }

private:
    std::array<std::atomic<std::uint64_t>, 4> bytes_{}; // resources are made on several threads
};

// One allocation's share of its Context's tally, given back when the allocation goes (move-only).
class TalliedAllocation {
public:
    TalliedAllocation() = default;
    TalliedAllocation(DeviceMemoryTally& tally, DeviceMemoryUse use, std::uint64_t bytes);
    TalliedAllocation(TalliedAllocation&& other) noexcept;
    TalliedAllocation& operator=(TalliedAllocation&& other) noexcept;
    ~TalliedAllocation();

private:
    DeviceMemoryTally* tally_ = nullptr;
    DeviceMemoryUse use_ = DeviceMemoryUse::Other;
    std::uint64_t bytes_ = 0;
};

struct GpuBuffer {
    vk::raii::Buffer buffer{nullptr};
    vk::raii::DeviceMemory memory{nullptr};
    vk::DeviceSize size = 0;
    void* mapped = nullptr; // host-visible buffers stay mapped for their lifetime
    TalliedAllocation tally;

    // Host-visible, coherent when `hostVisible`; device-local otherwise.
    static GpuBuffer create(const Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage,
                            bool hostVisible);
    // A host-visible buffer holding `bytes`.
    static GpuBuffer withData(const Context& context, std::span<const std::byte> bytes,
                              vk::BufferUsageFlags usage);
};

struct GpuImageDesc {
    vk::Format format = vk::Format::eR8G8B8A8Unorm;
    vk::Extent2D extent{1, 1};
    std::uint32_t mipLevels = 1;
    std::uint32_t layers = 1;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    vk::ImageUsageFlags usage;
    bool cubeCompatible = false;
};

struct GpuImage {
    vk::raii::Image image{nullptr};
    vk::raii::DeviceMemory memory{nullptr};
    GpuImageDesc desc;
    TalliedAllocation tally;

    static GpuImage create(const Context& context, const GpuImageDesc& desc);
};

// A view of `image` over the given layers and all mips; `viewType` 2D, 2D_ARRAY or CUBE; `swizzle` for
// base formats.
vk::raii::ImageView createImageView(const Context& context, const GpuImage& image, vk::ImageViewType viewType,
                                    vk::ImageAspectFlags aspect, std::uint32_t baseLayer,
                                    std::uint32_t layerCount, vk::ComponentMapping swizzle = {});

// Records a layout transition of all mips and the given layers (synchronization2, conservative stages: these
// are whole-pass boundaries, not hot paths).
void transitionImage(const vk::raii::CommandBuffer& cmd, vk::Image image, vk::ImageAspectFlags aspect,
                     vk::ImageLayout from, vk::ImageLayout to, std::uint32_t baseLayer = 0,
                     std::uint32_t layerCount = VK_REMAINING_ARRAY_LAYERS);

} // namespace texgraph
