// Named synchronization2 barriers: each transition reads as one line, from one ImageState to another
// (the states are the public ones of charcoal/sync.h). Nothing here uses ALL_COMMANDS or MEMORY_READ/WRITE.
#pragma once

#include "charcoal/sync.h"
#include "core/device.h"

#include <array>
#include <cstddef>
#include <span>

namespace charcoal::core {

// An image the pass rewrites whole whose contents it does not know (before its first write, or after
// Context::discardRecorded): the old contents go, but earlier submissions' fragment reads of it, if any,
// still come first (the write-after-read an undefined layout alone would not order).
inline constexpr ImageState kRewrittenAfterSampling{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                                                    VK_IMAGE_LAYOUT_UNDEFINED};

VkImageMemoryBarrier2 imageBarrier(VkImage image, const ImageState& from, const ImageState& to,
                                   VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT,
                                   uint32_t mipLevels = VK_REMAINING_MIP_LEVELS, uint32_t arrayLayer = 0);

VkBufferMemoryBarrier2 bufferBarrier(VkBuffer buffer, VkPipelineStageFlags2 fromStages,
                                     VkAccessFlags2 fromAccess, VkPipelineStageFlags2 toStages,
                                     VkAccessFlags2 toAccess);

// One vkCmdPipelineBarrier2 for all the given barriers; records nothing when both lists are empty.
void pipelineBarrier(const Device& device, VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                     std::span<const VkBufferMemoryBarrier2> buffers = {});

} // namespace charcoal::core

namespace charcoal::core {

// Image barriers gathered for one vkCmdPipelineBarrier2, in fixed storage (nothing allocated per frame).
// An image layer added twice (one image in several roles) keeps its first barrier: it is transitioned once.
// Two layers of one image (two views of an array G-buffer) are two subresources, each with its barrier.
template <size_t Capacity> class ImageBarrierBatch {
public:
    void add(const VkImageMemoryBarrier2& barrier) {
        for (size_t i = 0; i < count_; ++i)
            if (barriers_[i].image == barrier.image &&
                barriers_[i].subresourceRange.baseArrayLayer == barrier.subresourceRange.baseArrayLayer)
                return;
        if (count_ < Capacity) barriers_[count_++] = barrier;
    }
    void record(const Device& device, VkCommandBuffer cmd) const {
        pipelineBarrier(device, cmd, std::span(barriers_.data(), count_));
    }

private:
    std::array<VkImageMemoryBarrier2, Capacity> barriers_{};
    size_t count_ = 0;
};

} // namespace charcoal::core
