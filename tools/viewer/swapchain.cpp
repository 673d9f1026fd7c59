#include "swapchain.h"

#include "charcoal/error.h"
#include "core/resources.h"
#include "core/vk_check.h"

#include <algorithm>
#include <string>

namespace charcoal::viewer {

namespace {

VkSurfaceCapabilitiesKHR capabilities(const core::Device& device, VkSurfaceKHR surface) {
    VkSurfaceCapabilitiesKHR caps;
    CHARCOAL_VK_CHECK(
        device.vki.vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physicalDevice, surface, &caps));
    return caps;
}

VkCompositeAlphaFlagBitsKHR compositeAlpha(VkCompositeAlphaFlagsKHR supported) {
    if (supported & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR) return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    return VkCompositeAlphaFlagBitsKHR(supported & (~supported + 1)); // the lowest supported bit
}

} // namespace

VkSurfaceFormatKHR chooseSurfaceFormat(const core::Device& device, VkSurfaceKHR surface) {
    uint32_t count = 0;
    CHARCOAL_VK_CHECK(
        device.vki.vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    CHARCOAL_VK_CHECK(device.vki.vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice, surface, &count,
                                                                      formats.data()));
    // sRGB formats first: the pass writes linear values and the hardware encodes them for the display.
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_UNORM,
                            VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& format : formats)
            if (format.format == wanted && format.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
                return format;
    std::string offered;
    for (const VkSurfaceFormatKHR& format : formats)
        offered += (offered.empty() ? "" : ", ") + std::to_string(int(format.format));
    throw Error("the window's surface offers none of the 8-bit sRGB-space formats the viewer renders to "
                "(B8G8R8A8/R8G8B8A8, SRGB or UNORM); it offers VkFormat " +
                offered);
}

void checkSurfaceUsage(const core::Device& device, VkSurfaceKHR surface, VkImageUsageFlags usage,
                       const char* usageName, const char* neededFor) {
    if ((capabilities(device, surface).supportedUsageFlags & usage) != usage)
        throw Error(std::string(neededFor) + " needs swapchain images with " + usageName +
                    " usage, which this window system's surface does not offer");
}

Swapchain createSwapchain(const core::Device& device, VkSurfaceKHR surface, VkSurfaceFormatKHR format,
                          VkImageUsageFlags usage, VkExtent2D framebuffer, VkSwapchainKHR old) {
    VkSurfaceCapabilitiesKHR caps = capabilities(device, surface);
    Swapchain s;
    s.format = format.format;
    s.usage = usage;
    // 0xFFFFFFFF means the swapchain decides (Wayland); otherwise the window's size is the law.
    s.extent =
        caps.currentExtent.width != UINT32_MAX
            ? caps.currentExtent
            : VkExtent2D{
                  std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                  std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    if (s.extent.width == 0 || s.extent.height == 0) return s; // minimised between the size query and now

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    // One more than the minimum, so acquiring never waits for the display to release the only spare image.
    info.minImageCount =
        caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount) : caps.minImageCount + 1;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = s.extent;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE; // one queue renders and presents
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = compositeAlpha(caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    CHARCOAL_VK_CHECK(device.vk.vkCreateSwapchainKHR(device.device, &info, device.allocator, &s.swapchain));
    try {
        uint32_t count = 0;
        CHARCOAL_VK_CHECK(device.vk.vkGetSwapchainImagesKHR(device.device, s.swapchain, &count, nullptr));
        s.images.resize(count);
        CHARCOAL_VK_CHECK(
            device.vk.vkGetSwapchainImagesKHR(device.device, s.swapchain, &count, s.images.data()));
        VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        for (VkImage image : s.images) {
            s.views.push_back(core::createImageView(device, image, s.format, VK_IMAGE_ASPECT_COLOR_BIT));
            CHARCOAL_VK_CHECK(device.vk.vkCreateSemaphore(device.device, &semaphoreInfo, device.allocator,
                                                          &s.rendered.emplace_back()));
        }
    } catch (...) {
        destroySwapchain(device, s);
        throw;
    }
    return s;
}

void destroySwapchain(const core::Device& device, Swapchain& s) {
    for (VkSemaphore semaphore : s.rendered)
        if (semaphore) device.vk.vkDestroySemaphore(device.device, semaphore, device.allocator);
    for (VkImageView view : s.views)
        device.vk.vkDestroyImageView(device.device, view, device.allocator);
    if (s.swapchain) device.vk.vkDestroySwapchainKHR(device.device, s.swapchain, device.allocator);
    s = {};
}

} // namespace charcoal::viewer
