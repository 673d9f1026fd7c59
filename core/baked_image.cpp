#include "core/baked_image.h"

#include "core/barriers.h"

namespace charcoal::core {

namespace {

// The bake's images at `size`, one per format, with the usage its readState needs.
void createImages(const Device& device, BakedImage& bake, VkExtent2D size,
                  std::span<const VkFormat> formats) {
    const VkImageUsageFlags readUsage = bake.readState.layout == VK_IMAGE_LAYOUT_GENERAL
                                            ? VK_IMAGE_USAGE_STORAGE_BIT
                                            : VK_IMAGE_USAGE_SAMPLED_BIT;
    for (VkFormat format : formats) {
        bake.images.push_back(
            createImage(device, {size, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | readUsage}));
        bake.views.push_back(bake.images.back().view);
    }
}

} // namespace

BakedImage createBakedImage(const Device& device, VkExtent2D size, std::span<const VkFormat> formats,
                            std::span<const uint32_t> fragmentSpirv, const FullscreenPassDesc& desc,
                            const ImageState& readState) {
    BakedImage bake;
    bake.readState = readState;
    try {
        createImages(device, bake, size, formats);
        bake.pass = createFullscreenPass(device, desc);
        if (!fragmentSpirv.empty())
            bake.pipeline = createFullscreenPipeline(device, bake.pass, fragmentSpirv, formats);
    } catch (...) {
        destroyBakedImage(device, bake);
        throw;
    }
    return bake;
}

void resizeBakedImage(const Device& device, BakedImage& bake, VkExtent2D size) {
    std::vector<VkFormat> formats;
    for (Image& image : bake.images) {
        formats.push_back(image.format);
        destroyImage(device, image);
    }
    bake.images.clear();
    bake.views.clear();
    bake.written = false;
    createImages(device, bake, size, formats);
}

void destroyBakedImage(const Device& device, BakedImage& bake) {
    if (bake.pipeline) device.vk.vkDestroyPipeline(device.device, bake.pipeline, device.allocator);
    destroyFullscreenPass(device, bake.pass);
    for (Image& image : bake.images)
        destroyImage(device, image);
    bake = {};
}

void recordBake(const Device& device, BakedImage& bake, VkCommandBuffer cmd, VkExtent2D extent,
                std::span<const VkDescriptorImageInfo> images, const void* pushConstants, uint32_t slot,
                VkPipeline pipeline, std::span<const VkDescriptorBufferInfo> uniformBuffers) {
    const ImageState previous = bake.written ? bake.readState : kRewrittenAfterSampling;
    ImageBarrierBatch<kMaxFullscreenTargets> toWrite, toRead;
    for (const Image& image : bake.images) {
        toWrite.add(imageBarrier(image.image, previous, imageStates::colorAttachmentWritten));
        toRead.add(imageBarrier(image.image, imageStates::colorAttachmentWritten, bake.readState));
    }
    toWrite.record(device, cmd);
    recordFullscreenDraw(device, cmd, bake.pass,
                         {pipeline ? pipeline : bake.pipeline,
                          bake.views,
                          extent,
                          images,
                          pushConstants,
                          slot,
                          {0, 0},
                          uniformBuffers});
    toRead.record(device, cmd);
    bake.written = true;
}

} // namespace charcoal::core
