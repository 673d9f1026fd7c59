// HDR output: with FrameInfo::paperWhiteNits an RGBA16F target gets scRGB (1.0 = 80 nits), so bare white
// paper reads paperWhiteNits / 80; without it the same target reads the SDR 1.0; and a paper white for a
// target that cannot hold it is refused by name. Under synchronization validation.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{16, 16};
constexpr VkImageUsageFlags kInputUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
constexpr VkImageUsageFlags kOutputUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

class HdrOutput : public GpuTest {
protected:
    // The smallest and largest red of a picture of bare paper (nothing covered), on a flat page so every
    // pixel is the paper colour itself.
    std::pair<float, float> bareRedRange(float paperWhiteNits) {
        EngineImage gbuffer =
            createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kInputUsage);
        uploadTexels(device(), gbuffer, std::vector<uint8_t>(kExtent.width * kExtent.height * 8, 0));
        EngineImage output =
            createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kOutputUsage);
        {
            Context context(contextInfoFor(device(), kExtent, VK_FORMAT_R16G16B16A16_SFLOAT));
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                FrameInfo f;
                f.commandBuffer = cmd;
                f.gbuffer.images[0] = f.gbuffer.images[1] = asInput(gbuffer, imageStates::copyDestination);
                f.output = {output.image.image, output.image.view,    output.image.format,
                            output.usage,       imageStates::discard, imageStates::copySource};
                f.extent = kExtent;
                f.params.paperRelief = 0.0f; // a flat page: bare paper is exactly paperColor
                f.paperWhiteNits = paperWhiteNits;
                context.record(f);
            });
        }
        std::vector<uint8_t> texels = readTexels(device(), output, 8);
        float lowest = 1e9f, highest = -1e9f;
        for (size_t p = 0; p < texels.size() / 8; ++p) {
            uint16_t h;
            std::memcpy(&h, &texels[p * 8], 2);
            float red = glm::unpackHalf1x16(h);
            lowest = std::min(lowest, red), highest = std::max(highest, red);
        }
        destroyEngineImage(device(), gbuffer);
        destroyEngineImage(device(), output);
        return {lowest, highest};
    }
};

TEST_F(HdrOutput, PaperWhite203NitsReadsBack203Over80InScRgb) {
    auto [low, high] = bareRedRange(203.0f);
    // 203 / 80 = 2.5375; half floats near 2.5 are 1/512 apart.
    EXPECT_NEAR(low, 203.0f / 80.0f, 1.0f / 512.0f);
    EXPECT_NEAR(high, 203.0f / 80.0f, 1.0f / 512.0f);
    auto [sdrLow, sdrHigh] = bareRedRange(0.0f);
    EXPECT_EQ(sdrLow, 1.0f) << "SDR bare paper is exactly 1";
    EXPECT_EQ(sdrHigh, 1.0f);
}

TEST_F(HdrOutput, APaperWhiteForAnSdrTargetIsRefusedByName) {
    EngineImage gbuffer = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kInputUsage);
    EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
    Context context(contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM));
    std::string unorm, negative;
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
        FrameInfo f;
        f.commandBuffer = cmd;
        f.gbuffer.images[0] = f.gbuffer.images[1] = asInput(gbuffer, imageStates::discard);
        f.output = {output.image.image, output.image.view,    output.image.format,
                    output.usage,       imageStates::discard, imageStates::copySource};
        f.extent = kExtent;
        f.paperWhiteNits = 203.0f;
        unorm = errorOf([&] { context.record(f); });
        f.paperWhiteNits = -1.0f;
        negative = errorOf([&] { context.record(f); });
    });
    EXPECT_NE(
        unorm.find("FrameInfo::paperWhiteNits is set but the Context's outputFormat is "
                   "VK_FORMAT_R8G8B8A8_UNORM: a paper white in nits needs an R16G16B16A16_SFLOAT (scRGB) "
                   "target"),
        std::string::npos)
        << unorm;
    EXPECT_NE(negative.find("FrameInfo::paperWhiteNits is -1"), std::string::npos) << negative;
    destroyEngineImage(device(), gbuffer);
    destroyEngineImage(device(), output);
}

} // namespace
} // namespace charcoal::testing
