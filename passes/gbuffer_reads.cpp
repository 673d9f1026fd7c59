#include "passes/gbuffer_reads.h"

#include "passes/input_formats.h"

#include "shaders/charcoal.frag.h"
#include "shaders/charcoal_gbuffer_rgba16f.frag.h"
#include "shaders/charcoal_gbuffer_rgba32f.frag.h"

#include <algorithm>
#include <array>
#include <string>

namespace charcoal::passes {

namespace {

// The storage reads' builds of the charcoal pass (CMakeLists.txt: charcoal_embed_shader_variant), one per
// format: the one list of the formats the pass reads G-buffers of as storage images.
struct StorageBuild {
    VkFormat format;
    std::span<const uint32_t> spirv;
};
constexpr std::array<StorageBuild, 2> kStorageBuilds = {{
    {VK_FORMAT_R16G16B16A16_SFLOAT, charcoal_gbuffer_rgba16f_frag_spirv},
    {VK_FORMAT_R32G32B32A32_SFLOAT, charcoal_gbuffer_rgba32f_frag_spirv},
}};

const StorageBuild* storageBuild(VkFormat format) {
    auto found = std::find_if(kStorageBuilds.begin(), kStorageBuilds.end(),
                              [&](const StorageBuild& build) { return build.format == format; });
    return found == kStorageBuilds.end() ? nullptr : &*found;
}

} // namespace

std::span<const uint32_t> charcoalFragmentSpirv(VkFormat storageFormat) {
    const StorageBuild* build = storageBuild(storageFormat);
    return build ? build->spirv : std::span<const uint32_t>(charcoal_frag_spirv);
}

void checkStorageFormat(VkFormat format, VkFormatFeatureFlags optimalFeatures) {
    if (format == VK_FORMAT_UNDEFINED) return;
    if (!storageBuild(format)) {
        std::string formats;
        for (const StorageBuild& build : kStorageBuilds)
            formats += std::string(formats.empty() ? "" : " or ") + formatName(build.format);
        throw Error(std::string("ContextCreateInfo::gbufferStorageFormat is ") + formatName(format) +
                    ": the pass reads G-buffers as storage images of " + formats +
                    " (VK_FORMAT_UNDEFINED: always through samplers)");
    }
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
