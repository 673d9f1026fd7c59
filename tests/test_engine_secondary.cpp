// Secondary command buffers and threads (docs/integration.md, "Threads and secondary command buffers"): an
// engine that records its passes on worker threads, each into a secondary command buffer from a command
// pool of that thread's, and executes them from the frame's primary. The pass opens its own rendering scope
// and records its own barriers, both allowed in a secondary that does not continue a render pass, and a
// Context shares nothing with another: two Contexts on two threads record at once, and each draws what
// the pass draws recorded into a primary. Under synchronization validation, through the public API.
#include "engine_frame.h"
#include "gpu_test.h"

#include "core/vk_check.h"

#include <array>
#include <optional>
#include <thread>

namespace charcoal::testing {
namespace {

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
