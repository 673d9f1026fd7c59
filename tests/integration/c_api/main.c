/* The charcoal pass from C, through charcoal/charcoal_c.h alone (docs/integration.md, "The C interface"):
 * its own instance (Khronos validation with synchronization validation, a messenger that counts every
 * warning and error), device and queue, a two-image G-buffer filled by clears, the pass recorded through
 * the C API, its own submit and wait, and the picture checked; then the refusals a C caller sees, as
 * result codes with messages. Exit status 0 on success: any validation message fails it. */
#include "image.h"

#include <charcoal/charcoal_c.h>

#include <vulkan/vulkan.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <threads.h>

static int failures = 0;

static void check(VkResult result, const char* call) {
    if (result == VK_SUCCESS) return;
    fprintf(stderr, "%s failed with VkResult %d\n", call, (int)result);
    exit(1);
}
#define CHECK(call) check((call), #call)

static void expect(int condition, const char* what) {
    if (condition) return;
    fprintf(stderr, "FAILED: %s\n", what);
    ++failures;
}

/* A prepare on a loading thread, refused: its message is that thread's own. */
struct prepare_job {
    charcoal_context context;
    charcoal_result result;
    char message[256];
};

static int prepare_on_thread(void* arg) {
    struct prepare_job* job = (struct prepare_job*)arg;
    charcoal_params params;
    charcoal_params_defaults(&params);
    params.alpha = 1000.0f; /* out of range */
    job->result = charcoal_context_prepare(job->context, &params);
    strncpy(job->message, charcoal_context_last_error(job->context), sizeof job->message - 1);
    return 0;
}

static VKAPI_ATTR VkBool32 VKAPI_CALL countMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* count) {
    (void)severity, (void)types;
    ++*(int*)count;
    fprintf(stderr, "validation: %s\n", data->pMessage);
    return VK_FALSE;
}

static uint32_t memoryType(VkPhysicalDevice gpu, uint32_t allowed, VkMemoryPropertyFlags wanted) {
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(gpu, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    fprintf(stderr, "no suitable memory type\n");
    exit(1);
}

static Image createImage(VkPhysicalDevice gpu, VkDevice device, VkFormat format, VkImageUsageFlags usage,
                         VkExtent2D size) {
    Image image = {0};
    image.format = format;
    image.usage = usage;
    VkImageCreateInfo info = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent.width = size.width;
    info.extent.height = size.height;
    info.extent.depth = 1;
    info.mipLevels = info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.usage = usage;
    CHECK(vkCreateImage(device, &info, NULL, &image.image));
    VkMemoryRequirements needs;
    vkGetImageMemoryRequirements(device, image.image, &needs);
    VkMemoryAllocateInfo allocation = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex = memoryType(gpu, needs.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    CHECK(vkAllocateMemory(device, &allocation, NULL, &image.memory));
    CHECK(vkBindImageMemory(device, image.image, image.memory, 0));
    VkImageViewCreateInfo viewInfo = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image.image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    viewInfo.subresourceRange.levelCount = viewInfo.subresourceRange.layerCount = 1;
    CHECK(vkCreateImageView(device, &viewInfo, NULL, &image.view));
    return image;
}

static void destroyImage(VkDevice device, Image* image) {
    vkDestroyImageView(device, image->view, NULL);
    vkDestroyImage(device, image->image, NULL);
    vkFreeMemory(device, image->memory, NULL);
}

/* Where vkCmdClearColorImage leaves an image: the clear stage (not the copy stage of
 * CHARCOAL_STATE_COPY_DESTINATION, which synchronization validation would rightly call a hazard). */
static charcoal_image_state clearDestination(void) {
    charcoal_image_state state = {VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
    return state;
}

charcoal_input_image asInput(const Image* image) {
    charcoal_input_image input;
    input.image = image->image;
    input.view = image->view;
    input.format = image->format;
    input.usage = image->usage;
    input.before = clearDestination(); /* we filled it with a clear */
    input.after = charcoal_image_state_named(CHARCOAL_STATE_FRAGMENT_SHADER_SAMPLED);
    input.extent.width = input.extent.height = 0; /* not declared */
    input.layer = 0;
    return input;
}

static VkImageMemoryBarrier2 toClearDestination(VkImage image) {
    charcoal_image_state from = charcoal_image_state_named(CHARCOAL_STATE_DISCARD);
    charcoal_image_state to = clearDestination();
    VkImageMemoryBarrier2 b = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = from.stages;
    b.srcAccessMask = from.access;
    b.dstStageMask = to.stages;
    b.dstAccessMask = to.access;
    b.oldLayout = from.layout;
    b.newLayout = to.layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    b.subresourceRange.levelCount = b.subresourceRange.layerCount = 1;
    return b;
}

int main(void) {
    int messages = 0;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* debugUtils = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    /* Synchronization validation too: the pass's barriers are what is under test. */
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features = {VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo instanceInfo = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pNext = &features;
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = instanceInfo.enabledExtensionCount = 1;
    instanceInfo.ppEnabledLayerNames = &layer;
    instanceInfo.ppEnabledExtensionNames = &debugUtils;
    VkInstance instance;
    VkResult created = vkCreateInstance(&instanceInfo, NULL, &instance);
    if (created == VK_ERROR_LAYER_NOT_PRESENT) {
        fprintf(stderr,
                "the Khronos validation layer is required (apt-get install vulkan-validationlayers)\n");
        return 1;
    }
    CHECK(created);
    PFN_vkCreateDebugUtilsMessengerEXT createMessenger =
        (PFN_vkCreateDebugUtilsMessengerEXT)vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT");
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo = {
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = countMessage;
    messengerInfo.pUserData = &messages;
    VkDebugUtilsMessengerEXT messenger;
    CHECK(createMessenger(instance, &messengerInfo, NULL, &messenger));

    /* Any Vulkan 1.3 device with a graphics queue in family 0 (lavapipe has one). */
    uint32_t count = 0;
    CHECK(vkEnumeratePhysicalDevices(instance, &count, NULL));
    VkPhysicalDevice gpus[16];
    if (count > 16) count = 16;
    CHECK(vkEnumeratePhysicalDevices(instance, &count, gpus));
    VkPhysicalDevice gpu = VK_NULL_HANDLE;
    for (uint32_t i = 0; i < count; ++i) {
        VkPhysicalDeviceProperties properties;
        vkGetPhysicalDeviceProperties(gpus[i], &properties);
        uint32_t families = 1;
        VkQueueFamilyProperties family;
        vkGetPhysicalDeviceQueueFamilyProperties(gpus[i], &families, &family);
        if (properties.apiVersion >= VK_API_VERSION_1_3 && (family.queueFlags & VK_QUEUE_GRAPHICS_BIT))
            gpu = gpus[i];
    }
    if (!gpu) return fprintf(stderr, "no Vulkan 1.3 device\n"), 1;
    VkPhysicalDeviceVulkan13Features features13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = features13.synchronization2 = VK_TRUE; /* what charcoal needs */
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = &features13;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    VkDevice device;
    CHECK(vkCreateDevice(gpu, &deviceInfo, NULL, &device));
    VkQueue queue;
    vkGetDeviceQueue(device, 0, 0, &queue);

    const VkExtent2D size = {64, 64};
    const VkFormat gbufferFormat = VK_FORMAT_R16G16B16A16_SFLOAT, outputFormat = VK_FORMAT_R8G8B8A8_UNORM;
    const VkImageUsageFlags gbufferUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    Image normalCoverage = createImage(gpu, device, gbufferFormat, gbufferUsage, size);
    Image intensityUv = createImage(gpu, device, gbufferFormat, gbufferUsage, size);
    Image output = createImage(gpu, device, outputFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, size);
    VkBufferCreateInfo bufferInfo = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = (VkDeviceSize)size.width * size.height * 4;
    bufferInfo.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer readback;
    CHECK(vkCreateBuffer(device, &bufferInfo, NULL, &readback));
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(device, readback, &needs);
    VkMemoryAllocateInfo allocation = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex =
        memoryType(gpu, needs.memoryTypeBits,
                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkDeviceMemory readbackMemory;
    CHECK(vkAllocateMemory(device, &allocation, NULL, &readbackMemory));
    CHECK(vkBindBufferMemory(device, readback, readbackMemory, 0));

    /* A refused creation: the result code, and the message in our buffer. */
    charcoal_context_create_info info;
    charcoal_context_create_info_defaults(&info);
    info.instance = instance;
    info.physical_device = gpu;
    info.device = device;
    info.queue_family_index = 0;
    info.get_instance_proc_addr = vkGetInstanceProcAddr;
    info.output_format = outputFormat;
    info.frames_in_flight = 1;
    charcoal_context context = NULL;
    char message[512];
    charcoal_result result = charcoal_context_create(&info, &context, message, sizeof message);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT && context == NULL,
           "a zero max_extent is refused with CHARCOAL_ERROR_INVALID_ARGUMENT");
    expect(strstr(message, "ContextCreateInfo::maxExtent is 0x0") != NULL, "the message names maxExtent");
    printf("refused as expected: %s\n", message);

    info.max_extent = size;
    /* HDR10 is PQ in 10 bits: the RGBA8 target cannot carry it, and the message says what can. */
    info.output_color_space = VK_COLOR_SPACE_HDR10_ST2084_EXT;
    result = charcoal_context_create(&info, &context, message, sizeof message);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT && context == NULL, "HDR10 on RGBA8 is refused");
    expect(strstr(message, "ContextCreateInfo::outputColorSpace VK_COLOR_SPACE_HDR10_ST2084_EXT needs "
                           "outputFormat VK_FORMAT_A2B10G10R10_UNORM_PACK32") != NULL,
           "the message names the colour space and the format it needs");
    printf("refused as expected: %s\n", message);
    info.output_color_space = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    info.debug_labels = VK_TRUE; /* the instance has VK_EXT_debug_utils */
    result = charcoal_context_create(&info, &context, message, sizeof message);
    if (result != CHARCOAL_SUCCESS) {
        fprintf(stderr, "charcoal_context_create: %s\n", message);
        return 1;
    }

    VkCommandPool pool;
    VkCommandPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    CHECK(vkCreateCommandPool(device, &poolInfo, NULL, &pool));
    VkCommandBufferAllocateInfo cmdInfo = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cmdInfo.commandPool = pool;
    cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cmdInfo.commandBufferCount = 1;
    VkCommandBuffer cmd;
    CHECK(vkAllocateCommandBuffers(device, &cmdInfo, &cmd));
    VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    CHECK(vkBeginCommandBuffer(cmd, &begin));

    /* "The engine's G-buffer pass": a surface facing +z over the whole picture, unlit (intensity 0). */
    VkImageMemoryBarrier2 toClear[2] = {toClearDestination(normalCoverage.image),
                                        toClearDestination(intensityUv.image)};
    VkDependencyInfo dependency = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 2;
    dependency.pImageMemoryBarriers = toClear;
    vkCmdPipelineBarrier2(cmd, &dependency);
    VkImageSubresourceRange all = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkClearColorValue normal = {{0.0f, 0.0f, 1.0f, 1.0f}}, surface = {{0.0f, 0.25f, 0.75f, 0.0f}};
    vkCmdClearColorImage(cmd, normalCoverage.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &normal, 1, &all);
    vkCmdClearColorImage(cmd, intensityUv.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &surface, 1, &all);

    /* The pass, with the default G-buffer layout: normal + coverage, intensity + UV. */
    charcoal_frame_info frame;
    charcoal_frame_info_defaults(&frame);
    frame.command_buffer = cmd;
    frame.gbuffer.images[0] = asInput(&normalCoverage);
    frame.gbuffer.images[1] = asInput(&intensityUv);
    frame.output.image = output.image;
    frame.output.view = output.view;
    frame.output.format = output.format;
    frame.output.usage = output.usage;
    frame.output.before = charcoal_image_state_named(CHARCOAL_STATE_DISCARD);
    frame.output.after = charcoal_image_state_named(CHARCOAL_STATE_COPY_SOURCE);
    frame.extent = size;
    frame.params.ratio = 2.0f; /* out of range: refused, nothing recorded */
    result = charcoal_context_record(context, &frame);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT, "ratio = 2 is refused");
    expect(strstr(charcoal_context_last_error(context), "ratio = 2 is out of range") != NULL,
           "the message names ratio");
    printf("refused as expected: %s\n", charcoal_context_last_error(context));
    frame.params.ratio = 0.6f;
    result = charcoal_context_record(context, &frame);
    if (result != CHARCOAL_SUCCESS) {
        fprintf(stderr, "charcoal_context_record: %s\n", charcoal_context_last_error(context));
        return 1;
    }
    expect(strcmp(charcoal_context_last_error(context), "") == 0, "a success clears the message");
    /* A second view of the same frame without a view of its own. */
    result = charcoal_context_record(context, &frame);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT &&
               strstr(charcoal_context_last_error(context), "FrameInfo::frameIndex 0 with view 0 was already "
                                                            "recorded") != NULL,
           "a slot recorded twice is refused by name");
    /* Messages are per thread: a prepare refused on another thread leaves this thread's message alone. */
    struct prepare_job job = {context, CHARCOAL_SUCCESS, {0}};
    thrd_t loader;
    expect(thrd_create(&loader, prepare_on_thread, &job) == thrd_success, "a loading thread starts");
    thrd_join(loader, NULL);
    expect(job.result == CHARCOAL_ERROR_INVALID_ARGUMENT && strstr(job.message, "alpha") != NULL,
           "the loading thread's prepare is refused, naming alpha, in its own message");
    expect(strstr(charcoal_context_last_error(context), "was already recorded") != NULL,
           "this thread's message is still its own");

    VkBufferImageCopy region = {0};
    region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    region.imageSubresource.layerCount = 1;
    region.imageExtent.width = size.width;
    region.imageExtent.height = size.height;
    region.imageExtent.depth = 1;
    vkCmdCopyImageToBuffer(cmd, output.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1, &region);
    VkBufferMemoryBarrier2 toHost = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = readback;
    toHost.size = VK_WHOLE_SIZE;
    VkDependencyInfo hostDependency = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    hostDependency.bufferMemoryBarrierCount = 1;
    hostDependency.pBufferMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &hostDependency);
    CHECK(vkEndCommandBuffer(cmd));

    VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    CHECK(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE));
    CHECK(vkQueueWaitIdle(queue));

    /* The unlit surface is drawn in charcoal, much darker than the bare paper (about 230) would be. */
    void* mapped;
    CHECK(vkMapMemory(device, readbackMemory, 0, VK_WHOLE_SIZE, 0, &mapped));
    const unsigned char* rgba = (const unsigned char*)mapped;
    double sum = 0;
    for (uint32_t i = 0; i < size.width * size.height; ++i)
        sum += rgba[4 * i];
    double mean = sum / (size.width * size.height);
    printf("charcoal drew %ux%u through the C API: mean %.1f\n", size.width, size.height, mean);
    expect(mean < 128, "the surface is drawn (not bare paper): the G-buffer was read");

    /* A layout not drawn yet is prepared from C; an impossible one is refused by name, a missing array too. */
    charcoal_params params;
    charcoal_params_defaults(&params);
    charcoal_gbuffer_layout layouts[2];
    layouts[0] = frame.gbuffer.layout;
    layouts[0].has_intensity = VK_FALSE;
    layouts[1] = frame.gbuffer.layout;
    expect(charcoal_context_prepare_layouts(context, &params, layouts, 2) == CHARCOAL_SUCCESS,
           "prepare_layouts compiles a layout ahead");
    {
        /* isPrepared answers for the layouts just prepared, and not for a look never seen. */
        int prepared = 0;
        expect(charcoal_context_is_prepared(context, &params, layouts, 2, &prepared) == CHARCOAL_SUCCESS &&
                   prepared == 1,
               "is_prepared: the prepared layouts are");
        charcoal_params unseen = params;
        unseen.debug_view = 7u; /* charcoal::DebugView::Coverage */
        expect(charcoal_context_is_prepared(context, &unseen, NULL, 0, &prepared) == CHARCOAL_SUCCESS &&
                   prepared == 0,
               "is_prepared: an unseen debug view is not");
        expect(charcoal_context_is_prepared(context, &params, NULL, 0, NULL) ==
                       CHARCOAL_ERROR_INVALID_ARGUMENT &&
                   strstr(charcoal_context_last_error(context), "prepared is NULL") != NULL,
               "is_prepared refuses a NULL answer");
    }
    layouts[1].coverage.channel = 4;
    result = charcoal_context_prepare_layouts(context, &params, layouts, 2);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT &&
               strstr(charcoal_context_last_error(context),
                      "prepare: layouts[1].coverage needs 1 channel(s) from "
                      "channel 4") != NULL,
           "prepare_layouts refuses an impossible layout by name");
    result = charcoal_context_prepare_layouts(context, &params, NULL, 1);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT &&
               strstr(charcoal_context_last_error(context), "layouts is NULL but layout_count is 1") != NULL,
           "prepare_layouts refuses a NULL array with a count");

    /* Drawing inside the caller's scope is reachable from C too; this context owns its barriers, so it is
     * refused by name, as is a draw with no setup. */
    result = charcoal_context_record_setup(context, &frame);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT &&
               strstr(charcoal_context_last_error(context), "BarrierMode::Caller") != NULL,
           "record_setup needs caller barriers");
    result = charcoal_context_record_draw(context, NULL);
    expect(result == CHARCOAL_ERROR_INVALID_ARGUMENT &&
               strstr(charcoal_context_last_error(context), "frame is NULL") != NULL,
           "record_draw refuses a NULL frame");

    /* Forgetting what was recorded (for command buffers never submitted) is reachable from C too. */
    expect(charcoal_context_discard_recorded(context) == CHARCOAL_SUCCESS, "discard_recorded succeeds");
    expect(charcoal_context_discard_recorded(NULL) == CHARCOAL_ERROR_INVALID_ARGUMENT,
           "discard_recorded refuses NULL");

    /* The device memory the context holds: its images and its host-visible buffers, as allocated. */
    charcoal_memory_report memory;
    memset(&memory, 0, sizeof memory);
    expect(charcoal_context_memory_report(context, &memory) == CHARCOAL_SUCCESS &&
               memory.device_local_bytes > 0 && memory.host_visible_bytes > 0 && memory.allocations > 0,
           "memory_report names what the context holds");
    expect(charcoal_context_memory_report(context, NULL) == CHARCOAL_ERROR_INVALID_ARGUMENT &&
               strstr(charcoal_context_last_error(context), "report is NULL") != NULL,
           "memory_report refuses a NULL report");

    vkDestroyCommandPool(device, pool, NULL);
    charcoal_context_destroy(context); /* the GPU is idle */
    charcoal_context_destroy(NULL);    /* ignored */
    vkDestroyBuffer(device, readback, NULL);
    vkFreeMemory(device, readbackMemory, NULL);
    destroyImage(device, &normalCoverage);
    destroyImage(device, &intensityUv);
    destroyImage(device, &output);
    vkDestroyDevice(device, NULL);
    PFN_vkDestroyDebugUtilsMessengerEXT destroyMessenger =
        (PFN_vkDestroyDebugUtilsMessengerEXT)vkGetInstanceProcAddr(instance,
                                                                   "vkDestroyDebugUtilsMessengerEXT");
    destroyMessenger(instance, messenger, NULL);
    vkDestroyInstance(instance, NULL);
    if (messages) fprintf(stderr, "%d validation message(s)\n", messages);
    return messages || failures ? 1 : 0;
}
