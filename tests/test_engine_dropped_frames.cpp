// A frame the engine abandons after record(): its command buffer freed, never submitted (an error of the
// engine's own mid-frame, a swapchain lost). What that recording would have uploaded and baked never ran,
// and Context::discardRecorded() makes the Context forget it. Under synchronization validation, which
// checks every barrier's old layout against the image's real one at submit.
#include "engine_frame.h"
#include "gpu_test.h"
#include "reference_charcoal.h"

#include <cstring>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 48;
constexpr VkExtent2D kExtent{kSize, kSize};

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
        images[i] = createEngineImage(device(), VK_FORMAT_R32G32B32A32_SFLOAT, kExtent, kInputUsage);
        uploadTexels(device(), images[i], bytesOf(i == 0 ? g.normalCoverage : g.intensityUv));
    }
    EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
    auto frameOf = [&](VkCommandBuffer cmd, uint32_t index, const Params& params) {
        FrameInfo frame = singleImageFrame(cmd, images[0], imageStates::copyDestination, output, kExtent);
        frame.gbuffer.images[1] = asInput(images[1], imageStates::copyDestination);
        for (int i = 0; i < 2; ++i)
            frame.gbuffer.images[i].after = imageStates::copyDestination; // as they were
        frame.frameIndex = index;
        frame.params = params;
        return frame;
    };
    const ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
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

} // namespace
} // namespace charcoal::testing
