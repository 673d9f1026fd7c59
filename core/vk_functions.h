// Vulkan entry points, loaded per instance and per device from the caller's vkGet*ProcAddr.
//
// The library is compiled with VK_NO_PROTOTYPES: it never calls the loader's global symbols, so an engine
// that loads Vulkan its own way (volk, a custom loader, a layer) hands us its proc-addr functions and every
// call goes to exactly the device it gave us. Several contexts on several devices coexist without globals.
#pragma once

#include <vulkan/vulkan.h>

namespace charcoal::core {

#define CHARCOAL_INSTANCE_FUNCTIONS(X)                                                                       \
    X(vkDestroyInstance)                                                                                     \
    X(vkEnumeratePhysicalDevices)                                                                            \
    X(vkGetPhysicalDeviceProperties)                                                                         \
    X(vkGetPhysicalDeviceProperties2)                                                                        \
    X(vkGetPhysicalDeviceFeatures2)                                                                          \
    X(vkGetPhysicalDeviceMemoryProperties)                                                                   \
    X(vkGetPhysicalDeviceQueueFamilyProperties)                                                              \
    X(vkGetPhysicalDeviceFormatProperties)                                                                   \
    X(vkEnumerateDeviceExtensionProperties)                                                                  \
    X(vkCreateDevice)                                                                                        \
    X(vkGetDeviceProcAddr)

// Optional instance-level functions: null when the extension is not enabled.
#define CHARCOAL_OPTIONAL_INSTANCE_FUNCTIONS(X)                                                              \
    X(vkCreateDebugUtilsMessengerEXT)                                                                        \
    X(vkDestroyDebugUtilsMessengerEXT)                                                                       \
    X(vkDestroySurfaceKHR)                                                                                   \
    X(vkGetPhysicalDeviceSurfaceSupportKHR)                                                                  \
    X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR)                                                             \
    X(vkGetPhysicalDeviceSurfaceFormatsKHR)                                                                  \
    X(vkGetPhysicalDeviceSurfacePresentModesKHR)

// What the charcoal pass calls on a borrowed device: required.
#define CHARCOAL_DEVICE_FUNCTIONS(X)                                                                         \
    X(vkAllocateMemory)                                                                                      \
    X(vkFreeMemory)                                                                                          \
    X(vkMapMemory)                                                                                           \
    X(vkUnmapMemory)                                                                                         \
    X(vkFlushMappedMemoryRanges)                                                                             \
    X(vkInvalidateMappedMemoryRanges)                                                                        \
    X(vkCreateBuffer)                                                                                        \
    X(vkDestroyBuffer)                                                                                       \
    X(vkGetBufferMemoryRequirements)                                                                         \
    X(vkBindBufferMemory)                                                                                    \
    X(vkCreateImage)                                                                                         \
    X(vkDestroyImage)                                                                                        \
    X(vkGetImageMemoryRequirements)                                                                          \
    X(vkBindImageMemory)                                                                                     \
    X(vkCreateImageView)                                                                                     \
    X(vkDestroyImageView)                                                                                    \
    X(vkCreateSampler)                                                                                       \
    X(vkDestroySampler)                                                                                      \
    X(vkCreateShaderModule)                                                                                  \
    X(vkDestroyShaderModule)                                                                                 \
    X(vkCreateDescriptorSetLayout)                                                                           \
    X(vkDestroyDescriptorSetLayout)                                                                          \
    X(vkCreateDescriptorPool)                                                                                \
    X(vkDestroyDescriptorPool)                                                                               \
    X(vkAllocateDescriptorSets)                                                                              \
    X(vkUpdateDescriptorSets)                                                                                \
    X(vkCreatePipelineLayout)                                                                                \
    X(vkDestroyPipelineLayout)                                                                               \
    X(vkCreateGraphicsPipelines)                                                                             \
    X(vkDestroyPipeline)                                                                                     \
    X(vkCmdPipelineBarrier2)                                                                                 \
    X(vkCmdBeginRendering)                                                                                   \
    X(vkCmdEndRendering)                                                                                     \
    X(vkCmdBindPipeline)                                                                                     \
    X(vkCmdBindDescriptorSets)                                                                               \
    X(vkCmdPushConstants)                                                                                    \
    X(vkCmdSetViewport)                                                                                      \
    X(vkCmdSetScissor)                                                                                       \
    X(vkCmdDraw)                                                                                             \
    X(vkCmdCopyBufferToImage)                                                                                \
    X(vkCmdResetQueryPool)                                                                                   \
    X(vkCmdWriteTimestamp2)

// What only a device's owner calls (the headless device, the G-buffer raster pass, benchmarks, tests):
// loaded when the loader has them, required by createHeadlessDevice, never by the pass, so an engine's
// dispatch need not provide them.
#define CHARCOAL_OWNER_DEVICE_FUNCTIONS(X)                                                                   \
    X(vkDestroyDevice)                                                                                       \
    X(vkGetDeviceQueue)                                                                                      \
    X(vkDeviceWaitIdle)                                                                                      \
    X(vkQueueSubmit2)                                                                                        \
    X(vkQueueWaitIdle)                                                                                       \
    X(vkCreateFence)                                                                                         \
    X(vkDestroyFence)                                                                                        \
    X(vkWaitForFences)                                                                                       \
    X(vkResetFences)                                                                                         \
    X(vkCreateSemaphore)                                                                                     \
    X(vkDestroySemaphore)                                                                                    \
    X(vkCreateCommandPool)                                                                                   \
    X(vkDestroyCommandPool)                                                                                  \
    X(vkResetCommandPool)                                                                                    \
    X(vkAllocateCommandBuffers)                                                                              \
    X(vkFreeCommandBuffers)                                                                                  \
    X(vkBeginCommandBuffer)                                                                                  \
    X(vkEndCommandBuffer)                                                                                    \
    X(vkCreateQueryPool)                                                                                     \
    X(vkDestroyQueryPool)                                                                                    \
    X(vkGetQueryPoolResults)                                                                                 \
    X(vkCmdBindVertexBuffers)                                                                                \
    X(vkCmdBindIndexBuffer)                                                                                  \
    X(vkCmdDrawIndexed)                                                                                      \
    X(vkCmdCopyBuffer)                                                                                       \
    X(vkCmdCopyImageToBuffer)                                                                                \
    X(vkCreatePipelineCache)                                                                                 \
    X(vkDestroyPipelineCache)                                                                                \
    X(vkGetPipelineCacheData)

// Optional device-level functions: null unless the caller enabled the extension (VK_KHR_swapchain: the
// viewer's windowed device, offline/device/window_device.h).
#define CHARCOAL_OPTIONAL_DEVICE_FUNCTIONS(X)                                                                \
    X(vkCmdPushDescriptorSetKHR)                                                                             \
    X(vkCmdBeginDebugUtilsLabelEXT)                                                                          \
    X(vkCmdEndDebugUtilsLabelEXT)                                                                            \
    X(vkCreateSwapchainKHR)                                                                                  \
    X(vkDestroySwapchainKHR)                                                                                 \
    X(vkGetSwapchainImagesKHR)                                                                               \
    X(vkAcquireNextImageKHR)                                                                                 \
    X(vkQueuePresentKHR)

#define CHARCOAL_DECLARE_PFN(name) PFN_##name name = nullptr;

struct InstanceFunctions {
    CHARCOAL_INSTANCE_FUNCTIONS(CHARCOAL_DECLARE_PFN)
    CHARCOAL_OPTIONAL_INSTANCE_FUNCTIONS(CHARCOAL_DECLARE_PFN)
};

struct DeviceFunctions {
    CHARCOAL_DEVICE_FUNCTIONS(CHARCOAL_DECLARE_PFN)
    CHARCOAL_OWNER_DEVICE_FUNCTIONS(CHARCOAL_DECLARE_PFN)
    CHARCOAL_OPTIONAL_DEVICE_FUNCTIONS(CHARCOAL_DECLARE_PFN)
};

// Throws charcoal::Error naming the first entry point the loader does not provide.
InstanceFunctions loadInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance);
DeviceFunctions loadDeviceFunctions(PFN_vkGetDeviceProcAddr getDeviceProcAddr, VkDevice device);
// Throws charcoal::Error naming the first CHARCOAL_OWNER_DEVICE_FUNCTIONS entry that is null.
void requireOwnerDeviceFunctions(const DeviceFunctions& functions);

} // namespace charcoal::core
