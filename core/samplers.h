// Samplers from one description: what a pass needs to say (filtering, addressing) and nothing else.
#pragma once

#include "core/device.h"

namespace charcoal::core {

struct SamplerDesc {
    VkFilter filter = VK_FILTER_LINEAR; // magnification and minification
    VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    VkSamplerAddressMode addressU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    VkSamplerAddressMode addressV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    VkBorderColor border = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE; // for CLAMP_TO_BORDER
    float maxLod = VK_LOD_CLAMP_NONE;                          // 0: level 0 only
};

// Nearest, clamped, level 0: for texelFetch-style reads of images the size of the frame (G-buffers).
inline constexpr SamplerDesc kPointClampSampler{VK_FILTER_NEAREST,
                                                VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE,
                                                0.0f};

VkSampler createSampler(const Device& device, const SamplerDesc& desc);

} // namespace charcoal::core
