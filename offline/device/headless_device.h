// A Vulkan device the library owns, for the command line and the tests. Engines never use this: they hand
// the pass their own device (include/charcoal/charcoal.h).
#pragma once

#include "charcoal/charcoal.h"
#include "charcoal/error.h"
#include "core/device.h"
#include "offline/device/validation_log.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace charcoal::offline {

// Thrown when there is no Vulkan driver or no device fit for charcoal; tools map it to exit code 2.
class NoVulkanDevice : public Error {
public:
    using Error::Error;
};

struct PhysicalDeviceInfo {
    // Position in vkEnumeratePhysicalDevices order: what --device and CHARCOAL_DEVICE take.
    uint32_t index = 0;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
    std::string driverName;        // e.g. "llvmpipe"
    std::string driverInfo;        // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    std::string unsuitableBecause; // empty when charcoal can use it
};

const char* deviceTypeName(VkPhysicalDeviceType type);

struct HeadlessDeviceOptions {
    // Khronos validation with synchronization validation; every warning and error goes to the log (and to
    // stderr when echoValidation is set).
    bool validation = false;
    bool echoValidation = true;
    // Index into the enumeration order. Unset: $CHARCOAL_DEVICE if set, else the first discrete GPU, then
    // integrated, virtual, CPU.
    std::optional<uint32_t> deviceIndex;
    // Keep a VkPipelineCache on disk between runs (offline/device/pipeline_cache_file.h): read when the
    // device is created, written back when it is destroyed.
    bool persistentPipelineCache = false;
};

struct HeadlessDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    core::Device device; // device.device is owned here
    PhysicalDeviceInfo info;
    bool pushDescriptors = false;
    // Non-null when validation is on; a stable address for the callback.
    std::unique_ptr<ValidationLog> validationLog;
    std::unique_ptr<std::pair<ValidationLog*, bool>> validationSink; // the callback's user data: log, echo
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    // With HeadlessDeviceOptions::persistentPipelineCache: where device.pipelineCache is saved, and what was
    // read from there (its size and pipelineCacheDigest), so an unchanged cache is not written back.
    std::optional<std::filesystem::path> pipelineCacheFile;
    size_t pipelineCacheReadBytes = 0;
    uint64_t pipelineCacheReadDigest = 0;
};

// Opens the Vulkan loader (libvulkan.so.1) and returns its vkGetInstanceProcAddr, the one every device here
// uses. Throws NoVulkanDevice (what to install) without a loader. Repeated calls return the same function.
PFN_vkGetInstanceProcAddr loadVulkanLoader();

// Lists every physical device with whether charcoal can use it. Throws NoVulkanDevice without a
// loader/driver.
std::vector<PhysicalDeviceInfo> listPhysicalDevices();

// The device used when none is requested: the first discrete GPU, then integrated, virtual, CPU; empty
// when none can run charcoal.
std::optional<uint32_t> preferredDevice(const std::vector<PhysicalDeviceInfo>& devices);

// Throws NoVulkanDevice (what to install) or Error (a bad --device index or CHARCOAL_DEVICE value).
HeadlessDevice createHeadlessDevice(const HeadlessDeviceOptions& options);
void destroyHeadlessDevice(HeadlessDevice& device);

// What a caller needs of the device beyond what charcoal needs (offline/device/window_device.h: a swapchain and a
// queue that presents). A device that lacks it is unsuitable for this run, with the reason in the error.
struct DeviceRequirements {
    std::vector<const char*> extensions; // required and enabled
    // The queue family to use on a device, or nullopt when none fits (the device is then unsuitable because
    // of `queueProblem`). Unset: the first graphics family.
    std::function<std::optional<uint32_t>(const core::InstanceFunctions&, VkPhysicalDevice)> queueFamily;
    std::string queueProblem;
};

// The two steps of createHeadlessDevice, for callers that need the instance before the device is chosen
// (a window surface is created in between). On a throw, `device` holds what was created so far:
// destroyHeadlessDevice releases it. The instance step adds `instanceExtensions` to the ones validation uses.
void createHeadlessInstance(HeadlessDevice& device, const HeadlessDeviceOptions& options,
                            std::span<const char* const> instanceExtensions = {});
void createHeadlessLogicalDevice(HeadlessDevice& device, const HeadlessDeviceOptions& options,
                                 const DeviceRequirements& requirements = {});

// Records into a fresh primary command buffer, submits it to the queue and waits for it to finish.
void submitAndWait(HeadlessDevice& device, const std::function<void(VkCommandBuffer)>& record);

// A ContextCreateInfo that borrows this device's instance, physical device, device, queue family and
// vkGetInstanceProcAddr, as an engine would hand over its own; the caller sets the rest (extent, format,
// frames in flight, and pushDescriptors from `device.pushDescriptors` if it wants them).
ContextCreateInfo borrowedContextInfo(const HeadlessDevice& device);

} // namespace charcoal::offline
