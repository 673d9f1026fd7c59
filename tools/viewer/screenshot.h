// tools/viewer/screenshot.h — --screenshot: copies of the swapchain images as they are presented.
//
// Each frame in flight has its own buffer, so a copy never races the frame before it; the frame loop
// writes the one of the last frame it submitted once the GPU is idle. The copy sits between the pass and
// presentation: the pass leaves the image as a copy source, the copy reads it, one barrier hands it on.
#pragma once

#include "core/resources.h"

#include <filesystem>

namespace charcoal::viewer {

struct ScreenshotBuffer {
    core::Buffer buffer;
    VkExtent2D extent{0, 0};
    VkFormat format = VK_FORMAT_UNDEFINED; // one of the 8-bit formats chooseSurfaceFormat picks
};

// Records the copy of `image` (in imageStates::copySource) into `target` and the image's transition to
// imageStates::present. Reallocates `target` when the size changed: the GPU must be done with it (the
// frame's fence was waited for).
void recordScreenshotCopy(const core::Device& device, VkCommandBuffer cmd, VkImage image, VkFormat format,
                          VkExtent2D extent, ScreenshotBuffer& target);

// Writes the copied pixels as an RGBA PNG, atomically. The GPU must have finished the copy.
void writeScreenshot(const core::Device& device, const ScreenshotBuffer& source,
                     const std::filesystem::path& path);

void destroyScreenshotBuffer(const core::Device& device, ScreenshotBuffer& buffer);

} // namespace charcoal::viewer
