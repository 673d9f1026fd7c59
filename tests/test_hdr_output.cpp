// HDR output, scRGB and the refusals: with FrameInfo::paperWhiteNits an RGBA16F target gets scRGB (1.0 = 80
// nits), so bare white paper reads paperWhiteNits / 80; without it the same target reads the SDR 1.0; and a
// paper white, or an output colour space, that the target cannot hold is refused by name. Under
// synchronization validation. HDR10's PQ values are test_hdr10_output.cpp's.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"
#include "hdr_render.h"

#include <algorithm>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

class HdrOutput : public GpuTest {
protected:
    // The smallest and largest red of a picture of bare paper (nothing covered), on a flat page so every
    // pixel is the paper colour itself.
    std::pair<float, float> bareRedRange(float paperWhiteNits, VkColorSpaceKHR colorSpace) {
        Params params;
        params.paperRelief = 0.0f; // a flat page: bare paper is exactly paperColor, here white
        params.paperColor = kArticlePaperColor;
        std::vector<uint8_t> texels =
            drawForHdr(device(), std::vector<HdrTexel>(kHdrExtent.width * kHdrExtent.height),
                       {VK_FORMAT_R16G16B16A16_SFLOAT, colorSpace, 8}, params, paperWhiteNits);
        float lowest = 1e9f, highest = -1e9f;
        for (size_t p = 0; p < texels.size() / 8; ++p) {
            float red = halfTexel(texels, p).r;
            lowest = std::min(lowest, red), highest = std::max(highest, red);
        }
        return {lowest, highest};
    }

    // What record() says about a frame of bare paper into a target of `format`, drawn by a Context created
    // for that format and `colorSpace`.
    std::string recordError(VkFormat format, VkColorSpaceKHR colorSpace, float paperWhiteNits,
                            OutputLayer layer = OutputLayer::Drawing) {
        EngineImage gbuffer = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kHdrExtent,
                                                VK_IMAGE_USAGE_SAMPLED_BIT);
        EngineImage output = createEngineImage(device(), format, kHdrExtent, kOutputUsage);
        ContextCreateInfo info = contextInfoFor(device(), kHdrExtent, format);
        info.outputColorSpace = colorSpace;
        Context context(info);
        std::string message;
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo f = singleImageFrame(cmd, gbuffer, imageStates::discard, output, kHdrExtent);
            f.paperWhiteNits = paperWhiteNits;
            f.params.layer = layer;
            message = errorOf([&] { context.record(f); });
        });
        destroyEngineImage(device(), gbuffer);
        destroyEngineImage(device(), output);
        return message;
    }

    std::string createError(VkFormat format, VkColorSpaceKHR colorSpace) {
        ContextCreateInfo info = contextInfoFor(device(), kHdrExtent, format);
        info.outputColorSpace = colorSpace;
        return errorOf([&] { Context context(info); });
    }
};

TEST_F(HdrOutput, PaperWhite203NitsReadsBack203Over80InScRgb) {
    // The default colour space with a float target, as before outputColorSpace existed, and scRGB by name.
    for (VkColorSpaceKHR space :
         {VK_COLOR_SPACE_SRGB_NONLINEAR_KHR, VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT}) {
        auto [low, high] = bareRedRange(203.0f, space);
        // 203 / 80 = 2.5375; half floats near 2.5 are 1/512 apart.
        EXPECT_NEAR(low, 203.0f / 80.0f, 1.0f / 512.0f) << space;
        EXPECT_NEAR(high, 203.0f / 80.0f, 1.0f / 512.0f) << space;
    }
    auto [sdrLow, sdrHigh] = bareRedRange(0.0f, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR);
    EXPECT_EQ(sdrLow, 1.0f) << "SDR bare paper is exactly 1";
    EXPECT_EQ(sdrHigh, 1.0f);
}

// The ink layer on scRGB is at the paper white's scale too: a compositor lays it over an scRGB paper, so
// with 203 nits every premultiplied colour is 203 / 80 of the SDR layer's.
TEST_F(HdrOutput, AnInkLayerOnScRgbIsAtThePaperWhitesScale) {
    std::vector<HdrTexel> gbuffer(kHdrExtent.width * kHdrExtent.height);
    for (size_t p = 0; p < gbuffer.size(); ++p)
        if (p % kHdrExtent.width < kHdrExtent.width / 2)
            gbuffer[p] = {1.0f, 0.25f, float(p % 7) * 0.13f, float(p / 7) * 0.11f};
    Params params;
    params.layer = OutputLayer::InkLinear;
    params.inkColor = {0.35f, 0.25f, 0.2f};
    const HdrTarget target{VK_FORMAT_R16G16B16A16_SFLOAT, VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT, 8};
    const std::vector<uint8_t> sdr = drawForHdr(device(), gbuffer, target, params, 0.0f);
    const std::vector<uint8_t> hdr = drawForHdr(device(), gbuffer, target, params, 203.0f);
    size_t inked = 0;
    for (size_t p = 0; p < gbuffer.size(); ++p) {
        const Rgb a = halfTexel(sdr, p), b = halfTexel(hdr, p);
        inked += a.r > 0.0f;
        // Half floats: a relative step of 2^-11 in each, and the scale's.
        EXPECT_NEAR(b.r, a.r * 203.0f / 80.0f, 2e-3f * b.r + 1e-6f) << "pixel " << p;
        EXPECT_NEAR(b.g, a.g * 203.0f / 80.0f, 2e-3f * b.g + 1e-6f) << "pixel " << p;
        EXPECT_NEAR(b.b, a.b * 203.0f / 80.0f, 2e-3f * b.b + 1e-6f) << "pixel " << p;
    }
    EXPECT_GT(inked, gbuffer.size() / 4) << "the covered half carries ink";
}

TEST_F(HdrOutput, APaperWhiteForAnSdrTargetIsRefusedByName) {
    const std::string unorm =
        recordError(VK_FORMAT_R8G8B8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR, 203.0f);
    EXPECT_NE(
        unorm.find("FrameInfo::paperWhiteNits is set but the Context's outputFormat is "
                   "VK_FORMAT_R8G8B8A8_UNORM: a paper white in nits needs an R16G16B16A16_SFLOAT (scRGB) "
                   "target, or A2B10G10R10_UNORM_PACK32 with ContextCreateInfo::outputColorSpace "
                   "VK_COLOR_SPACE_HDR10_ST2084_EXT"),
        std::string::npos)
        << unorm;
    // An A2B10G10R10 target not declared HDR10 is SDR: the message says how to declare it.
    const std::string sdr10 =
        recordError(VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR, 203.0f);
    EXPECT_NE(sdr10.find("outputFormat is VK_FORMAT_A2B10G10R10_UNORM_PACK32: a paper white in nits needs"),
              std::string::npos)
        << sdr10;
    const std::string negative =
        recordError(VK_FORMAT_R16G16B16A16_SFLOAT, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR, -1.0f);
    EXPECT_NE(negative.find("FrameInfo::paperWhiteNits is -1"), std::string::npos) << negative;
}

TEST_F(HdrOutput, HdrTenWithoutAPaperWhiteOrWithAnInkLayerIsRefusedByName) {
    const std::string zero =
        recordError(VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_HDR10_ST2084_EXT, 0.0f);
    EXPECT_NE(zero.find("FrameInfo::paperWhiteNits is 0 but the Context's outputColorSpace is "
                        "VK_COLOR_SPACE_HDR10_ST2084_EXT: PQ encodes absolute luminance"),
              std::string::npos)
        << zero;
    const std::string ink = recordError(VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_HDR10_ST2084_EXT,
                                        203.0f, OutputLayer::Ink);
    EXPECT_NE(ink.find("FrameInfo::params.layer is an ink layer but the Context's outputColorSpace is "
                       "VK_COLOR_SPACE_HDR10_ST2084_EXT"),
              std::string::npos)
        << ink;
}

TEST_F(HdrOutput, AColourSpaceTheFormatCannotCarryIsRefusedByName) {
    const std::string pq8 = createError(VK_FORMAT_R8G8B8A8_UNORM, VK_COLOR_SPACE_HDR10_ST2084_EXT);
    EXPECT_NE(
        pq8.find("ContextCreateInfo::outputColorSpace VK_COLOR_SPACE_HDR10_ST2084_EXT needs outputFormat "
                 "VK_FORMAT_A2B10G10R10_UNORM_PACK32 (HDR10 is 10-bit PQ code values; fewer bits band "
                 "visibly), but outputFormat is VK_FORMAT_R8G8B8A8_UNORM"),
        std::string::npos)
        << pq8;
    const std::string pqFloat = createError(VK_FORMAT_R16G16B16A16_SFLOAT, VK_COLOR_SPACE_HDR10_ST2084_EXT);
    EXPECT_NE(pqFloat.find("but outputFormat is VK_FORMAT_R16G16B16A16_SFLOAT"), std::string::npos)
        << pqFloat;
    const std::string scRgb10 =
        createError(VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT);
    EXPECT_NE(
        scRgb10.find("ContextCreateInfo::outputColorSpace VK_COLOR_SPACE_EXTENDED_SRGB_LINEAR_EXT needs "
                     "outputFormat VK_FORMAT_R16G16B16A16_SFLOAT"),
        std::string::npos)
        << scRgb10;
    const std::string p3 =
        createError(VK_FORMAT_R16G16B16A16_SFLOAT, VK_COLOR_SPACE_DISPLAY_P3_NONLINEAR_EXT);
    EXPECT_NE(p3.find("ContextCreateInfo::outputColorSpace is VkColorSpaceKHR 1000104001: the pass writes "
                      "VK_COLOR_SPACE_SRGB_NONLINEAR_KHR (SDR)"),
              std::string::npos)
        << p3;
}

} // namespace
} // namespace charcoal::testing
