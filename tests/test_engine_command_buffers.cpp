// The command buffers the pass records into, as an engine handles them:
//   * a frame the engine abandons after record(): its command buffer freed, never submitted (an error of
//     the engine's own mid-frame, a swapchain lost). What that recording would have uploaded and baked
//     never ran, and Context::discardRecorded() makes the Context forget it;
//   * secondaries recorded on worker threads (docs/integration.md, "Threads and secondary command
//     buffers"), each from a command pool of that thread's, executed from the frame's primary. The pass
//     opens its own rendering scope and records its own barriers, both allowed in a secondary that does
//     not continue a render pass, and a Context shares nothing with another: two Contexts on two threads
//     record at once, and each draws what the pass draws recorded into a primary.
// Under synchronization validation, which checks every barrier's old layout against the image's real one
// at submit, through the public API.
#include "engine_frame.h"
#include "gpu_test.h"
#include "reference_charcoal.h"

#include "core/vk_check.h"

#include <array>
#include <cstring>
#include <optional>
#include <thread>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 48;
constexpr VkExtent2D kDroppedExtent{kSize, kSize};

class EngineDroppedFrames : public GpuTest {};

std::vector<uint8_t> bytesOf(const std::vector<float>& values) {
    std::vector<uint8_t> bytes(values.size() * sizeof(float));
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

struct Abandoned {};

TEST_F(EngineDroppedFrames, ARecordingNeverSubmittedIsForgottenByDiscardRecorded) {
    const render::HostGBuffer g = syntheticGBuffer(kSize, Params{}, true, 5);
    EngineImage images[2];
    for (int i = 0; i < 2; ++i) {
        images[i] = createEngineImage(device(), VK_FORMAT_R32G32B32A32_SFLOAT, kDroppedExtent, kInputUsage);
        uploadTexels(device(), images[i], bytesOf(i == 0 ? g.normalCoverage : g.intensityUv));
    }
    EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kDroppedExtent, kOutputUsage);
    auto frameOf = [&](VkCommandBuffer cmd, uint32_t index, const Params& params) {
        FrameInfo frame =
            singleImageFrame(cmd, images[0], imageStates::copyDestination, output, kDroppedExtent);
        frame.gbuffer.images[1] = asInput(images[1], imageStates::copyDestination);
        for (int i = 0; i < 2; ++i)
            frame.gbuffer.images[i].after = imageStates::copyDestination; // as they were
        frame.frameIndex = index;
        frame.params = params;
        return frame;
    };
    const ContextCreateInfo info = contextInfoFor(device(), kDroppedExtent, VK_FORMAT_R8G8B8A8_UNORM);
    // What a fresh Context draws of frame `index` with `params`.
    auto freshDrawing = [&](uint32_t index, const Params& params) {
        Context fresh(info);
        offline::submitAndWait(device(),
                               [&](VkCommandBuffer cmd) { fresh.record(frameOf(cmd, index, params)); });
        return readTexels(device(), output, 4);
    };
    auto abandon = [&](Context& context, uint32_t index, const Params& params) {
        EXPECT_THROW(
            offline::submitAndWait(
                device(),
                [&](VkCommandBuffer cmd) {
                    context.record(frameOf(cmd, index, params));
                    throw Abandoned{}; // the engine's own failure: the command buffer is freed unsubmitted
                }),
            Abandoned);
    };
    Params newSeed;
    newSeed.seed = 9;
    newSeed.paperRelief = 0.5f; // a paper to rebake too
    {
        // The very first frame dropped: its uploads, bakes and transitions out of the undefined layout
        // never ran. The same frame index is recorded again, which only the discard allows.
        Context context(info);
        abandon(context, 0, Params{});
        context.discardRecorded();
        offline::submitAndWait(device(),
                               [&](VkCommandBuffer cmd) { context.record(frameOf(cmd, 0, Params{})); });
        EXPECT_EQ(readTexels(device(), output, 4), freshDrawing(0, Params{}))
            << "after a dropped first frame";
    }
    {
        // A later frame dropped with a look change: the Context must not believe the new seed's textures
        // and paper are on the GPU.
        Context context(info);
        offline::submitAndWait(device(),
                               [&](VkCommandBuffer cmd) { context.record(frameOf(cmd, 0, Params{})); });
        abandon(context, 1, newSeed);
        context.discardRecorded();
        offline::submitAndWait(device(),
                               [&](VkCommandBuffer cmd) { context.record(frameOf(cmd, 1, newSeed)); });
        EXPECT_EQ(readTexels(device(), output, 4), freshDrawing(1, newSeed)) << "after a dropped look change";
    }
    for (EngineImage& image : images)
        destroyEngineImage(device(), image);
    destroyEngineImage(device(), output);
}

constexpr VkExtent2D kExtent{64, 48};

class EngineSecondary : public GpuTest {};

// A worker thread's command pool and the secondary command buffer it records into.
struct WorkerCommands {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer secondary = VK_NULL_HANDLE;
};

WorkerCommands createWorkerCommands(offline::HeadlessDevice& hd) {
    const core::DeviceFunctions& vk = hd.device.vk;
    WorkerCommands w;
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.queueFamilyIndex = hd.device.queueFamily;
    CHARCOAL_VK_CHECK(vk.vkCreateCommandPool(hd.device.device, &poolInfo, nullptr, &w.pool));
    VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocInfo.commandPool = w.pool;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_SECONDARY;
    allocInfo.commandBufferCount = 1;
    CHARCOAL_VK_CHECK(vk.vkAllocateCommandBuffers(hd.device.device, &allocInfo, &w.secondary));
    return w;
}

void destroyWorkerCommands(offline::HeadlessDevice& hd, WorkerCommands& w) {
    hd.device.vk.vkDestroyCommandPool(hd.device.device, w.pool, nullptr); // frees its command buffer
    w = {};
}

TEST_F(EngineSecondary, TwoContextsRecordingIntoSecondariesOnTwoThreadsDrawWhatAPrimaryDraws) {
    offline::HeadlessDevice& hd = device();
    const core::DeviceFunctions& vk = hd.device.vk;
    const auto executeCommands = reinterpret_cast<PFN_vkCmdExecuteCommands>(
        hd.device.vki.vkGetDeviceProcAddr(hd.device.device, "vkCmdExecuteCommands"));
    ASSERT_NE(executeCommands, nullptr);
    const std::vector<uint8_t> texels = gradientGBufferTexels(kExtent);
    EngineImage gbuffer = createEngineImage(hd, VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kInputUsage);
    std::array<EngineImage, 2> outputs{
        createEngineImage(hd, VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage),
        createEngineImage(hd, VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage)};
    const ContextCreateInfo info = contextInfoFor(hd, kExtent, VK_FORMAT_R8G8B8A8_UNORM);

    // The pass recorded into the primary, as every other test records it.
    std::vector<uint8_t> reference;
    {
        Context context(info);
        uploadTexels(hd, gbuffer, texels);
        offline::submitAndWait(hd, [&](VkCommandBuffer cmd) {
            context.record(singleImageFrame(cmd, gbuffer, imageStates::copyDestination, outputs[0], kExtent));
        });
        reference = readTexels(hd, outputs[0], 4);
    }

    // Two workers, each with its own Context, pool and secondary, recording at the same time. They read the
    // same G-buffer, executed in order: the first takes it from the upload, the second as the first leaves
    // it (InputImage::after, sampled).
    std::array<WorkerCommands, 2> workers{createWorkerCommands(hd), createWorkerCommands(hd)};
    {
        std::array<std::optional<Context>, 2> contexts;
        contexts[0].emplace(info);
        contexts[1].emplace(info);
        std::array<std::thread, 2> threads;
        for (size_t i = 0; i < 2; ++i)
            threads[i] = std::thread([&, i] {
                // Not continuing a render pass: the pass begins its own rendering scope in the secondary.
                VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
                VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
                begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
                begin.pInheritanceInfo = &inheritance;
                CHARCOAL_VK_CHECK(vk.vkBeginCommandBuffer(workers[i].secondary, &begin));
                const ImageState before =
                    i == 0 ? imageStates::copyDestination : imageStates::fragmentShaderSampled;
                contexts[i]->record(
                    singleImageFrame(workers[i].secondary, gbuffer, before, outputs[i], kExtent));
                CHARCOAL_VK_CHECK(vk.vkEndCommandBuffer(workers[i].secondary));
            });
        for (std::thread& t : threads)
            t.join();
        uploadTexels(hd, gbuffer, texels);
        offline::submitAndWait(hd, [&](VkCommandBuffer primary) {
            const std::array<VkCommandBuffer, 2> secondaries{workers[0].secondary, workers[1].secondary};
            executeCommands(primary, 2, secondaries.data());
        });
    }
    for (size_t i = 0; i < 2; ++i)
        EXPECT_EQ(readTexels(hd, outputs[i], 4), reference)
            << "the pass recorded into worker " << i << "'s secondary drew another picture";
    for (WorkerCommands& w : workers)
        destroyWorkerCommands(hd, w);
    for (EngineImage& output : outputs)
        destroyEngineImage(hd, output);
    destroyEngineImage(hd, gbuffer);
}

} // namespace
} // namespace charcoal::testing
