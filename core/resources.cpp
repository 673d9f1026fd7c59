#include "core/resources.h"

#include "charcoal/error.h"
#include "core/vk_check.h"

#include <cstdio>
#include <exception>
#include <string>

namespace charcoal::core {

namespace {

std::string hex(uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "%x", value);
    return text;
}

void* mapWhole(const Device& device, VkDeviceMemory memory) {
    void* mapped = nullptr;
    CHARCOAL_VK_CHECK(device.vk.vkMapMemory(device.device, memory, 0, VK_WHOLE_SIZE, 0, &mapped));
    return mapped;
}

VkMemoryPropertyFlags requiredFlags(MemoryUse use) {
    switch (use) {
    case MemoryUse::DeviceLocal:
        return 0;
    case MemoryUse::Upload:
    case MemoryUse::Readback:
        return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
    }
    return 0;
}

VkMemoryPropertyFlags preferredFlags(MemoryUse use) {
    switch (use) {
    case MemoryUse::DeviceLocal:
        return VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    case MemoryUse::Upload:
        return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    case MemoryUse::Readback:
        return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    }
    return 0;
}

// The engine's allocator's block for `requirements`, checked: a block that breaks the contract
// (charcoal/memory.h) is given back and refused by name, so nothing is bound to memory it cannot use.
OwnedMemory allocateFromEngine(const Device& device, const VkMemoryRequirements& requirements, MemoryUse use,
                               bool image) {
    // The flags the pass's own allocations ask for, and host-visible memory coherent besides: the pass
    // writes and reads the engine's blocks without flushing or invalidating them.
    const VkMemoryPropertyFlags required =
        requiredFlags(use) | (use == MemoryUse::DeviceLocal ? 0 : VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    const VkMemoryPropertyFlags preferred = preferredFlags(use) & ~required;
    const std::string what = std::to_string(requirements.size) + " bytes of " +
                             (use == MemoryUse::DeviceLocal ? "device-local" : "host-visible, coherent") +
                             " memory (memory type bits 0x" + hex(requirements.memoryTypeBits) + ")";
    OwnedMemory owned{{}, true};
    try {
        owned.block = device.memoryAllocator->allocate({requirements, required, preferred, image});
    } catch (const std::exception& error) {
        throw Error("the engine's memory allocator (ContextCreateInfo::memoryAllocator) refused " + what +
                    ": " + error.what());
    } catch (...) {
        throw Error("the engine's memory allocator (ContextCreateInfo::memoryAllocator) refused " + what);
    }
    const MemoryBlock& b = owned.block;
    std::string wrong;
    const VkPhysicalDeviceMemoryProperties& props = device.memoryProperties;
    if (!b.memory)
        wrong = "returned no memory";
    else if (requirements.alignment && b.offset % requirements.alignment)
        wrong = "returned offset " + std::to_string(b.offset) + ", not a multiple of the alignment " +
                std::to_string(requirements.alignment);
    else if (b.memoryTypeIndex >= props.memoryTypeCount ||
             !(requirements.memoryTypeBits & (1u << b.memoryTypeIndex)))
        wrong = "returned memory type " + std::to_string(b.memoryTypeIndex) + ", not one of the type bits";
    else if ((props.memoryTypes[b.memoryTypeIndex].propertyFlags & required) != required)
        wrong = "returned memory type " + std::to_string(b.memoryTypeIndex) +
                ", which lacks property flags 0x" +
                hex(required & ~props.memoryTypes[b.memoryTypeIndex].propertyFlags);
    else if (use != MemoryUse::DeviceLocal && !b.mapped)
        wrong = "returned host-visible memory with no mapped pointer (MemoryBlock::mapped)";
    if (!wrong.empty()) {
        if (b.memory) device.memoryAllocator->free(b);
        throw Error("the engine's memory allocator (ContextCreateInfo::memoryAllocator), asked for " + what +
                    ", " + wrong);
    }
    if (device.ledger) device.ledger->allocated(requirements.size, use != MemoryUse::DeviceLocal);
    return owned;
}

OwnedMemory allocate(const Device& device, const VkMemoryRequirements& requirements, MemoryUse use,
                     bool image) {
    if (device.memoryAllocator) return allocateFromEngine(device, requirements, use, image);
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = findMemoryType(device, requirements.memoryTypeBits, use);
    OwnedMemory owned;
    CHARCOAL_VK_CHECK(
        device.vk.vkAllocateMemory(device.device, &info, device.allocator, &owned.block.memory));
    owned.block.memoryTypeIndex = info.memoryTypeIndex;
    if (device.ledger) device.ledger->allocated(requirements.size, use != MemoryUse::DeviceLocal);
    return owned;
}

// Gives the memory back, by the way it came; `bytes` and `hostVisible` as the ledger counted it.
void release(const Device& device, OwnedMemory& owned, VkDeviceSize bytes, bool hostVisible) {
    if (!owned.block.memory) return;
    if (owned.fromAllocator)
        device.memoryAllocator->free(owned.block);
    else
        device.vk.vkFreeMemory(device.device, owned.block.memory, device.allocator);
    if (device.ledger) device.ledger->freed(bytes, hostVisible);
    owned = {};
}

} // namespace

uint32_t findMemoryType(const Device& device, uint32_t typeBits, MemoryUse use) {
    const VkPhysicalDeviceMemoryProperties& props = device.memoryProperties;
    VkMemoryPropertyFlags required = requiredFlags(use);
    VkMemoryPropertyFlags preferred = preferredFlags(use) | required;
    // First a type with everything we would like, then one with what we cannot do without.
    for (VkMemoryPropertyFlags wanted : {preferred, required}) {
        for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
            if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
        }
    }
    throw Error("no Vulkan memory type fits type bits 0x" + std::to_string(typeBits) +
                " with property flags " + std::to_string(required));
}

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use) {
    Buffer buffer;
    buffer.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    try {
        CHARCOAL_VK_CHECK(device.vk.vkCreateBuffer(device.device, &info, device.allocator, &buffer.buffer));
        VkMemoryRequirements requirements;
        device.vk.vkGetBufferMemoryRequirements(device.device, buffer.buffer, &requirements);
        buffer.memory = allocate(device, requirements, use, false);
        buffer.allocated = requirements.size;
        buffer.hostVisible = use != MemoryUse::DeviceLocal;
        const MemoryBlock& block = buffer.memory.block;
        CHARCOAL_VK_CHECK(
            device.vk.vkBindBufferMemory(device.device, buffer.buffer, block.memory, block.offset));
        if (use != MemoryUse::DeviceLocal)
            buffer.mapped = buffer.memory.fromAllocator ? block.mapped : mapWhole(device, block.memory);
    } catch (...) {
        destroyBuffer(device, buffer);
        throw;
    }
    return buffer;
}

void destroyBuffer(const Device& device, Buffer& buffer) {
    if (buffer.mapped && !buffer.memory.fromAllocator)
        device.vk.vkUnmapMemory(device.device, buffer.memory.block.memory);
    if (buffer.buffer) device.vk.vkDestroyBuffer(device.device, buffer.buffer, device.allocator);
    release(device, buffer.memory, buffer.allocated, buffer.hostVisible);
    buffer = {};
}

// The engine's blocks are coherent (required of its allocator), and may share their VkDeviceMemory with
// others: nothing to flush, and no whole-memory range to name.
void flushBuffer(const Device& device, const Buffer& buffer) {
    if (buffer.memory.fromAllocator) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer.memory.block.memory;
    range.size = VK_WHOLE_SIZE;
    CHARCOAL_VK_CHECK(device.vk.vkFlushMappedMemoryRanges(device.device, 1, &range));
}

void invalidateBuffer(const Device& device, const Buffer& buffer) {
    if (buffer.memory.fromAllocator) return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer.memory.block.memory;
    range.size = VK_WHOLE_SIZE;
    CHARCOAL_VK_CHECK(device.vk.vkInvalidateMappedMemoryRanges(device.device, 1, &range));
}

Image createImage(const Device& device, const ImageDesc& desc) {
    Image image;
    image.format = desc.format;
    image.extent = desc.extent;
    image.mipLevels = desc.mipLevels;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.extent.width, desc.extent.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = 1;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    try {
        CHARCOAL_VK_CHECK(device.vk.vkCreateImage(device.device, &info, device.allocator, &image.image));
        VkMemoryRequirements requirements;
        device.vk.vkGetImageMemoryRequirements(device.device, image.image, &requirements);
        image.memory = allocate(device, requirements, MemoryUse::DeviceLocal, true);
        image.allocated = requirements.size;
        CHARCOAL_VK_CHECK(device.vk.vkBindImageMemory(device.device, image.image, image.memory.block.memory,
                                                      image.memory.block.offset));
        image.view = createImageView(device, image.image, desc.format, desc.aspect, desc.mipLevels);
    } catch (...) {
        destroyImage(device, image);
        throw;
    }
    return image;
}

void destroyImage(const Device& device, Image& image) {
    if (image.view) device.vk.vkDestroyImageView(device.device, image.view, device.allocator);
    if (image.image) device.vk.vkDestroyImage(device.device, image.image, device.allocator);
    release(device, image.memory, image.allocated, false);
    image = {};
}

VkImageView createImageView(const Device& device, VkImage image, VkFormat format, VkImageAspectFlags aspect,
                            uint32_t mipLevels) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image;
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = format;
    info.subresourceRange = {aspect, 0, mipLevels, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(device.vk.vkCreateImageView(device.device, &info, device.allocator, &view));
    return view;
}

} // namespace charcoal::core
