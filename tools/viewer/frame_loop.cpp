#include "frame_loop.h"

#include "core/vk_check.h"
#include "offline/raster/camera.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace charcoal::viewer {

namespace {

// How the swapchain image reaches the pass: its old contents are discarded (UNDEFINED), but the layout
// transition must come after the acquire semaphore's wait, which the submit places at this stage. A
// barrier from imageStates::discard (stage NONE) would not chain with that wait.
constexpr ImageState kAcquired{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                               VK_IMAGE_LAYOUT_UNDEFINED};

constexpr VkImageUsageFlags kGBufferImageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | raster::kGBufferUsage;

ContextCreateInfo contextInfo(const offline::WindowDevice& wd, VkFormat format, uint32_t framesInFlight) {
    const offline::HeadlessDevice& hd = wd.base;
    ContextCreateInfo info = offline::borrowedContextInfo(hd);
    // maxExtent only bounds record()'s extent (nothing is allocated for it), so the device's largest image
    // means no window size ever needs a new Context.
    uint32_t side = hd.device.limits.maxImageDimension2D;
    info.maxExtent = {side, side};
    info.outputFormat = format;
    info.framesInFlight = framesInFlight;
    info.pushDescriptors = hd.pushDescriptors;
    return info;
}

InputImage gbufferImage(const core::Image& image) {
    return {image.image,
            image.view,
            image.format,
            kGBufferImageUsage,
            imageStates::colorAttachmentWritten,
            imageStates::fragmentShaderSampled};
}

bool sameExtent(VkExtent2D a, VkExtent2D b) {
    return a.width == b.width && a.height == b.height;
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The title carries the frame time and the values the keys change, so they are in view while tuning.
std::string windowTitle(const std::string& model, VkExtent2D extent, double msPerFrame,
                        const Params& params) {
    char timing[64] = "";
    if (msPerFrame > 0) std::snprintf(timing, sizeof(timing), " - %.1f ms/frame", msPerFrame);
    return "charcoal_viewer - " + model + " - " + std::to_string(extent.width) + "x" +
           std::to_string(extent.height) + timing + " - " + paramsLine(params);
}

} // namespace

FrameLoop::FrameLoop(offline::WindowDevice& device, Window& window, const raster::Mesh& mesh,
                     bool screenshots, uint32_t samples)
    : device_(device), d_(device.base.device), window_(window), screenshots_(screenshots), samples_(samples),
      usage_(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (screenshots ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0)),
      format_(chooseSurfaceFormat(d_, device.surface)),
      context_(contextInfo(device, format_.format, kFramesInFlight)) {
    try {
        if (screenshots_)
            checkSurfaceUsage(d_, device_.surface, VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC",
                              "--screenshot");
        raster::requireSamplesSupported(d_, samples_);
        raster_ = raster::createRasterPass(d_, samples_, kFramesInFlight);
        mesh_ = raster::createMeshBuffers(d_, mesh);
        bounds_ = {mesh.boundsCenter, mesh.boundsRadius};
        for (Slot& slot : slots_) {
            VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
            poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT; // reset whole each frame
            poolInfo.queueFamilyIndex = d_.queueFamily;
            CHARCOAL_VK_CHECK(d_.vk.vkCreateCommandPool(d_.device, &poolInfo, d_.allocator, &slot.pool));
            VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
            allocInfo.commandPool = slot.pool;
            allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
            allocInfo.commandBufferCount = 1;
            CHARCOAL_VK_CHECK(d_.vk.vkAllocateCommandBuffers(d_.device, &allocInfo, &slot.cmd));
            VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT; // the first wait finds no earlier frame
            CHARCOAL_VK_CHECK(d_.vk.vkCreateFence(d_.device, &fenceInfo, d_.allocator, &slot.done));
            VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
            CHARCOAL_VK_CHECK(
                d_.vk.vkCreateSemaphore(d_.device, &semaphoreInfo, d_.allocator, &slot.acquired));
        }
    } catch (...) {
        release();
        throw;
    }
}

FrameLoop::~FrameLoop() {
    release();
}

void FrameLoop::release() {
    d_.vk.vkDeviceWaitIdle(d_.device);
    for (Slot& slot : slots_) {
        if (slot.acquired) d_.vk.vkDestroySemaphore(d_.device, slot.acquired, d_.allocator);
        if (slot.done) d_.vk.vkDestroyFence(d_.device, slot.done, d_.allocator);
        if (slot.pool) d_.vk.vkDestroyCommandPool(d_.device, slot.pool, d_.allocator); // frees its buffer
        destroyScreenshotBuffer(d_, slot.screenshot);
        slot = {};
    }
    destroySwapchain(d_, swapchain_);
    raster::destroyRasterTargets(d_, gbuffer_);
    raster::destroyMeshBuffers(d_, mesh_);
    raster::destroyRasterPass(d_, raster_);
}

FrameStats FrameLoop::run(ViewSettings& view, const FrameLoopOptions& options) {
    const ViewSettings initial = view;
    FrameStats stats;
    auto start = std::chrono::steady_clock::now();
    auto titleStart = start;
    uint32_t titleFrames = 0;
    double msPerFrame = 0;
    bool titleStale = true;
    std::string name = std::filesystem::path(options.model).filename().string();
    while (!window_.shouldClose() && !(options.frames && stats.frames >= *options.frames)) {
        glfwPollEvents();
        VkExtent2D framebuffer = window_.framebufferExtent();
        float aspect = framebuffer.height ? float(framebuffer.width) / float(framebuffer.height) : 1.0f;
        ControlResult input = applyEvents(window_.takeEvents(), aspect, initial, view);
        if (input.paramsChanged) std::cout << paramsLine(view.params) << std::endl;
        if (input.helpRequested)
            std::cout << helpText() << "current: " << paramsLine(view.params) << "\n"
                      << renderCommand(options.model, options.zUp, framebuffer.width, framebuffer.height,
                                       view)
                      << std::endl;
        if (input.quitRequested) break;
        titleStale = titleStale || input.paramsChanged;

        if (framebuffer.width == 0 || framebuffer.height == 0) { // minimised: nothing to draw into
            glfwWaitEvents();
            continue;
        }
        if (swapchainStale_ || !sameExtent(framebuffer, swapchainFor_)) recreateSwapchain(framebuffer);
        if (!swapchain_.swapchain) {
            glfwWaitEvents();
            continue;
        }
        if (!drawFrame(view)) continue;

        if (++stats.frames == 1) stats.firstFrameMs = msSince(start);
        if (options.resizeAt && stats.frames == options.resizeAt->afterFrames)
            window_.requestSize(options.resizeAt->size);
        if (++titleFrames; msSince(titleStart) > 500) {
            msPerFrame = msSince(titleStart) / titleFrames;
            titleStart = std::chrono::steady_clock::now();
            titleFrames = 0;
            titleStale = true;
        }
        if (titleStale) {
            window_.setTitle(windowTitle(name, swapchain_.extent, msPerFrame, view.params));
            titleStale = false;
        }
    }
    CHARCOAL_VK_CHECK(d_.vk.vkDeviceWaitIdle(d_.device));
    stats.totalMs = msSince(start);
    return stats;
}

void FrameLoop::saveScreenshot(const std::filesystem::path& path) const {
    if (!screenshots_ || !lastSubmittedSlot_)
        throw Error("no frame was presented: there is no screenshot to write");
    writeScreenshot(d_, slots_[*lastSubmittedSlot_].screenshot, path);
}

void FrameLoop::recreateSwapchain(VkExtent2D framebuffer) {
    CHARCOAL_VK_CHECK(d_.vk.vkDeviceWaitIdle(d_.device)); // no frame may still use the images or the G-buffer
    Swapchain next = createSwapchain(d_, device_.surface, format_, usage_, framebuffer, swapchain_.swapchain);
    destroySwapchain(d_, swapchain_);
    swapchain_ = std::move(next);
    swapchainFor_ = framebuffer;
    swapchainStale_ = !swapchain_.swapchain;
    if (swapchain_.swapchain && !sameExtent(gbuffer_.extent, swapchain_.extent)) {
        raster::destroyRasterTargets(d_, gbuffer_);
        gbuffer_ = raster::createRasterTargets(d_, swapchain_.extent, samples_);
    }
}

bool FrameLoop::drawFrame(const ViewSettings& view) {
    uint32_t slotIndex = uint32_t(frameIndex_ % kFramesInFlight);
    Slot& slot = slots_[slotIndex];
    CHARCOAL_VK_CHECK(d_.vk.vkWaitForFences(d_.device, 1, &slot.done, VK_TRUE, UINT64_MAX));
    uint32_t imageIndex = 0;
    VkResult acquired = d_.vk.vkAcquireNextImageKHR(d_.device, swapchain_.swapchain, UINT64_MAX,
                                                    slot.acquired, VK_NULL_HANDLE, &imageIndex);
    if (acquired ==
        VK_ERROR_OUT_OF_DATE_KHR) { // nothing signalled: the fence and semaphore stay as they were
        swapchainStale_ = true;
        return false;
    }
    CHARCOAL_VK_CHECK(acquired); // VK_SUBOPTIMAL_KHR still delivers an image: draw it, recreate after
    CHARCOAL_VK_CHECK(d_.vk.vkResetFences(d_.device, 1, &slot.done));
    CHARCOAL_VK_CHECK(d_.vk.vkResetCommandPool(d_.device, slot.pool, 0));
    recordFrame(slot, imageIndex, view);

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = slot.acquired;
    wait.stageMask = kAcquired.stages; // also holds the G-buffer's colour writes: one submit keeps it simple
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = swapchain_.rendered[imageIndex];
    // A signal, not a barrier: it must cover the final transition to PRESENT_SRC, whose barrier ends at
    // stage NONE, so only "all commands" is sure to include it.
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    command.commandBuffer = slot.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &command;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    CHARCOAL_VK_CHECK(d_.vk.vkQueueSubmit2(device_.base.queue, 1, &submit, slot.done));
    lastSubmittedSlot_ = slotIndex;
    ++frameIndex_;

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &swapchain_.rendered[imageIndex];
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain_.swapchain;
    present.pImageIndices = &imageIndex;
    VkResult presented = d_.vk.vkQueuePresentKHR(device_.base.queue, &present);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR ||
        acquired == VK_SUBOPTIMAL_KHR)
        swapchainStale_ = true;
    else
        CHARCOAL_VK_CHECK(presented);
    return true;
}

void FrameLoop::recordFrame(Slot& slot, uint32_t imageIndex, const ViewSettings& view) {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    CHARCOAL_VK_CHECK(d_.vk.vkBeginCommandBuffer(slot.cmd, &begin));

    VkExtent2D extent = swapchain_.extent;
    raster::Camera camera = raster::frameCamera(bounds_.center, bounds_.radius, view.camera,
                                                float(extent.width) / float(extent.height));
    const Vec3& light = view.params.light;
    raster::recordRasterPass(d_, slot.cmd, raster_, mesh_, gbuffer_, camera.projection * camera.view,
                             glm::vec3(light.x, light.y, light.z), uint32_t(frameIndex_));

    FrameInfo frame;
    frame.commandBuffer = slot.cmd;
    frame.gbuffer.images[0] = gbufferImage(gbuffer_.normalCoverage);
    frame.gbuffer.images[1] = gbufferImage(gbuffer_.intensityUv);
    VkImage image = swapchain_.images[imageIndex];
    frame.output = {image,
                    swapchain_.views[imageIndex],
                    swapchain_.format,
                    usage_,
                    kAcquired,
                    screenshots_ ? imageStates::copySource : imageStates::present};
    frame.extent = extent;
    frame.frameIndex = uint32_t(frameIndex_);
    frame.params = view.params;
    context_.record(frame);
    if (screenshots_) recordScreenshotCopy(d_, slot.cmd, image, format_.format, extent, slot.screenshot);

    CHARCOAL_VK_CHECK(d_.vk.vkEndCommandBuffer(slot.cmd));
}

} // namespace charcoal::viewer
