#include "offline/device/headless_device.h"

#include "offline/device/pipeline_cache_file.h"

#include "core/vk_check.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <span>

namespace charcoal::offline {

namespace {

constexpr const char* kInstallHint =
    "no Vulkan driver found: install a Vulkan loader and driver (Debian: apt-get install libvulkan1 "
    "mesa-vulkan-drivers), or check VK_ICD_FILENAMES";
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

template <typename Pfn> Pfn globalFunction(PFN_vkGetInstanceProcAddr get, const char* name) {
    auto fn = reinterpret_cast<Pfn>(get(VK_NULL_HANDLE, name));
    if (!fn) throw NoVulkanDevice(std::string(kInstallHint) + " (the loader lacks " + name + ")");
    return fn;
}

bool hasLayer(PFN_vkGetInstanceProcAddr get, const char* layer) {
    auto enumerate =
        globalFunction<PFN_vkEnumerateInstanceLayerProperties>(get, "vkEnumerateInstanceLayerProperties");
    uint32_t count = 0;
    enumerate(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    enumerate(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& p) { return std::strcmp(p.layerName, layer) == 0; });
}

bool hasInstanceExtension(PFN_vkGetInstanceProcAddr get, const char* layer, const char* extension) {
    auto enumerate = globalFunction<PFN_vkEnumerateInstanceExtensionProperties>(
        get, "vkEnumerateInstanceExtensionProperties");
    uint32_t count = 0;
    enumerate(layer, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    enumerate(layer, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& p) {
        return std::strcmp(p.extensionName, extension) == 0;
    });
}

bool hasDeviceExtension(const core::InstanceFunctions& vki, VkPhysicalDevice gpu, const char* extension) {
    uint32_t count = 0;
    vki.vkEnumerateDeviceExtensionProperties(gpu, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vki.vkEnumerateDeviceExtensionProperties(gpu, nullptr, &count, extensions.data());
    return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& p) {
        return std::strcmp(p.extensionName, extension) == 0;
    });
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 3;
    default:
        return 4;
    }
}

std::optional<uint32_t> graphicsQueueFamily(const core::InstanceFunctions& vki, VkPhysicalDevice gpu) {
    uint32_t count = 0;
    vki.vkGetPhysicalDeviceQueueFamilyProperties(gpu, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vki.vkGetPhysicalDeviceQueueFamilyProperties(gpu, &count, families.data());
    for (uint32_t i = 0; i < count; ++i)
        if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) return i;
    return std::nullopt;
}

PhysicalDeviceInfo describe(const core::InstanceFunctions& vki, VkPhysicalDevice gpu, uint32_t index) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &driver;
    vki.vkGetPhysicalDeviceProperties2(gpu, &properties);

    PhysicalDeviceInfo info;
    info.index = index;
    info.name = properties.properties.deviceName;
    info.type = properties.properties.deviceType;
    info.apiVersion = properties.properties.apiVersion;
    info.driverName = driver.driverName;
    info.driverInfo = driver.driverInfo;

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &features13;
    if (info.apiVersion >= VK_API_VERSION_1_3) vki.vkGetPhysicalDeviceFeatures2(gpu, &features);

    if (info.apiVersion < VK_API_VERSION_1_3)
        info.unsuitableBecause = "supports Vulkan " + std::to_string(VK_API_VERSION_MAJOR(info.apiVersion)) +
                                 "." + std::to_string(VK_API_VERSION_MINOR(info.apiVersion)) +
                                 ", charcoal needs 1.3";
    else if (!features13.dynamicRendering || !features13.synchronization2)
        info.unsuitableBecause = "lacks dynamicRendering or synchronization2";
    else if (!graphicsQueueFamily(vki, gpu))
        info.unsuitableBecause = "has no graphics queue";
    return info;
}

struct Enumerated {
    std::vector<VkPhysicalDevice> handles;
    std::vector<PhysicalDeviceInfo> infos;
};

Enumerated enumerate(const core::InstanceFunctions& vki, VkInstance instance) {
    Enumerated result;
    uint32_t count = 0;
    CHARCOAL_VK_CHECK(vki.vkEnumeratePhysicalDevices(instance, &count, nullptr));
    result.handles.resize(count);
    CHARCOAL_VK_CHECK(vki.vkEnumeratePhysicalDevices(instance, &count, result.handles.data()));
    for (uint32_t i = 0; i < count; ++i)
        result.infos.push_back(describe(vki, result.handles[i], i));
    return result;
}

std::optional<uint32_t> deviceIndexFromEnvironment() {
    const char* value = std::getenv("CHARCOAL_DEVICE");
    if (!value || !*value) return std::nullopt;
    char* end = nullptr;
    unsigned long index = std::strtoul(value, &end, 10);
    if (*end != '\0' || index > 1024)
        throw Error(std::string("CHARCOAL_DEVICE='") + value +
                    "' is not a device index (see 'charcoal devices')");
    return uint32_t(index);
}

uint32_t chooseDevice(const std::vector<PhysicalDeviceInfo>& infos, std::optional<uint32_t> requested,
                      const char* requestedBy) {
    if (infos.empty()) throw NoVulkanDevice(kInstallHint);
    if (requested) {
        if (*requested >= infos.size())
            throw Error(std::string(requestedBy) + " " + std::to_string(*requested) +
                        " does not exist: there are " + std::to_string(infos.size()) +
                        " Vulkan devices (see 'charcoal devices')");
        const PhysicalDeviceInfo& info = infos[*requested];
        if (!info.unsuitableBecause.empty())
            throw Error(std::string(requestedBy) + " " + std::to_string(*requested) + " ('" + info.name +
                        "') cannot run charcoal: it " + info.unsuitableBecause);
        return *requested;
    }
    std::optional<uint32_t> best = preferredDevice(infos);
    if (!best) {
        std::string reasons;
        for (const PhysicalDeviceInfo& info : infos)
            reasons += "; '" + info.name + "' " + info.unsuitableBecause;
        throw NoVulkanDevice("no Vulkan device can run charcoal" + reasons +
                             " (Debian: apt-get install mesa-vulkan-drivers for a 1.3 software device)");
    }
    return *best;
}

VkInstance createInstance(PFN_vkGetInstanceProcAddr get, bool validation, bool* debugUtils,
                          std::span<const char* const> extraExtensions = {}) {
    auto createInstanceFn = globalFunction<PFN_vkCreateInstance>(get, "vkCreateInstance");
    std::vector<const char*> layers;
    std::vector<const char*> extensions(extraExtensions.begin(), extraExtensions.end());
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    *debugUtils = false;
    const void* next = nullptr;
    if (validation) {
        if (!hasLayer(get, kValidationLayer))
            throw Error("validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                        "(Debian: apt-get install vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        if (hasInstanceExtension(get, nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
            hasInstanceExtension(get, kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME)) {
            extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
            *debugUtils = true;
        }
        if (hasInstanceExtension(get, kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
            extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
            features.enabledValidationFeatureCount = 1;
            features.pEnabledValidationFeatures = enables;
            next = &features;
        }
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "charcoal";
    app.pEngineName = "charcoal";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = next;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    VkResult result = createInstanceFn(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
        throw NoVulkanDevice(kInstallHint);
    CHARCOAL_VK_CHECK(result);
    return instance;
}

} // namespace

// The loader is opened at run time so that a machine without it gets our message instead of the dynamic
// linker's. The handle is intentionally never closed: drivers keep function pointers into it.
PFN_vkGetInstanceProcAddr loadVulkanLoader() {
    void* library = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!library) library = dlopen("libvulkan.so", RTLD_NOW | RTLD_LOCAL);
    if (!library) throw NoVulkanDevice(kInstallHint);
    auto getInstanceProcAddr =
        reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(library, "vkGetInstanceProcAddr"));
    if (!getInstanceProcAddr) throw NoVulkanDevice(kInstallHint);
    return getInstanceProcAddr;
}

std::optional<uint32_t> preferredDevice(const std::vector<PhysicalDeviceInfo>& devices) {
    std::optional<uint32_t> best;
    for (const PhysicalDeviceInfo& info : devices) {
        if (!info.unsuitableBecause.empty()) continue;
        if (!best || typeRank(info.type) < typeRank(devices[*best].type)) best = info.index;
    }
    return best;
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return "CPU";
    default:
        return "other";
    }
}

std::vector<PhysicalDeviceInfo> listPhysicalDevices() {
    PFN_vkGetInstanceProcAddr get = loadVulkanLoader();
    bool debugUtils = false;
    VkInstance instance = createInstance(get, false, &debugUtils);
    core::InstanceFunctions vki = core::loadInstanceFunctions(get, instance);
    std::vector<PhysicalDeviceInfo> infos;
    try {
        infos = enumerate(vki, instance).infos;
    } catch (...) {
        vki.vkDestroyInstance(instance, nullptr);
        throw;
    }
    vki.vkDestroyInstance(instance, nullptr);
    return infos;
}

void createHeadlessInstance(HeadlessDevice& hd, const HeadlessDeviceOptions& options,
                            std::span<const char* const> extraExtensions) {
    hd.getInstanceProcAddr = loadVulkanLoader();
    bool debugUtils = false;
    hd.instance = createInstance(hd.getInstanceProcAddr, options.validation, &debugUtils, extraExtensions);
    core::InstanceFunctions vki = core::loadInstanceFunctions(hd.getInstanceProcAddr, hd.instance);
    if (options.validation && debugUtils && vki.vkCreateDebugUtilsMessengerEXT) {
        hd.validationLog = std::make_unique<ValidationLog>();
        VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        info.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        info.pfnUserCallback = logValidationMessage;
        hd.validationSink =
            std::make_unique<std::pair<ValidationLog*, bool>>(hd.validationLog.get(), options.echoValidation);
        info.pUserData = hd.validationSink.get();
        CHARCOAL_VK_CHECK(vki.vkCreateDebugUtilsMessengerEXT(hd.instance, &info, nullptr, &hd.messenger));
    }
}

void createHeadlessLogicalDevice(HeadlessDevice& hd, const HeadlessDeviceOptions& options,
                                 const DeviceRequirements& requirements) {
    core::InstanceFunctions vki = core::loadInstanceFunctions(hd.getInstanceProcAddr, hd.instance);
    Enumerated devices = enumerate(vki, hd.instance);
    // Devices charcoal could use but that miss what the caller needs are unsuitable for this run, with the
    // reason chooseDevice reports for an explicit --device.
    std::vector<std::optional<uint32_t>> families(devices.handles.size());
    for (size_t i = 0; i < devices.handles.size(); ++i) {
        PhysicalDeviceInfo& info = devices.infos[i];
        if (!info.unsuitableBecause.empty()) continue;
        for (const char* extension : requirements.extensions)
            if (info.unsuitableBecause.empty() && !hasDeviceExtension(vki, devices.handles[i], extension))
                info.unsuitableBecause = std::string("lacks ") + extension;
        if (!info.unsuitableBecause.empty()) continue;
        families[i] = requirements.queueFamily ? requirements.queueFamily(vki, devices.handles[i])
                                               : graphicsQueueFamily(vki, devices.handles[i]);
        if (!families[i])
            info.unsuitableBecause = requirements.queueProblem.empty() ? "has no suitable queue family"
                                                                       : requirements.queueProblem;
    }
    std::optional<uint32_t> requested = options.deviceIndex;
    const char* requestedBy = "--device";
    if (!requested) {
        requested = deviceIndexFromEnvironment();
        requestedBy = "CHARCOAL_DEVICE";
    }
    uint32_t chosen = chooseDevice(devices.infos, requested, requestedBy);
    VkPhysicalDevice gpu = devices.handles[chosen];
    hd.info = devices.infos[chosen];
    uint32_t family = *families[chosen];

    std::vector<const char*> extensions(requirements.extensions.begin(), requirements.extensions.end());
    hd.pushDescriptors = hasDeviceExtension(vki, gpu, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
    if (hd.pushDescriptors) extensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);

    VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // Every Vulkan 1.3 device has it, as an engine's usually enables it: compute shaders compiled for
    // Vulkan 1.3 declare their workgroup size with LocalSizeId, which needs it (the engine tests' compute
    // G-buffer, tests/shaders/gradient_gbuffer.comp).
    features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &features13;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = family;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = &features;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.enabledExtensionCount = uint32_t(extensions.size());
    deviceInfo.ppEnabledExtensionNames = extensions.data();
    VkDevice device = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(vki.vkCreateDevice(gpu, &deviceInfo, nullptr, &device));
    try {
        hd.device = core::makeDevice(hd.instance, gpu, device, family, hd.getInstanceProcAddr,
                                     vki.vkGetDeviceProcAddr);
        core::requireOwnerDeviceFunctions(hd.device.vk); // we own this device: we submit, wait and destroy
    } catch (...) {
        auto destroy =
            reinterpret_cast<PFN_vkDestroyDevice>(vki.vkGetDeviceProcAddr(device, "vkDestroyDevice"));
        if (destroy) destroy(device, nullptr);
        throw;
    }
    const core::DeviceFunctions& vk = hd.device.vk;
    vk.vkGetDeviceQueue(device, family, 0, &hd.queue);
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = family;
    CHARCOAL_VK_CHECK(vk.vkCreateCommandPool(device, &poolInfo, nullptr, &hd.commandPool));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    CHARCOAL_VK_CHECK(vk.vkCreateFence(device, &fenceInfo, nullptr, &hd.fence));

    VkPhysicalDeviceProperties properties;
    vki.vkGetPhysicalDeviceProperties(gpu, &properties);
    if (options.persistentPipelineCache) hd.pipelineCacheFile = pipelineCachePath(properties);
    const std::vector<char> saved =
        hd.pipelineCacheFile ? readPipelineCache(*hd.pipelineCacheFile, properties) : std::vector<char>{};
    hd.pipelineCacheReadBytes = saved.size();
    hd.pipelineCacheReadDigest = pipelineCacheDigest(saved);
    VkPipelineCacheCreateInfo cacheInfo{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    cacheInfo.initialDataSize = saved.size();
    cacheInfo.pInitialData = saved.empty() ? nullptr : saved.data();
    CHARCOAL_VK_CHECK(vk.vkCreatePipelineCache(device, &cacheInfo, nullptr, &hd.device.pipelineCache));
}

namespace {

// Best effort, like reading it: a cache that cannot be written costs the next run time, nothing else.
void savePipelineCache(const HeadlessDevice& hd) {
    const core::DeviceFunctions& vk = hd.device.vk;
    size_t size = 0;
    if (vk.vkGetPipelineCacheData(hd.device.device, hd.device.pipelineCache, &size, nullptr) != VK_SUCCESS ||
        size == 0 || size > kMaxPipelineCacheBytes)
        return;
    std::vector<char> data(size);
    if (vk.vkGetPipelineCacheData(hd.device.device, hd.device.pipelineCache, &size, data.data()) !=
        VK_SUCCESS)
        return;
    data.resize(size);
    if (size == hd.pipelineCacheReadBytes && pipelineCacheDigest(data) == hd.pipelineCacheReadDigest) return;
    writePipelineCache(*hd.pipelineCacheFile, data);
}

} // namespace

HeadlessDevice createHeadlessDevice(const HeadlessDeviceOptions& options) {
    HeadlessDevice hd;
    try {
        createHeadlessInstance(hd, options);
        createHeadlessLogicalDevice(hd, options);
    } catch (...) {
        destroyHeadlessDevice(hd);
        throw;
    }
    return hd;
}

void destroyHeadlessDevice(HeadlessDevice& hd) {
    if (hd.device.device) {
        const core::DeviceFunctions& vk = hd.device.vk;
        vk.vkDeviceWaitIdle(hd.device.device);
        if (hd.device.pipelineCache) {
            if (hd.pipelineCacheFile) savePipelineCache(hd);
            vk.vkDestroyPipelineCache(hd.device.device, hd.device.pipelineCache, nullptr);
        }
        if (hd.fence) vk.vkDestroyFence(hd.device.device, hd.fence, nullptr);
        if (hd.commandPool) vk.vkDestroyCommandPool(hd.device.device, hd.commandPool, nullptr);
        vk.vkDestroyDevice(hd.device.device, nullptr);
    }
    if (hd.instance) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            hd.getInstanceProcAddr(hd.instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (hd.messenger && destroyMessenger) destroyMessenger(hd.instance, hd.messenger, nullptr);
        auto destroyInstance =
            reinterpret_cast<PFN_vkDestroyInstance>(hd.getInstanceProcAddr(hd.instance, "vkDestroyInstance"));
        destroyInstance(hd.instance, nullptr);
    }
    std::unique_ptr<ValidationLog> keepLog = std::move(hd.validationLog);
    hd = {};
    hd.validationLog = std::move(keepLog); // tests read the verdict after teardown
}

void submitAndWait(HeadlessDevice& hd, const std::function<void(VkCommandBuffer)>& record) {
    const core::DeviceFunctions& vk = hd.device.vk;
    VkDevice device = hd.device.device;
    VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = hd.commandPool;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(vk.vkAllocateCommandBuffers(device, &allocInfo, &cmd));
    try {
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        CHARCOAL_VK_CHECK(vk.vkBeginCommandBuffer(cmd, &begin));
        record(cmd);
        CHARCOAL_VK_CHECK(vk.vkEndCommandBuffer(cmd));
        VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmdInfo.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmdInfo;
        CHARCOAL_VK_CHECK(vk.vkQueueSubmit2(hd.queue, 1, &submit, hd.fence));
        CHARCOAL_VK_CHECK(vk.vkWaitForFences(device, 1, &hd.fence, VK_TRUE, UINT64_MAX));
        CHARCOAL_VK_CHECK(vk.vkResetFences(device, 1, &hd.fence));
    } catch (...) {
        vk.vkFreeCommandBuffers(device, hd.commandPool, 1, &cmd);
        throw;
    }
    vk.vkFreeCommandBuffers(device, hd.commandPool, 1, &cmd);
}

ContextCreateInfo borrowedContextInfo(const HeadlessDevice& device) {
    ContextCreateInfo info;
    info.instance = device.instance;
    info.physicalDevice = device.device.physicalDevice;
    info.device = device.device.device;
    info.queueFamilyIndex = device.device.queueFamily;
    info.getInstanceProcAddr = device.getInstanceProcAddr;
    info.pipelineCache = device.device.pipelineCache;
    return info;
}

} // namespace charcoal::offline
