#include "core/device.h"

#include "charcoal/error.h"

#include <string>

namespace charcoal::core {

Device makeDevice(VkInstance instance, VkPhysicalDevice physicalDevice, VkDevice device, uint32_t queueFamily,
                  PFN_vkGetInstanceProcAddr getInstanceProcAddr, PFN_vkGetDeviceProcAddr getDeviceProcAddr,
                  const VkAllocationCallbacks* allocator, VkPipelineCache pipelineCache) {
    if (!instance || !physicalDevice || !device)
        throw Error("a Vulkan instance, physical device and device are all required");
    Device d;
    d.instance = instance;
    d.physicalDevice = physicalDevice;
    d.device = device;
    d.queueFamily = queueFamily;
    d.allocator = allocator;
    d.pipelineCache = pipelineCache;
    d.vki = loadInstanceFunctions(getInstanceProcAddr, instance);

    // The device's version first: on an older device the 1.3 entry points below are missing, and that
    // message would hide the real reason.
    VkPhysicalDeviceProperties properties;
    d.vki.vkGetPhysicalDeviceProperties(physicalDevice, &properties);
    if (properties.apiVersion < VK_API_VERSION_1_3)
        throw Error(std::string("device '") + properties.deviceName + "' supports Vulkan " +
                    std::to_string(VK_API_VERSION_MAJOR(properties.apiVersion)) + "." +
                    std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + "; charcoal needs 1.3");
    if (!getDeviceProcAddr) getDeviceProcAddr = d.vki.vkGetDeviceProcAddr;
    d.vk = loadDeviceFunctions(getDeviceProcAddr, device);
    d.limits = properties.limits;
    d.vki.vkGetPhysicalDeviceMemoryProperties(physicalDevice, &d.memoryProperties);
    return d;
}

} // namespace charcoal::core
