#include "core/samplers.h"

#include "core/vk_check.h"

namespace charcoal::core {

VkSampler createSampler(const Device& device, const SamplerDesc& desc) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = desc.filter;
    info.minFilter = desc.filter;
    info.mipmapMode = desc.mipmapMode;
    info.addressModeU = desc.addressU;
    info.addressModeV = desc.addressV;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.borderColor = desc.border;
    info.maxLod = desc.maxLod;
    VkSampler sampler = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(device.vk.vkCreateSampler(device.device, &info, device.allocator, &sampler));
    return sampler;
}

} // namespace charcoal::core
