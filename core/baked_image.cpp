#include "core/baked_image.h"

#include "core/barriers.h"

namespace charcoal::core {

BakedImage createBakedImage(const Device& device, VkExtent2D size, VkFormat format,
                            std::span<const uint32_t> fragmentSpirv, const FullscreenPassDesc& desc) {
    BakedImage bake;
    try {
        bake.image = createImage(device, {size, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
        bake.pass = createFullscreenPass(device, desc);
        bake.pipeline = createFullscreenPipeline(device, bake.pass, fragmentSpirv, format);
    } catch (...) {
        destroyBakedImage(device, bake);
        throw;
    }
    return bake;
}

void destroyBakedImage(const Device& device, BakedImage& bake) {
    if (bake.pipeline) device.vk.vkDestroyPipeline(device.device, bake.pipeline, device.allocator);
    destroyFullscreenPass(device, bake.pass);
    destroyImage(device, bake.image);
    bake = {};
}

void recordBake(const Device& device, BakedImage& bake, VkCommandBuffer cmd, VkExtent2D extent,
                std::span<const VkDescriptorImageInfo> images, const void* pushConstants, uint32_t slot) {
    const ImageState previous = bake.written ? imageStates::fragmentShaderSampled : imageStates::discard;
    VkImageMemoryBarrier2 toWrite = imageBarrier(bake.image.image, previous, imageStates::colorAttachmentWritten);
    pipelineBarrier(device, cmd, {&toWrite, 1});
    recordFullscreenDraw(device, cmd, bake.pass, {bake.pipeline, bake.image.view, extent, images, pushConstants, slot});
    VkImageMemoryBarrier2 toRead =
        imageBarrier(bake.image.image, imageStates::colorAttachmentWritten, imageStates::fragmentShaderSampled);
    pipelineBarrier(device, cmd, {&toRead, 1});
    bake.written = true;
}

} // namespace charcoal::core
