// The smallest complete program around charcoal (docs/integration.md): its own instance, device and
// queue, a two-image G-buffer filled by clears instead of a scene, the pass recorded into its own command
// buffer, its own submit and wait, and the drawn picture checked. Runs under the Khronos validation layers
// when they are installed; any message from them fails it. Exit status 0 on success.
#include <charcoal/charcoal.h>

#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

void check(VkResult result, const char* call) {
    if (result == VK_SUCCESS) return;
    std::fprintf(stderr, "%s failed with VkResult %d\n", call, int(result));
    std::exit(1);
}
#define CHECK(call) check((call), #call)

VKAPI_ATTR VkBool32 VKAPI_CALL countMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                            VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data, void* count) {
    ++*static_cast<int*>(count);
    std::fprintf(stderr, "validation: %s\n", data->pMessage);
    return VK_FALSE;
}

bool hasValidationLayer() {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;
    });
}

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
};

uint32_t memoryType(VkPhysicalDevice gpu, uint32_t allowed, VkMemoryPropertyFlags wanted) {
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(gpu, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    std::fprintf(stderr, "no suitable memory type\n");
    std::exit(1);
}

Image createImage(VkPhysicalDevice gpu, VkDevice device, VkFormat format, VkImageUsageFlags usage,
                  VkExtent2D size) {
    Image image;
    image.format = format;
    image.usage = usage;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {size.width, size.height, 1};
    info.mipLevels = info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.usage = usage;
    CHECK(vkCreateImage(device, &info, nullptr, &image.image));
    VkMemoryRequirements needs;
    vkGetImageMemoryRequirements(device, image.image, &needs);
    VkMemoryAllocateInfo allocation{
        VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, needs.size,
        memoryType(gpu, needs.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)};
    CHECK(vkAllocateMemory(device, &allocation, nullptr, &image.memory));
    CHECK(vkBindImageMemory(device, image.image, image.memory, 0));
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image.image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    CHECK(vkCreateImageView(device, &viewInfo, nullptr, &image.view));
    return image;
}

void destroyImage(VkDevice device, Image& image) {
    vkDestroyImageView(device, image.view, nullptr);
    vkDestroyImage(device, image.image, nullptr);
    vkFreeMemory(device, image.memory, nullptr);
}

VkImageMemoryBarrier2 barrier(VkImage image, charcoal::ImageState from, charcoal::ImageState to) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = from.stages;
    b.srcAccessMask = from.access;
    b.dstStageMask = to.stages;
    b.dstAccessMask = to.access;
    b.oldLayout = from.layout;
    b.newLayout = to.layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    return b;
}

charcoal::InputImage asInput(const Image& image, VkFormat format) {
    charcoal::InputImage input;
    input.image = image.image;
    input.view = image.view;
    input.format = format;
    input.usage = image.usage;
    input.before = charcoal::imageStates::cleared; // we filled it with a clear (the clear stage, not copy)
    input.after = charcoal::imageStates::fragmentShaderSampled;
    return input;
}

} // namespace

int main() {
    int messages = 0;
    const bool validation = hasValidationLayer();
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* debugUtils = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = instanceInfo.enabledExtensionCount = validation ? 1 : 0;
    instanceInfo.ppEnabledLayerNames = &layer;
    instanceInfo.ppEnabledExtensionNames = &debugUtils;
    VkInstance instance;
    CHECK(vkCreateInstance(&instanceInfo, nullptr, &instance));
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (validation) {
        VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        info.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        info.messageType =
            VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
        info.pfnUserCallback = countMessage;
        info.pUserData = &messages;
        CHECK(createMessenger(instance, &info, nullptr, &messenger));
    }

    // Any Vulkan 1.3 device with a graphics queue in family 0 will do for this check (lavapipe has one).
    uint32_t count = 0;
    CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> gpus(count);
    CHECK(vkEnumeratePhysicalDevices(instance, &count, gpus.data()));
    VkPhysicalDevice gpu = VK_NULL_HANDLE;
    for (VkPhysicalDevice candidate : gpus) {
        VkPhysicalDeviceProperties properties;
        vkGetPhysicalDeviceProperties(candidate, &properties);
        uint32_t families = 1;
        VkQueueFamilyProperties family;
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &families, &family);
        if (properties.apiVersion >= VK_API_VERSION_1_3 && (family.queueFlags & VK_QUEUE_GRAPHICS_BIT))
            gpu = candidate;
    }
    if (!gpu) return std::fprintf(stderr, "no Vulkan 1.3 device\n"), 1;
    VkPhysicalDeviceVulkan13Features features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features.dynamicRendering = features.synchronization2 = VK_TRUE; // what charcoal needs
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{
        VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, nullptr, 0, 0, 1, &priority};
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    VkDevice device;
    CHECK(vkCreateDevice(gpu, &deviceInfo, nullptr, &device));
    VkQueue queue;
    vkGetDeviceQueue(device, 0, 0, &queue);

    const VkExtent2D size{64, 64};
    const VkFormat gbufferFormat = VK_FORMAT_R16G16B16A16_SFLOAT, outputFormat = VK_FORMAT_R8G8B8A8_UNORM;
    const VkImageUsageFlags gbufferUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    Image normalCoverage = createImage(gpu, device, gbufferFormat, gbufferUsage, size);
    Image intensityUv = createImage(gpu, device, gbufferFormat, gbufferUsage, size);
    Image output = createImage(gpu, device, outputFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, size);
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = VkDeviceSize(size.width) * size.height * 4;
    bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer readback;
    CHECK(vkCreateBuffer(device, &bufferInfo, nullptr, &readback));
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(device, readback, &needs);
    VkMemoryAllocateInfo allocation{
        VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, nullptr, needs.size,
        memoryType(gpu, needs.memoryTypeBits,
                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)};
    VkDeviceMemory readbackMemory;
    CHECK(vkAllocateMemory(device, &allocation, nullptr, &readbackMemory));
    CHECK(vkBindBufferMemory(device, readback, readbackMemory, 0));

    int status = 0;
    {
        charcoal::ContextCreateInfo info;
        info.instance = instance;
        info.physicalDevice = gpu;
        info.device = device;
        info.queueFamilyIndex = 0;
        info.getInstanceProcAddr = vkGetInstanceProcAddr;
        info.maxExtent = size;
        info.outputFormat = outputFormat;
        info.framesInFlight = 1;
        charcoal::Context context(info);

        VkCommandPool pool;
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, nullptr, 0, 0};
        CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
        VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool,
                                            VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
        VkCommandBuffer cmd;
        CHECK(vkAllocateCommandBuffers(device, &cmdInfo, &cmd));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        CHECK(vkBeginCommandBuffer(cmd, &begin));

        // "The engine's G-buffer pass": a surface facing +z over the whole picture, unlit (intensity 0).
        VkImageMemoryBarrier2 toClear[] = {
            barrier(normalCoverage.image, charcoal::imageStates::discard, charcoal::imageStates::cleared),
            barrier(intensityUv.image, charcoal::imageStates::discard, charcoal::imageStates::cleared)};
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.imageMemoryBarrierCount = 2;
        dependency.pImageMemoryBarriers = toClear;
        vkCmdPipelineBarrier2(cmd, &dependency);
        VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkClearColorValue normal{{0.0f, 0.0f, 1.0f, 1.0f}}, surface{{0.0f, 0.25f, 0.75f, 0.0f}};
        vkCmdClearColorImage(cmd, normalCoverage.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &normal, 1,
                             &all);
        vkCmdClearColorImage(cmd, intensityUv.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &surface, 1, &all);

        // The pass, with the default G-buffer layout of charcoal.h: normal + coverage, intensity + UV.
        charcoal::FrameInfo frame;
        frame.commandBuffer = cmd;
        frame.gbuffer.images[0] = asInput(normalCoverage, gbufferFormat);
        frame.gbuffer.images[1] = asInput(intensityUv, gbufferFormat);
        frame.output = {output.image,
                        output.view,
                        output.format,
                        output.usage,
                        charcoal::imageStates::discard,
                        charcoal::imageStates::copySource};
        frame.extent = size;
        try {
            context.record(frame);
        } catch (const charcoal::Error& e) {
            std::fprintf(stderr, "charcoal: %s\n", e.what());
            return 1;
        }

        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {size.width, size.height, 1};
        vkCmdCopyImageToBuffer(cmd, output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
        VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                      nullptr,
                                      VK_PIPELINE_STAGE_2_COPY_BIT,
                                      VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                      VK_PIPELINE_STAGE_2_HOST_BIT,
                                      VK_ACCESS_2_HOST_READ_BIT,
                                      VK_QUEUE_FAMILY_IGNORED,
                                      VK_QUEUE_FAMILY_IGNORED,
                                      readback,
                                      0,
                                      VK_WHOLE_SIZE};
        VkDependencyInfo hostDependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        hostDependency.bufferMemoryBarrierCount = 1;
        hostDependency.pBufferMemoryBarriers = &toHost;
        vkCmdPipelineBarrier2(cmd, &hostDependency);
        CHECK(vkEndCommandBuffer(cmd));

        // Our submit, our wait: charcoal never does either.
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        CHECK(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE));
        CHECK(vkQueueWaitIdle(queue));

        // The unlit surface is drawn in charcoal, much darker than the bare paper (about 230) would be.
        void* mapped;
        CHECK(vkMapMemory(device, readbackMemory, 0, VK_WHOLE_SIZE, 0, &mapped));
        const uint8_t* rgba = static_cast<const uint8_t*>(mapped);
        double sum = 0;
        uint8_t darkest = 255, lightest = 0;
        for (uint32_t i = 0; i < size.width * size.height; ++i) {
            sum += rgba[4 * i];
            darkest = std::min(darkest, rgba[4 * i]);
            lightest = std::max(lightest, rgba[4 * i]);
        }
        double mean = sum / (size.width * size.height);
        std::printf("charcoal drew %ux%u: mean %.1f, range %d..%d\n", size.width, size.height, mean, darkest,
                    lightest);
        if (mean > 128) {
            std::fprintf(stderr, "the picture is bare paper: the G-buffer was not read\n");
            status = 1;
        }
        vkDestroyCommandPool(device, pool, nullptr);
    } // the Context goes here, with the GPU idle

    vkDestroyBuffer(device, readback, nullptr);
    vkFreeMemory(device, readbackMemory, nullptr);
    for (Image* image : {&normalCoverage, &intensityUv, &output})
        destroyImage(device, *image);
    vkDestroyDevice(device, nullptr);
    if (messenger) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
        destroyMessenger(instance, messenger, nullptr);
    }
    vkDestroyInstance(instance, nullptr);
    if (messages) std::fprintf(stderr, "%d validation message(s)\n", messages);
    return messages ? 1 : status;
}
