// A borrowed Vulkan device: the handles a caller owns plus the entry points loaded for them.
//
// Everything in the library takes a `const Device&`; nothing in it creates or destroys the instance or the
// device. Copying a Device copies handles, never ownership.
#pragma once

#include "charcoal/memory.h"
#include "core/memory_ledger.h"

#include "core/vk_functions.h"

#include <cstdint>

namespace charcoal::core {

struct Device {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    const VkAllocationCallbacks* allocator = nullptr;
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;
    InstanceFunctions vki;
    DeviceFunctions vk;
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    VkPhysicalDeviceLimits limits{};
    // Where the memory allocated through this Device is counted (core/memory_ledger.h); null: nowhere.
    MemoryLedger* ledger = nullptr;
    // The engine's allocator (ContextCreateInfo::memoryAllocator), asked for every block of device memory
    // instead of vkAllocateMemory (core/resources.cpp); null: the Device allocates its own.
    MemoryAllocator* memoryAllocator = nullptr;
};

// Loads the entry points and queries the properties the library needs. Throws charcoal::Error when a
// required entry point is missing or the device is older than Vulkan 1.3.
Device makeDevice(VkInstance instance, VkPhysicalDevice physicalDevice, VkDevice device, uint32_t queueFamily,
                  PFN_vkGetInstanceProcAddr getInstanceProcAddr, PFN_vkGetDeviceProcAddr getDeviceProcAddr,
                  const VkAllocationCallbacks* allocator = nullptr,
                  VkPipelineCache pipelineCache = VK_NULL_HANDLE);

} // namespace charcoal::core
