// tools/viewer/swapchain.h — the window's swapchain: images the charcoal pass renders into directly.
//
// The format is chosen once (chooseSurfaceFormat) because the charcoal::Context is created for it; resizes
// recreate the swapchain in the same format. FIFO presentation: every device has it and it paces the loop
// to the display.
#pragma once

#include "core/device.h"

#include <vector>

namespace charcoal::viewer {

struct Swapchain {
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{0, 0};
    VkImageUsageFlags usage = 0;
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    // One per image, signalled by the frame that renders it and waited for by its presentation: an image
    // is acquired again only once its presentation is done with the semaphore, so reuse is safe.
    std::vector<VkSemaphore> rendered;
};

// B8G8R8A8_SRGB first, then the other 8-bit formats the pass can write, all in the sRGB colour space.
// Throws Error listing what the surface offers when none fits.
VkSurfaceFormatKHR chooseSurfaceFormat(const core::Device& device, VkSurfaceKHR surface);

// Throws Error naming `neededFor` and `usageName` when the surface cannot give its images `usage`.
void checkSurfaceUsage(const core::Device& device, VkSurfaceKHR surface, VkImageUsageFlags usage,
                       const char* usageName, const char* neededFor);

// A swapchain of the surface's current size (or `framebuffer` where the surface lets the swapchain decide).
// `old` (may be null) is handed over for recreation; the caller destroys it afterwards.
Swapchain createSwapchain(const core::Device& device, VkSurfaceKHR surface, VkSurfaceFormatKHR format,
                          VkImageUsageFlags usage, VkExtent2D framebuffer, VkSwapchainKHR old);
// The GPU must be done with the images.
void destroySwapchain(const core::Device& device, Swapchain& swapchain);

} // namespace charcoal::viewer
