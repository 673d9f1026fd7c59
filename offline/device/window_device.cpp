#include "offline/device/window_device.h"

namespace charcoal::offline {

namespace {

// The first graphics family that can also present: one queue then does both, so swapchain images never
// change queue family ownership.
std::optional<uint32_t> presentingGraphicsFamily(const core::InstanceFunctions& vki, VkPhysicalDevice gpu,
                                                 VkSurfaceKHR surface) {
    uint32_t count = 0;
    vki.vkGetPhysicalDeviceQueueFamilyProperties(gpu, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vki.vkGetPhysicalDeviceQueueFamilyProperties(gpu, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        VkBool32 presents = VK_FALSE;
        if (vki.vkGetPhysicalDeviceSurfaceSupportKHR(gpu, i, surface, &presents) != VK_SUCCESS) continue;
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && presents) return i;
    }
    return std::nullopt;
}

} // namespace

WindowDevice createWindowDevice(const HeadlessDeviceOptions& options,
                                std::span<const char* const> instanceExtensions,
                                const std::function<VkSurfaceKHR(VkInstance)>& createSurface) {
    WindowDevice wd;
    try {
        createHeadlessInstance(wd.base, options, instanceExtensions);
        core::InstanceFunctions vki =
            core::loadInstanceFunctions(wd.base.getInstanceProcAddr, wd.base.instance);
        if (!vki.vkGetPhysicalDeviceSurfaceSupportKHR || !vki.vkDestroySurfaceKHR)
            throw NoVulkanDevice(
                "the Vulkan loader provides no VK_KHR_surface functions: a window cannot be shown");
        wd.surface = createSurface(wd.base.instance);
        DeviceRequirements needs;
        needs.extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
        needs.queueFamily = [surface = wd.surface](const core::InstanceFunctions& fns, VkPhysicalDevice gpu) {
            return presentingGraphicsFamily(fns, gpu, surface);
        };
        needs.queueProblem = "has no graphics queue that can present to the window";
        createHeadlessLogicalDevice(wd.base, options, needs);
    } catch (...) {
        destroyWindowDevice(wd);
        throw;
    }
    return wd;
}

void destroyWindowDevice(WindowDevice& wd) {
    if (wd.surface) {
        // The device tables may not exist yet (a throw before the device): load the one function needed.
        auto destroySurface = reinterpret_cast<PFN_vkDestroySurfaceKHR>(
            wd.base.getInstanceProcAddr(wd.base.instance, "vkDestroySurfaceKHR"));
        if (destroySurface) destroySurface(wd.base.instance, wd.surface, nullptr);
        wd.surface = VK_NULL_HANDLE;
    }
    destroyHeadlessDevice(wd.base);
}

} // namespace charcoal::offline
