// A Vulkan device that presents to a window, for the interactive viewer (tools/viewer).
//
// It is the headless device (offline/device/headless_device.h: same loader, validation, device choice and
// CHARCOAL_DEVICE) with three additions: the window system's instance extensions, a surface created between
// the instance and the device, and a device with VK_KHR_swapchain whose queue is a graphics queue that can
// present to that surface. Window-system agnostic: the caller passes the extensions its toolkit needs and
// creates the surface (glfwCreateWindowSurface). Not part of the installed library: engines own their device.
#pragma once

#include "offline/device/headless_device.h"

#include <functional>
#include <span>

namespace charcoal::offline {

struct WindowDevice {
    HeadlessDevice base; // instance, validation log, device, its graphics-and-present queue, command pool
    VkSurfaceKHR surface = VK_NULL_HANDLE;
};

// Throws NoVulkanDevice when no device can present to the surface (with each device's reason), Error for a
// bad --device index or a failed Vulkan call. `createSurface` must return a surface of `instance` or throw.
WindowDevice createWindowDevice(const HeadlessDeviceOptions& options,
                                std::span<const char* const> instanceExtensions,
                                const std::function<VkSurfaceKHR(VkInstance)>& createSurface);
// The caller destroys its swapchain first; the GPU must be idle.
void destroyWindowDevice(WindowDevice& device);

} // namespace charcoal::offline
