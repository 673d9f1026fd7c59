#include "frame_loop.h"

#include "core/barriers.h"
#include "core/vk_check.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace charcoal::viewer {

namespace {

// How the swapchain image reaches the scene: its old contents are discarded (UNDEFINED), but the layout
// transition must come after the acquire semaphore's wait, which the submit places at this stage. A
// barrier from imageStates::discard (stage NONE) would not chain with that wait.
constexpr ImageState kAcquired{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                               VK_IMAGE_LAYOUT_UNDEFINED};

bool sameExtent(VkExtent2D a, VkExtent2D b) {
    return a.width == b.width && a.height == b.height;
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void transition(const core::Device& d, VkCommandBuffer cmd, VkImage image, const ImageState& from,
                const ImageState& to) {
    VkImageMemoryBarrier2 barrier = core::imageBarrier(image, from, to);
    core::pipelineBarrier(d, cmd, {&barrier, 1});
}

VkImageUsageFlags swapchainUsage(const Scene& scene, const FrameLoopOptions& options) {
    return VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | scene.targetUsage() |
           (options.drawingScreenshots || options.windowScreenshots ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
}

} // namespace

FrameLoop::FrameLoop(offline::WindowDevice& device, Window& window, Scene& scene, VkSurfaceFormatKHR format,
                     FrameLoopOptions options)
    : device_(device), d_(device.base.device), window_(window), scene_(scene), options_(std::move(options)),
      format_(format), usage_(swapchainUsage(scene, options_)),
      overlay_(device, window.handle(), format.format, kFramesInFlight),
      panel_(options_.presetPath, options_.startPreset), panelVisible_(!options_.panelHidden) {
    try {
        checkSurfaceUsage(d_, device_.surface, usage_, "COLOR_ATTACHMENT, TRANSFER_SRC and TRANSFER_DST",
                          "the viewer");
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
        destroyScreenshotBuffer(d_, slot.drawing);
        destroyScreenshotBuffer(d_, slot.window);
        slot = {};
    }
    overlay_.detach();
    destroySwapchain(d_, swapchain_);
}

ControlResult FrameLoop::input(ViewSettings& view, const ViewSettings& initial, const PanelStats& stats) {
    VkExtent2D framebuffer = window_.framebufferExtent();
    float aspect = framebuffer.height ? float(framebuffer.width) / float(framebuffer.height) : 1.0f;
    overlay_.pollInput();
    if (options_.script) options_.script->inject(panel_);
    overlay_.newFrame();
    // What the panel is using is not the view's: a drag on a slider must not orbit the camera too.
    InputEvents events = window_.takeEvents();
    const ImGuiIO& io = ImGui::GetIO();
    if (panelVisible_ && io.WantCaptureMouse) events.dragX = events.dragY = events.scroll = 0;
    if (panelVisible_ && io.WantCaptureKeyboard) events.keys.clear();
    ControlResult result = applyEvents(events, aspect, initial, view);
    if (result.panelToggled) panelVisible_ = !panelVisible_;
    if (panelVisible_)
        panel_.draw(view, scene_, swapchain_.swapchain ? swapchain_.extent : framebuffer, stats);
    overlay_.endFrame();
    return result;
}

FrameStats FrameLoop::run(ViewSettings& view) {
    const ViewSettings initial = view;
    FrameStats stats;
    PanelStats rates;
    auto start = std::chrono::steady_clock::now();
    auto rateStart = start;
    uint32_t rateFrames = 0;
    while (!window_.shouldClose() && !(options_.frames && stats.frames >= *options_.frames)) {
        glfwPollEvents();
        ControlResult input = this->input(view, initial, rates);
        VkExtent2D framebuffer = window_.framebufferExtent();
        if (input.paramsChanged) std::cout << paramsLine(view.params) << std::endl;
        if (input.helpRequested)
            std::cout << helpText() << "current: " << paramsLine(view.params) << "\n"
                      << scene_.commandLine(view, framebuffer) << std::endl;
        if (input.quitRequested) break;

        if (framebuffer.width == 0 || framebuffer.height == 0) { // minimised: nothing to draw into
            glfwWaitEvents();
            continue;
        }
        if (swapchainStale_ || !sameExtent(framebuffer, swapchainFor_)) recreateSwapchain(framebuffer);
        if (!swapchain_.swapchain) {
            glfwWaitEvents();
            continue;
        }
        scene_.prepare(view, swapchain_.extent);
        if (!drawFrame(view)) continue;

        if (++stats.frames == 1) stats.firstFrameMs = msSince(start);
        if (options_.resizeAt && stats.frames == options_.resizeAt->afterFrames)
            window_.requestSize(options_.resizeAt->size);
        if (++rateFrames; msSince(rateStart) > 500) {
            rates.frameMs = msSince(rateStart) / rateFrames;
            rates.fps = 1000.0 / rates.frameMs;
            rateStart = std::chrono::steady_clock::now();
            rateFrames = 0;
            char title[96];
            std::snprintf(title, sizeof title, " - %ux%u - %.1f ms/frame", swapchain_.extent.width,
                          swapchain_.extent.height, rates.frameMs);
            window_.setTitle("charcoal_viewer - " + scene_.description() + title);
        }
        if (options_.script && options_.script->quitRequested()) break; // after the frame with its last input
    }
    CHARCOAL_VK_CHECK(d_.vk.vkDeviceWaitIdle(d_.device));
    stats.totalMs = msSince(start);
    if (options_.script && !options_.script->finished())
        std::cerr << "charcoal_viewer: warning: the script's steps from '" << options_.script->currentStep()
                  << "' on were not played: the run ended after " << stats.frames
                  << " frames (--frames, Esc, or the window closed)\n";
    return stats;
}

void FrameLoop::saveDrawing(const std::filesystem::path& path) const {
    if (!options_.drawingScreenshots || !lastSubmittedSlot_)
        throw Error("no frame was presented: there is no screenshot to write");
    writeScreenshot(d_, slots_[*lastSubmittedSlot_].drawing, path);
}

void FrameLoop::saveWindow(const std::filesystem::path& path) const {
    if (!options_.windowScreenshots || !lastSubmittedSlot_)
        throw Error("no frame was presented: there is no window screenshot to write");
    writeScreenshot(d_, slots_[*lastSubmittedSlot_].window, path);
}

void FrameLoop::recreateSwapchain(VkExtent2D framebuffer) {
    CHARCOAL_VK_CHECK(d_.vk.vkDeviceWaitIdle(d_.device)); // no frame may still use the images
    Swapchain next = createSwapchain(d_, device_.surface, format_, usage_, framebuffer, swapchain_.swapchain);
    overlay_.detach();
    destroySwapchain(d_, swapchain_);
    swapchain_ = std::move(next);
    swapchainFor_ = framebuffer;
    swapchainStale_ = !swapchain_.swapchain;
    if (swapchain_.swapchain) overlay_.attach(swapchain_);
}

bool FrameLoop::drawFrame(const ViewSettings& view) {
    uint32_t slotIndex = uint32_t(frameIndex_ % kFramesInFlight);
    Slot& slot = slots_[slotIndex];
    CHARCOAL_VK_CHECK(d_.vk.vkWaitForFences(d_.device, 1, &slot.done, VK_TRUE, UINT64_MAX));
    scene_.completed(slotIndex);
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
    recordFrame(slot, slotIndex, imageIndex, view);

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = slot.acquired;
    wait.stageMask = kAcquired.stages; // also holds the scene's first writes: one submit keeps it simple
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

void FrameLoop::recordFrame(Slot& slot, uint32_t slotIndex, uint32_t imageIndex, const ViewSettings& view) {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    CHARCOAL_VK_CHECK(d_.vk.vkBeginCommandBuffer(slot.cmd, &begin));

    const VkExtent2D extent = swapchain_.extent;
    const VkImage image = swapchain_.images[imageIndex];
    FrameTarget target{image,      swapchain_.views[imageIndex], swapchain_.format, usage_, extent, kAcquired,
                       frameIndex_};
    ImageState state = scene_.record(slot.cmd, slotIndex, target, view);
    if (options_.drawingScreenshots) { // before the panel: a screenshot of the drawing never holds it
        DrawingRect drawing = scene_.drawing(extent);
        transition(d_, slot.cmd, image, state, imageStates::copySource);
        recordScreenshotCopy(d_, slot.cmd, image, format_.format, drawing.offset, drawing.extent,
                             kOverlayTarget, slot.drawing);
    } else {
        transition(d_, slot.cmd, image, state, kOverlayTarget);
    }
    overlay_.record(slot.cmd, imageIndex, extent);
    if (options_.windowScreenshots) {
        transition(d_, slot.cmd, image, kOverlayTarget, imageStates::copySource);
        recordScreenshotCopy(d_, slot.cmd, image, format_.format, {0, 0}, extent, imageStates::present,
                             slot.window);
    } else {
        transition(d_, slot.cmd, image, kOverlayTarget, imageStates::present);
    }
    CHARCOAL_VK_CHECK(d_.vk.vkEndCommandBuffer(slot.cmd));
}

} // namespace charcoal::viewer
