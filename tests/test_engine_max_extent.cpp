// Context::setMaxExtent: a window resized past the extent the Context was made for. The images sized by it
// are made again, larger or smaller, and the frames drawn then are a fresh Context's of that extent; a bad
// extent is refused by name and leaves the Context drawing as before. Under the validation layers, through
// the public API and the C one.
#include "charcoal/charcoal_c.h"
#include "engine_frame.h"
#include "gpu_test.h"

#include <cstring>
#include <vector>

namespace charcoal::testing {
namespace {

class EngineMaxExtent : public GpuTest {
protected:
    // One frame of the gradient G-buffer at `extent` (the engine's images made for it), its pixels.
    std::vector<uint8_t> draw(Context& context, VkExtent2D extent, uint32_t frameIndex) {
        EngineImage gbuffer = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, extent, kInputUsage);
        EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, extent, kOutputUsage);
        uploadTexels(device(), gbuffer, gradientGBufferTexels(extent));
        std::string refused;
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame = singleImageFrame(cmd, gbuffer, imageStates::copyDestination, output, extent);
            frame.frameIndex = frameIndex;
            refused = errorMessage([&] { context.record(frame); });
        });
        std::vector<uint8_t> pixels =
            refused.empty() ? readTexels(device(), output, 4) : std::vector<uint8_t>{};
        destroyEngineImage(device(), gbuffer);
        destroyEngineImage(device(), output);
        lastRefusal = refused;
        return pixels;
    }
    ContextCreateInfo infoFor(VkExtent2D maxExtent) {
        return contextInfoFor(device(), maxExtent, VK_FORMAT_R8G8B8A8_UNORM);
    }

    std::string lastRefusal;
};

TEST_F(EngineMaxExtent, AContextGrownOrShrunkDrawsWhatAFreshOneOfThatExtentDraws) {
    constexpr VkExtent2D kSmall{64, 48}, kLarge{96, 72}, kSmaller{40, 30};
    Context context(infoFor(kSmall));
    ASSERT_FALSE(draw(context, kSmall, 0).empty()) << lastRefusal;
    EXPECT_TRUE(draw(context, kLarge, 1).empty()) << "a frame past maxExtent was drawn";
    EXPECT_NE(lastRefusal.find("maxExtent"), std::string::npos) << lastRefusal;
    const MemoryReport before = context.memoryReport();

    context.setMaxExtent(kLarge);
    const MemoryReport grown = context.memoryReport();
    std::printf("device-local bytes: %.2f MB at 64x48, %.2f MB at 96x72\n",
                double(before.deviceLocalBytes) / 1e6, double(grown.deviceLocalBytes) / 1e6);
    EXPECT_GT(grown.deviceLocalBytes, before.deviceLocalBytes);
    EXPECT_EQ(grown.allocations, before.allocations) << "setMaxExtent made or lost an allocation";
    const std::vector<uint8_t> drawnLarge = draw(context, kLarge, 2);
    ASSERT_FALSE(drawnLarge.empty()) << lastRefusal;
    Context freshLarge(infoFor(kLarge));
    EXPECT_EQ(drawnLarge, draw(freshLarge, kLarge, 0)) << "the grown Context draws another picture";

    context.setMaxExtent(kSmaller);
    EXPECT_TRUE(draw(context, kSmall, 3).empty()) << "a frame past the new, smaller maxExtent was drawn";
    const std::vector<uint8_t> drawnSmaller = draw(context, kSmaller, 4);
    ASSERT_FALSE(drawnSmaller.empty()) << lastRefusal;
    Context freshSmaller(infoFor(kSmaller));
    EXPECT_EQ(drawnSmaller, draw(freshSmaller, kSmaller, 0)) << "the shrunk Context draws another picture";
}

TEST_F(EngineMaxExtent, ABadExtentIsRefusedByNameAndTheContextDrawsOn) {
    constexpr VkExtent2D kExtent{64, 48};
    Context context(infoFor(kExtent));
    const std::vector<uint8_t> first = draw(context, kExtent, 0);
    const std::string zero = errorMessage([&] { context.setMaxExtent({0, 48}); });
    EXPECT_NE(zero.find("setMaxExtent: the extent is 0x48"), std::string::npos) << zero;
    const uint32_t limit = device().device.limits.maxImageDimension2D;
    const std::string huge = errorMessage([&] { context.setMaxExtent({limit + 1, 8}); });
    EXPECT_NE(huge.find("exceeds the device's limit of " + std::to_string(limit)), std::string::npos) << huge;
    EXPECT_EQ(draw(context, kExtent, 1), first) << "a refused setMaxExtent changed the Context";
}

TEST_F(EngineMaxExtent, TheCInterfaceSetsTheMaxExtent) {
    charcoal_context_create_info info = cContextInfoFor(device(), {32, 24}, VK_FORMAT_R8G8B8A8_UNORM);
    charcoal_context context = nullptr;
    char message[256] = "";
    ASSERT_EQ(charcoal_context_create(&info, &context, message, sizeof message), CHARCOAL_SUCCESS) << message;
    charcoal_memory_report before{}, after{};
    ASSERT_EQ(charcoal_context_memory_report(context, &before), CHARCOAL_SUCCESS);
    EXPECT_EQ(charcoal_context_set_max_extent(context, {64, 48}), CHARCOAL_SUCCESS)
        << charcoal_context_last_error(context);
    ASSERT_EQ(charcoal_context_memory_report(context, &after), CHARCOAL_SUCCESS);
    EXPECT_GT(after.device_local_bytes, before.device_local_bytes);
    EXPECT_NE(charcoal_context_set_max_extent(context, {0, 0}), CHARCOAL_SUCCESS);
    EXPECT_NE(std::strstr(charcoal_context_last_error(context), "setMaxExtent"), nullptr);
    charcoal_context_destroy(context);
}

} // namespace
} // namespace charcoal::testing
