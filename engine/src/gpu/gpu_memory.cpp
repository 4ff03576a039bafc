#include "texgraph/gpu/gpu_memory.hpp"

#include "texgraph/gpu/context.hpp"

#include <cstring>
#include <utility>

namespace texgraph {

std::uint64_t DeviceMemoryTally::total() const {
    std::uint64_t sum = 0;
    for (const auto& bytes : bytes_)
        sum += bytes;
    return sum;
}

TalliedAllocation::TalliedAllocation(DeviceMemoryTally& tally, DeviceMemoryUse use, std::uint64_t bytes)
    : tally_(&tally), use_(use), bytes_(bytes) {
    tally.add(use, bytes);
}

TalliedAllocation::TalliedAllocation(TalliedAllocation&& other) noexcept
    : tally_(std::exchange(other.tally_, nullptr)), use_(other.use_), bytes_(std::exchange(other.bytes_, 0)) {
}

TalliedAllocation& TalliedAllocation::operator=(TalliedAllocation&& other) noexcept {
    if (this != &other) {
        if (tally_) tally_->remove(use_, bytes_);
        tally_ = std::exchange(other.tally_, nullptr);
        use_ = other.use_;
        bytes_ = std::exchange(other.bytes_, 0);
    }
    return *this;
}

TalliedAllocation::~TalliedAllocation() {
    if (tally_) tally_->remove(use_, bytes_);
}

GpuBuffer GpuBuffer::create(const Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage,
                            bool hostVisible) {
    GpuBuffer result;
    result.size = size;
    result.buffer = vk::raii::Buffer(context.device(), vk::BufferCreateInfo{.size = size, .usage = usage});
    const auto requirements = result.buffer.getMemoryRequirements();
    const auto properties =
        hostVisible ? vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent
                    : vk::MemoryPropertyFlagBits::eDeviceLocal;
    result.memory = vk::raii::DeviceMemory(
        context.device(), vk::MemoryAllocateInfo{.allocationSize = requirements.size,
                                                 .memoryTypeIndex = context.findMemoryType(
                                                     requirements.memoryTypeBits, properties)});
    result.buffer.bindMemory(*result.memory, 0);
    const bool mesh = static_cast<bool>(
        usage & (vk::BufferUsageFlagBits::eVertexBuffer | vk::BufferUsageFlagBits::eIndexBuffer));
    result.tally = TalliedAllocation(
        context.memoryTally(), mesh ? DeviceMemoryUse::Mesh : DeviceMemoryUse::Other, requirements.size);
    if (hostVisible) result.mapped = result.memory.mapMemory(0, VK_WHOLE_SIZE);
    return result;
}

GpuBuffer GpuBuffer::withData(const Context& context, std::span<const std::byte> bytes,
                              vk::BufferUsageFlags usage) {
    auto result = create(context, bytes.size(), usage, true);
    std::memcpy(result.mapped, bytes.data(), bytes.size());
    return result;
}

GpuImage GpuImage::create(const Context& context, const GpuImageDesc& desc) {
    GpuImage result;
    result.desc = desc;
    result.image = vk::raii::Image(
        context.device(),
        vk::ImageCreateInfo{.flags = desc.cubeCompatible ? vk::ImageCreateFlagBits::eCubeCompatible
                                                         : vk::ImageCreateFlags{},
                            .imageType = vk::ImageType::e2D,
                            .format = desc.format,
                            .extent = vk::Extent3D{desc.extent.width, desc.extent.height, 1},
                            .mipLevels = desc.mipLevels,
                            .arrayLayers = desc.layers,
                            .samples = desc.samples,
                            .tiling = vk::ImageTiling::eOptimal,
                            .usage = desc.usage,
                            .sharingMode = vk::SharingMode::eExclusive,
                            .initialLayout = vk::ImageLayout::eUndefined});
    const auto requirements = result.image.getMemoryRequirements();
    result.memory = vk::raii::DeviceMemory(
        context.device(),
        vk::MemoryAllocateInfo{.allocationSize = requirements.size,
                               .memoryTypeIndex = context.findMemoryType(
                                   requirements.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal)});
    result.image.bindMemory(*result.memory, 0);
    const bool attachment = static_cast<bool>(desc.usage & (vk::ImageUsageFlagBits::eColorAttachment |
                                                            vk::ImageUsageFlagBits::eDepthStencilAttachment));
    result.tally =
        TalliedAllocation(context.memoryTally(),
                          attachment ? DeviceMemoryUse::Target : DeviceMemoryUse::Texture, requirements.size);
    return result;
}

vk::raii::ImageView createImageView(const Context& context, const GpuImage& image, vk::ImageViewType viewType,
                                    vk::ImageAspectFlags aspect, std::uint32_t baseLayer,
                                    std::uint32_t layerCount, vk::ComponentMapping swizzle) {
    return vk::raii::ImageView(
        context.device(), vk::ImageViewCreateInfo{.image = *image.image,
                                                  .viewType = viewType,
                                                  .format = image.desc.format,
                                                  .components = swizzle,
                                                  .subresourceRange = {.aspectMask = aspect,
                                                                       .baseMipLevel = 0,
                                                                       .levelCount = image.desc.mipLevels,
                                                                       .baseArrayLayer = baseLayer,
                                                                       .layerCount = layerCount}});
}

void transitionImage(const vk::raii::CommandBuffer& cmd, vk::Image image, vk::ImageAspectFlags aspect,
                     vk::ImageLayout from, vk::ImageLayout to, std::uint32_t baseLayer,
                     std::uint32_t layerCount) {
    const vk::ImageMemoryBarrier2 barrier{.srcStageMask = vk::PipelineStageFlagBits2::eAllCommands,
                                          .srcAccessMask = vk::AccessFlagBits2::eMemoryWrite,
                                          .dstStageMask = vk::PipelineStageFlagBits2::eAllCommands,
                                          .dstAccessMask = vk::AccessFlagBits2::eMemoryRead |
                                                           vk::AccessFlagBits2::eMemoryWrite,
                                          .oldLayout = from,
                                          .newLayout = to,
                                          .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .image = image,
                                          .subresourceRange = {.aspectMask = aspect,
                                                               .baseMipLevel = 0,
                                                               .levelCount = VK_REMAINING_MIP_LEVELS,
                                                               .baseArrayLayer = baseLayer,
                                                               .layerCount = layerCount}};
    cmd.pipelineBarrier2(vk::DependencyInfo{.imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier});
}

} // namespace texgraph
