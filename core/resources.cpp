#include "core/resources.h"

#include "charcoal/error.h"
#include "core/vk_check.h"

#include <string>

namespace charcoal::core {

namespace {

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

VkDeviceMemory allocate(const Device& device, const VkMemoryRequirements& requirements, MemoryUse use) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = findMemoryType(device, requirements.memoryTypeBits, use);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(device.vk.vkAllocateMemory(device.device, &info, device.allocator, &memory));
    if (device.ledger) device.ledger->allocated(requirements.size, use != MemoryUse::DeviceLocal);
    return memory;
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
        buffer.memory = allocate(device, requirements, use);
        buffer.allocated = requirements.size;
        buffer.hostVisible = use != MemoryUse::DeviceLocal;
        CHARCOAL_VK_CHECK(device.vk.vkBindBufferMemory(device.device, buffer.buffer, buffer.memory, 0));
        if (use != MemoryUse::DeviceLocal)
            CHARCOAL_VK_CHECK(
                device.vk.vkMapMemory(device.device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped));
    } catch (...) {
        destroyBuffer(device, buffer);
        throw;
    }
    return buffer;
}

void destroyBuffer(const Device& device, Buffer& buffer) {
    if (buffer.mapped) device.vk.vkUnmapMemory(device.device, buffer.memory);
    if (buffer.buffer) device.vk.vkDestroyBuffer(device.device, buffer.buffer, device.allocator);
    if (buffer.memory) {
        device.vk.vkFreeMemory(device.device, buffer.memory, device.allocator);
        if (device.ledger) device.ledger->freed(buffer.allocated, buffer.hostVisible);
    }
    buffer = {};
}

void flushBuffer(const Device& device, const Buffer& buffer) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer.memory;
    range.size = VK_WHOLE_SIZE;
    CHARCOAL_VK_CHECK(device.vk.vkFlushMappedMemoryRanges(device.device, 1, &range));
}

void invalidateBuffer(const Device& device, const Buffer& buffer) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer.memory;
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
        image.memory = allocate(device, requirements, MemoryUse::DeviceLocal);
        image.allocated = requirements.size;
        CHARCOAL_VK_CHECK(device.vk.vkBindImageMemory(device.device, image.image, image.memory, 0));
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
    if (image.memory) {
        device.vk.vkFreeMemory(device.device, image.memory, device.allocator);
        if (device.ledger) device.ledger->freed(image.allocated, false);
    }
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
