#include "frame_loop.h"

#include <png.h>

#include <chrono>
#include <iostream>
#include <stdexcept>

namespace sample {

namespace {

// UNORM, so the bytes charcoal writes (display-referred, like the article's 8-bit target) are the PNG's.
constexpr VkFormat kHeadlessFormat = VK_FORMAT_R8G8B8A8_UNORM;

// The output is overwritten every frame, so its old contents may go; but the previous frame's readback
// copy must have finished reading it first, which is why `before` names the copy stage.
constexpr charcoal::ImageState kAfterReadback{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                                              VK_IMAGE_LAYOUT_UNDEFINED};

void recordReadback(VkCommandBuffer cmd, const Image& image, const Buffer& buffer) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.extent.width, image.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);
    VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = buffer.buffer;
    toHost.size = VK_WHOLE_SIZE;
    pipelineBarrier(cmd, {}, {&toHost, 1});
}

void writePng(const std::string& path, const void* rgba, VkExtent2D extent) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = extent.width;
    image.height = extent.height;
    image.format = PNG_FORMAT_RGBA;
    if (!png_image_write_to_file(&image, path.c_str(), 0, rgba, 0, nullptr))
        throw std::runtime_error("cannot write " + path + ": " + image.message);
}

} // namespace

Engine::Engine(const Gpu& gpu, VkExtent2D extent, VkFormat outputFormat, const CharcoalSettings& charcoal)
    : gpu_(gpu), charcoalSettings_(charcoal),
      charcoal_(createCharcoalContext(gpu, extent, outputFormat, charcoal.barrierMode)) {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = gpu.queueFamily;
    SAMPLE_CHECK(vkCreateCommandPool(gpu.device, &poolInfo, nullptr, &commandPool_));
    for (Slot& slot : slots_) {
        VkCommandBufferAllocateInfo allocation{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        allocation.commandPool = commandPool_;
        allocation.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        allocation.commandBufferCount = 1;
        SAMPLE_CHECK(vkAllocateCommandBuffers(gpu.device, &allocation, &slot.cmd));
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT; // the first wait on each slot returns at once
        SAMPLE_CHECK(vkCreateFence(gpu.device, &fenceInfo, nullptr, &slot.done));
        VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        SAMPLE_CHECK(vkCreateSemaphore(gpu.device, &semaphoreInfo, nullptr, &slot.acquired));
    }
    scene_ = createScenePass(gpu, kFramesInFlight);
    gbuffer_ = createGBuffer(gpu, extent);
}

Engine::~Engine() {
    vkDeviceWaitIdle(gpu_.device);
    destroyGBuffer(gpu_, gbuffer_);
    destroyScenePass(gpu_, scene_);
    for (Slot& slot : slots_) {
        vkDestroyFence(gpu_.device, slot.done, nullptr);
        vkDestroySemaphore(gpu_.device, slot.acquired, nullptr);
    }
    vkDestroyCommandPool(gpu_.device, commandPool_, nullptr); // frees the command buffers
    // charcoal_ is destroyed after this body, with the GPU idle.
}

VkCommandBuffer Engine::beginFrame(uint32_t frameIndex) {
    Slot& slot = slots_[frameIndex % kFramesInFlight];
    SAMPLE_CHECK(vkWaitForFences(gpu_.device, 1, &slot.done, VK_TRUE, UINT64_MAX));
    SAMPLE_CHECK(vkResetFences(gpu_.device, 1, &slot.done));
    SAMPLE_CHECK(vkResetCommandBuffer(slot.cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    SAMPLE_CHECK(vkBeginCommandBuffer(slot.cmd, &begin));
    return slot.cmd;
}

void Engine::recordFrame(uint32_t frameIndex, const FrameTarget& target) {
    uint32_t slot = frameIndex % kFramesInFlight;
    VkCommandBuffer cmd = slots_[slot].cmd;
    VkExtent2D size = extent();
    Camera camera = orbitCamera(frameIndex, float(size.width) / float(size.height));
    recordScenePass(cmd, scene_, gbuffer_, slot, camera);
    // Here the engine would record its lighting; for the frames that should look drawn, charcoal takes
    // its place and writes the target directly.
    recordCharcoalPass(charcoal_, charcoalSettings_, cmd, frameIndex, gbuffer_, camera, target);
    // And here the engine's UI would be drawn over the target.
}

void Engine::submitFrame(uint32_t frameIndex, VkSemaphore acquired, VkSemaphore rendered) {
    Slot& slot = slots_[frameIndex % kFramesInFlight];
    SAMPLE_CHECK(vkEndCommandBuffer(slot.cmd));
    VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    command.commandBuffer = slot.cmd;
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired;
    wait.stageMask = kAcquireWaitStage;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = rendered;
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = acquired ? 1 : 0;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &command;
    submit.signalSemaphoreInfoCount = rendered ? 1 : 0;
    submit.pSignalSemaphoreInfos = &signal;
    SAMPLE_CHECK(vkQueueSubmit2(gpu_.queue, 1, &submit, slot.done));
}

VkSemaphore Engine::acquireSemaphore(uint32_t frameIndex) const {
    return slots_[frameIndex % kFramesInFlight].acquired;
}

void runHeadless(const RunOptions& options, ValidationLog& log) {
    if (options.frames == 0) throw std::runtime_error("--frames must be at least 1 without --window");
    Gpu gpu;
    createInstance(gpu, {options.validate, &log, {}});
    createDevice(gpu, {VK_NULL_HANDLE, options.pushDescriptors});
    {
        Engine engine(gpu, options.extent, kHeadlessFormat, options.charcoal);
        Image output = createImage(gpu, options.extent, kHeadlessFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        // One readback buffer per frame in flight: frame N copies while frame N - 1 may still be running.
        VkDeviceSize bytes = VkDeviceSize(options.extent.width) * options.extent.height * 4;
        std::array<Buffer, kFramesInFlight> readback;
        for (Buffer& buffer : readback)
            buffer = createBuffer(gpu, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        FrameTarget target{output.image, output.view,    output.format,
                           output.usage, kAfterReadback, charcoal::imageStates::copySource};

        auto start = std::chrono::steady_clock::now();
        for (uint32_t frame = 0; frame < options.frames; ++frame) {
            VkCommandBuffer cmd = engine.beginFrame(frame);
            engine.recordFrame(frame, target);
            recordReadback(cmd, output, readback[frame % kFramesInFlight]);
            engine.submitFrame(frame);
        }
        SAMPLE_CHECK(vkDeviceWaitIdle(gpu.device));
        double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        writePng(options.output, readback[(options.frames - 1) % kFramesInFlight].mapped, options.extent);
        std::cout << "rendered " << options.frames << " frame(s) of " << options.extent.width << "x"
                  << options.extent.height << " on " << gpu.deviceName << " in " << ms << " ms; wrote "
                  << options.output << "\n";
        for (Buffer& buffer : readback)
            destroyBuffer(gpu, buffer);
        destroyImage(gpu, output);
    }
    destroyGpu(gpu);
}

#ifndef SAMPLE_HAS_GLFW
void runWindowed(const RunOptions&, ValidationLog&) {
    throw std::runtime_error(
        "--window: this build of the sample has no GLFW (install libglfw3-dev and reconfigure)");
}
#endif

} // namespace sample
