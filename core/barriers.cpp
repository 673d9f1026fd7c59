#include "core/barriers.h"

namespace charcoal::core {

VkImageMemoryBarrier2 imageBarrier(VkImage image, const ImageState& from, const ImageState& to,
                                   VkImageAspectFlags aspect, uint32_t mipLevels, uint32_t arrayLayer) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = from.stages;
    barrier.srcAccessMask = from.access;
    barrier.dstStageMask = to.stages;
    barrier.dstAccessMask = to.access;
    barrier.oldLayout = from.layout;
    barrier.newLayout = to.layout;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, 0, mipLevels, arrayLayer, 1};
    return barrier;
}

VkBufferMemoryBarrier2 bufferBarrier(VkBuffer buffer, VkPipelineStageFlags2 fromStages,
                                     VkAccessFlags2 fromAccess, VkPipelineStageFlags2 toStages,
                                     VkAccessFlags2 toAccess) {
    VkBufferMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    barrier.srcStageMask = fromStages;
    barrier.srcAccessMask = fromAccess;
    barrier.dstStageMask = toStages;
    barrier.dstAccessMask = toAccess;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = buffer;
    barrier.offset = 0;
    barrier.size = VK_WHOLE_SIZE;
    return barrier;
}

void pipelineBarrier(const Device& device, VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                     std::span<const VkBufferMemoryBarrier2> buffers) {
    if (images.empty() && buffers.empty()) return;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = uint32_t(images.size());
    dependency.pImageMemoryBarriers = images.data();
    dependency.bufferMemoryBarrierCount = uint32_t(buffers.size());
    dependency.pBufferMemoryBarriers = buffers.data();
    device.vk.vkCmdPipelineBarrier2(cmd, &dependency);
}

} // namespace charcoal::core
