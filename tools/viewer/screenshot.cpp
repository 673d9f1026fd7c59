#include "screenshot.h"

#include "charcoal/error.h"
#include "charcoal/sync.h"
#include "core/barriers.h"
#include "offline/io/atomic_file.h"
#include "offline/io/png.h"

#include <cstring>
#include <utility>

namespace charcoal::viewer {

void recordScreenshotCopy(const core::Device& device, VkCommandBuffer cmd, VkImage image, VkFormat format,
                          VkOffset2D offset, VkExtent2D extent, const ImageState& after,
                          ScreenshotBuffer& target) {
    if (target.extent.width != extent.width || target.extent.height != extent.height) {
        core::destroyBuffer(device, target.buffer);
        target.buffer = core::createBuffer(device, VkDeviceSize(extent.width) * extent.height * 4,
                                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUse::Readback);
        target.extent = extent;
    }
    target.format = format;
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageOffset = {offset.x, offset.y, 0};
    region.imageExtent = {extent.width, extent.height, 1};
    device.vk.vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target.buffer.buffer,
                                     1, &region);
    VkImageMemoryBarrier2 onwards = core::imageBarrier(image, imageStates::copySource, after);
    VkBufferMemoryBarrier2 toHost = core::bufferBarrier(
        target.buffer.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    core::pipelineBarrier(device, cmd, {&onwards, 1}, {&toHost, 1});
}

void writeScreenshot(const core::Device& device, const ScreenshotBuffer& source,
                     const std::filesystem::path& path) {
    if (!source.buffer.buffer) throw Error("no frame was presented, so there is no screenshot to write");
    core::invalidateBuffer(device, source.buffer);
    io::ImageRgba8 image;
    image.width = source.extent.width;
    image.height = source.extent.height;
    const auto* bytes = static_cast<const uint8_t*>(source.buffer.mapped);
    image.pixels.assign(bytes, bytes + size_t(image.width) * image.height * 4);
    bool bgra = source.format == VK_FORMAT_B8G8R8A8_SRGB || source.format == VK_FORMAT_B8G8R8A8_UNORM;
    for (size_t i = 0; bgra && i < image.pixels.size(); i += 4)
        std::swap(image.pixels[i], image.pixels[i + 2]);
    io::writeAtomically(path, [&](const std::filesystem::path& temp) { io::writePng(temp, image); });
}

void destroyScreenshotBuffer(const core::Device& device, ScreenshotBuffer& buffer) {
    core::destroyBuffer(device, buffer.buffer);
    buffer = {};
}

} // namespace charcoal::viewer
