// Plain GPU resources with free create/destroy functions. Each owns its memory, a vkAllocateMemory of its
// own or a block of the engine's allocator (Device::memoryAllocator); destroy* resets to empty and accepts
// an empty resource, so cleanup paths need no special cases.
#pragma once

#include "core/device.h"

#include <cstddef>
#include <cstdint>

namespace charcoal::core {

// Where a resource's memory came from: its own vkAllocateMemory (block.memory alone set, offset 0), or the
// engine's allocator (fromAllocator: freed through it, never mapped or flushed here).
struct OwnedMemory {
    MemoryBlock block;
    bool fromAllocator = false;
};

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    OwnedMemory memory;
    VkDeviceSize size = 0;
    VkDeviceSize allocated = 0; // the memory's size, as Device::ledger counts it
    bool hostVisible = false;   // created for MemoryUse::Upload or Readback
    void* mapped = nullptr;     // persistently mapped when created host-visible
};

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    OwnedMemory memory;
    VkDeviceSize allocated = 0; // the memory's size (device-local), as Device::ledger counts it
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    uint32_t mipLevels = 1;
};

struct ImageDesc {
    VkExtent2D extent{0, 0};
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
    uint32_t mipLevels = 1;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

enum class MemoryUse {
    DeviceLocal, // images and buffers only the GPU touches
    Upload,      // host-visible, host-coherent; CPU writes, GPU reads
    Readback,    // host-visible, preferably host-cached; GPU writes, CPU reads
};

// Throws charcoal::Error naming the size and usage when no memory type fits.
uint32_t findMemoryType(const Device& device, uint32_t typeBits, MemoryUse use);

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
void destroyBuffer(const Device& device, Buffer& buffer);
// Makes host writes visible to the device (no-op on coherent memory) / device writes visible to the host.
void flushBuffer(const Device& device, const Buffer& buffer);
void invalidateBuffer(const Device& device, const Buffer& buffer);

Image createImage(const Device& device, const ImageDesc& desc);
void destroyImage(const Device& device, Image& image);

VkImageView createImageView(const Device& device, VkImage image, VkFormat format, VkImageAspectFlags aspect,
                            uint32_t mipLevels = 1);

} // namespace charcoal::core
