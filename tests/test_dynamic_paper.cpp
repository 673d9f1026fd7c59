// Dynamic paper (FrameInfo::paperOffset, Cunzi et al. 2003): the page slides with the scene by the offset
// the caller gives, so a whole-pixel offset shows exactly the same page that many pixels over, a sub-pixel
// one moves it smoothly, and an offset that is not a number is refused by name. Under synchronization
// validation, on bare paper (nothing covered), where every pixel is the page.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"
#include "hdr_render.h"

#include <cmath>
#include <limits>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr HdrTarget kUnorm8{VK_FORMAT_R8G8B8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR, 4};

class DynamicPaper : public GpuTest {
protected:
    // A page whose texels are about a pixel each (the largest tile), in high relief, so the small picture
    // shows its grain rather than its average.
    static Params coarsePaper() {
        Params params;
        params.paperScale = 0.05f;
        params.paperRelief = 2.0f;
        return params;
    }
    std::vector<uint8_t> page(Vec2 offset) {
        return drawForHdr(device(), std::vector<HdrTexel>(kHdrExtent.width * kHdrExtent.height), kUnorm8,
                          coarsePaper(), 0.0f, [&](FrameInfo& f) { f.paperOffset = offset; });
    }
    static int red(const std::vector<uint8_t>& texels, uint32_t x, uint32_t y) {
        return texels[(size_t(y) * kHdrExtent.width + x) * 4];
    }
    // Mean |a - b| of the red channel over the pixels both show of the page (x >= 1).
    static double meanDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
        double sum = 0;
        for (uint32_t y = 0; y < kHdrExtent.height; ++y)
            for (uint32_t x = 1; x < kHdrExtent.width; ++x)
                sum += std::abs(red(a, x, y) - red(b, x, y));
        return sum / double(kHdrExtent.height * (kHdrExtent.width - 1));
    }
};

TEST_F(DynamicPaper, AWholePixelOffsetShowsThePageExactlyThatFarOver) {
    const std::vector<uint8_t> still = page({0, 0}), slid = page({3, 2});
    size_t varied = 0;
    for (uint32_t y = 2; y < kHdrExtent.height; ++y)
        for (uint32_t x = 3; x < kHdrExtent.width; ++x) {
            ASSERT_EQ(red(slid, x, y), red(still, x - 3, y - 2)) << "pixel " << x << "," << y;
            varied += red(still, x, y) != red(still, x - 3, y - 2);
        }
    EXPECT_GT(varied, 10u) << "the page has relief, so a wrong shift would show";
}

TEST_F(DynamicPaper, ASubPixelOffsetMovesThePageSmoothly) {
    const std::vector<uint8_t> still = page({0, 0}), half = page({0.5f, 0}), whole = page({1, 0});
    const double toHalf = meanDifference(still, half), toWhole = meanDifference(still, whole);
    std::printf("mean change of the page: %.2f/255 at half a pixel, %.2f/255 at one\n", toHalf, toWhole);
    EXPECT_GT(toHalf, 0.0) << "half a pixel moves the page";
    EXPECT_LT(toHalf, toWhole) << "and by less than a whole one";
}

TEST_F(DynamicPaper, AnOffsetThatIsNotANumberIsRefusedByName) {
    constexpr VkImageUsageFlags kOutputUsage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    EngineImage gbuffer =
        createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kHdrExtent, VK_IMAGE_USAGE_SAMPLED_BIT);
    EngineImage output = createEngineImage(device(), kUnorm8.format, kHdrExtent, kOutputUsage);
    {
        Context context(contextInfoFor(device(), kHdrExtent, kUnorm8.format));
        uint32_t frameIndex = 0;
        for (float bad :
             {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 4e6f})
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                FrameInfo f = singleImageFrame(cmd, gbuffer, imageStates::discard, output, kHdrExtent);
                f.frameIndex = frameIndex++;
                f.paperOffset = {0.0f, bad};
                const std::string message = errorOf([&] { context.record(f); });
                EXPECT_NE(message.find("FrameInfo::paperOffset"), std::string::npos) << message;
                EXPECT_NE(message.find("finite, within"), std::string::npos) << message;
            });
    }
    destroyEngineImage(device(), gbuffer);
    destroyEngineImage(device(), output);
}

} // namespace
} // namespace charcoal::testing
