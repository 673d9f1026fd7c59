// tools/viewer/screenshot.h — --screenshot and --window-screenshot: copies of the swapchain images.
//
// Each frame in flight has its own buffers, so a copy never races the frame before it; the frame loop
// writes the ones of the last frame it submitted once the GPU is idle. The drawing is copied between the
// scene and the panel (so the panel never reaches it), the window as presented after the panel.
#pragma once

#include "charcoal/sync.h"
#include "core/resources.h"

#include <filesystem>

namespace charcoal::viewer {

struct ScreenshotBuffer {
    core::Buffer buffer;
    VkExtent2D extent{0, 0};
    VkFormat format = VK_FORMAT_UNDEFINED; // one of the 8-bit formats chooseSurfaceFormat picks
};

// Records the copy of `region` of `image` (in imageStates::copySource) into `target` and the image's
// transition to `after`. Reallocates `target` when the size changed: the GPU must be done with it (the
// frame's fence was waited for).
void recordScreenshotCopy(const core::Device& device, VkCommandBuffer cmd, VkImage image, VkFormat format,
                          VkOffset2D offset, VkExtent2D extent, const ImageState& after,
                          ScreenshotBuffer& target);

// Writes the copied pixels as an RGBA PNG, atomically. The GPU must have finished the copy.
void writeScreenshot(const core::Device& device, const ScreenshotBuffer& source,
                     const std::filesystem::path& path);

void destroyScreenshotBuffer(const core::Device& device, ScreenshotBuffer& buffer);

} // namespace charcoal::viewer
