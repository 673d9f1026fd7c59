#include "passes/gbuffer_reads.h"

#include "passes/input_formats.h"

#include <algorithm>
#include <array>

namespace charcoal::passes {

namespace {
constexpr std::array<VkFormat, 2> kStorageReadFormats = {VK_FORMAT_R16G16B16A16_SFLOAT,
                                                         VK_FORMAT_R32G32B32A32_SFLOAT};
} // namespace

std::span<const VkFormat> storageReadFormats() {
    return kStorageReadFormats;
}

void checkStorageFormat(VkFormat format, VkFormatFeatureFlags optimalFeatures) {
    if (format == VK_FORMAT_UNDEFINED) return;
    if (std::find(kStorageReadFormats.begin(), kStorageReadFormats.end(), format) ==
        kStorageReadFormats.end())
        throw Error(std::string("ContextCreateInfo::gbufferStorageFormat is ") + formatName(format) +
                    ": the pass reads G-buffers as storage images of VK_FORMAT_R16G16B16A16_SFLOAT or "
                    "VK_FORMAT_R32G32B32A32_SFLOAT (VK_FORMAT_UNDEFINED: always through samplers)");
    if (!(optimalFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
        throw Error(std::string("ContextCreateInfo::gbufferStorageFormat ") + formatName(format) +
                    " cannot be a storage image on this device (no VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT): "
                    "leave it VK_FORMAT_UNDEFINED");
}

bool readsAsStorage(VkFormat storageFormat, const GBufferInput& gbuffer) {
    if (storageFormat == VK_FORMAT_UNDEFINED) return false;
    for (uint32_t i = 0; i < gbuffer.imageCount && i < kMaxGBufferImages; ++i) {
        const InputImage& image = gbuffer.images[i];
        if (image.format != storageFormat || !(image.usage & VK_IMAGE_USAGE_STORAGE_BIT)) return false;
    }
    return true;
}

} // namespace charcoal::passes
