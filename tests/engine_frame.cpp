#include "engine_frame.h"

#include "core/barriers.h"
#include "core/transfer.h"
#include "core/vk_check.h"
#include "passes/input_formats.h"

#include <half.h>

#include <cstring>

namespace charcoal::testing {

namespace {

VkImageAspectFlags viewAspect(VkFormat format) {
    return passes::describeFormat(format).kind == passes::FormatKind::Depth ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                                            : VK_IMAGE_ASPECT_COLOR_BIT;
}

} // namespace

EngineImage createEngineImage(offline::HeadlessDevice& device, VkFormat format, VkExtent2D extent,
                              VkImageUsageFlags usage) {
    core::ImageDesc desc;
    desc.extent = extent;
    desc.format = format;
    desc.usage = usage;
    desc.aspect = viewAspect(format);
    return {core::createImage(device.device, desc), usage};
}

void destroyEngineImage(offline::HeadlessDevice& device, EngineImage& image) {
    core::destroyImage(device.device, image.image);
}

void uploadTexels(offline::HeadlessDevice& device, const EngineImage& image,
                  const std::vector<uint8_t>& texels) {
    const core::Device& d = device.device;
    core::Buffer staging =
        core::createBuffer(d, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryUse::Upload);
    std::memcpy(staging.mapped, texels.data(), texels.size());
    core::flushBuffer(d, staging);
    offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
        VkImageAspectFlags aspects = passes::barrierAspects(image.image.format);
        VkImageMemoryBarrier2 toCopy = core::imageBarrier(image.image.image, imageStates::discard,
                                                          imageStates::copyDestination, aspects);
        core::pipelineBarrier(d, cmd, {&toCopy, 1});
        core::copyBufferToImage(d, cmd, staging.buffer, 0, image.image.image, image.image.extent,
                                viewAspect(image.image.format));
    });
    core::destroyBuffer(d, staging);
}

std::string errorMessage(const std::function<void()>& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::vector<uint8_t> readTexels(offline::HeadlessDevice& device, const EngineImage& image,
                                size_t bytesPerTexel) {
    const core::Device& d = device.device;
    size_t bytes = size_t(image.image.extent.width) * image.image.extent.height * bytesPerTexel;
    core::Buffer readback =
        core::createBuffer(d, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUse::Readback);
    offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
        core::copyImageToHostBuffer(d, cmd, image.image.image, image.image.extent, readback.buffer);
    });
    core::invalidateBuffer(d, readback);
    const uint8_t* data = static_cast<const uint8_t*>(readback.mapped);
    std::vector<uint8_t> texels(data, data + bytes);
    core::destroyBuffer(d, readback);
    return texels;
}

OutputImage asReadbackOutput(const EngineImage& image) {
    return {image.image.image, image.image.view,     image.image.format,
            image.usage,       imageStates::discard, imageStates::copySource};
}

InputImage asInput(const EngineImage& image, const ImageState& before) {
    InputImage input;
    input.image = image.image.image;
    input.view = image.image.view;
    input.format = image.image.format;
    input.usage = image.usage;
    input.before = before;
    return input;
}

std::vector<uint8_t> gradientGBufferTexels(VkExtent2D extent) {
    std::vector<uint8_t> texels(size_t(extent.width) * extent.height * 8);
    for (uint32_t y = 0; y < extent.height; ++y)
        for (uint32_t x = 0; x < extent.width; ++x) {
            const float texel[4] = {0.15f + 0.7f * float(x) / float(extent.width), 0.1f + 0.02f * float(y),
                                    0.9f, 1.0f};
            for (int c = 0; c < 4; ++c) {
                const uint16_t bits = half(texel[c]).bits();
                std::memcpy(&texels[(size_t(y) * extent.width + x) * 8 + size_t(c) * 2], &bits, 2);
            }
        }
    return texels;
}

FrameInfo singleImageFrame(VkCommandBuffer cmd, const EngineImage& gbuffer, const ImageState& before,
                           const EngineImage& output, VkExtent2D extent) {
    FrameInfo frame;
    frame.commandBuffer = cmd;
    frame.gbuffer.images[0] = frame.gbuffer.images[1] = asInput(gbuffer, before);
    frame.output = asReadbackOutput(output);
    frame.extent = extent;
    return frame;
}

ContextCreateInfo contextInfoFor(offline::HeadlessDevice& device, VkExtent2D maxExtent,
                                 VkFormat outputFormat) {
    ContextCreateInfo info = offline::borrowedContextInfo(device);
    info.maxExtent = maxExtent;
    info.outputFormat = outputFormat;
    info.pushDescriptors = device.pushDescriptors;
    return info;
}

charcoal_context_create_info cContextInfoFor(offline::HeadlessDevice& device, VkExtent2D maxExtent,
                                             VkFormat outputFormat) {
    const ContextCreateInfo cpp = contextInfoFor(device, maxExtent, outputFormat);
    charcoal_context_create_info info;
    charcoal_context_create_info_defaults(&info);
    info.instance = cpp.instance;
    info.physical_device = cpp.physicalDevice;
    info.device = cpp.device;
    info.queue_family_index = cpp.queueFamilyIndex;
    info.get_instance_proc_addr = cpp.getInstanceProcAddr;
    info.get_device_proc_addr = cpp.getDeviceProcAddr;
    info.max_extent = cpp.maxExtent;
    info.output_format = cpp.outputFormat;
    info.push_descriptors = cpp.pushDescriptors ? VK_TRUE : VK_FALSE;
    return info;
}

} // namespace charcoal::testing
