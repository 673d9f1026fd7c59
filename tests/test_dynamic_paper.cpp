// Dynamic paper (FrameInfo::paperMotion, Cunzi et al. 2003): the page slides, magnifies and turns with the
// scene as the caller says. A whole-pixel offset shows exactly the same page that many pixels over and a
// sub-pixel one moves it smoothly; a zoom magnifies the page about its fixed point while its tooth keeps its
// size on screen, continuously across the octaves of the fractal page; a quarter turn turns it; values out
// of range are refused by name. Under synchronization validation, on bare paper (nothing covered), where
// every pixel is the page.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"
#include "hdr_render.h"
#include "offline/render/offline_renderer.h"
#include "pearson.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr HdrTarget kUnorm8{VK_FORMAT_R8G8B8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR, 4};

class DynamicPaper : public GpuTest {
protected:
    // A page whose texels are about a pixel each (the largest tile), in high relief and embossed (its lit
    // relief shown, not the default flat page), so the small picture shows its grain rather than its
    // average.
    static Params coarsePaper() {
        Params params;
        params.paperScale = 0.05f;
        params.paperRelief = 2.0f;
        params.paperEmboss = 1.0f;
        return params;
    }
    std::vector<uint8_t> page(Vec2 offset) {
        return drawForHdr(device(), std::vector<HdrTexel>(kHdrExtent.width * kHdrExtent.height), kUnorm8,
                          coarsePaper(), 0.0f, [&](FrameInfo& f) { f.paperMotion.offset = offset; });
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

TEST_F(DynamicPaper, MotionsOutOfRangeAreRefusedByName) {
    EngineImage gbuffer =
        createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kHdrExtent, VK_IMAGE_USAGE_SAMPLED_BIT);
    EngineImage output = createEngineImage(device(), kUnorm8.format, kHdrExtent, kOutputUsage);
    {
        Context context(contextInfoFor(device(), kHdrExtent, kUnorm8.format));
        uint32_t frameIndex = 0;
        constexpr float nan = std::numeric_limits<float>::quiet_NaN();
        constexpr float inf = std::numeric_limits<float>::infinity();
        struct Bad {
            PaperMotion motion;
            const char* field;
            const char* expected;
        };
        const Bad cases[] = {
            {{{0.0f, nan}, 1.0f, 0.0f}, "paperMotion.offset", "finite, within"},
            {{{inf, 0.0f}, 1.0f, 0.0f}, "paperMotion.offset", "finite, within"},
            {{{0.0f, 4e6f}, 1.0f, 0.0f}, "paperMotion.offset", "finite, within"},
            {{{0.0f, 0.0f}, 0.0f, 0.0f}, "paperMotion.zoom", "magnification within"},
            {{{0.0f, 0.0f}, -2.0f, 0.0f}, "paperMotion.zoom", "magnification within"},
            {{{0.0f, 0.0f}, nan, 0.0f}, "paperMotion.zoom", "magnification within"},
            {{{0.0f, 0.0f}, 2e6f, 0.0f}, "paperMotion.zoom", "magnification within"},
            {{{0.0f, 0.0f}, 1.0f, nan}, "paperMotion.roll", "finite angle"},
            {{{0.0f, 0.0f}, 1.0f, -inf}, "paperMotion.roll", "finite angle"},
            {{{0.0f, 0.0f}, 1.0f, 2000.0f}, "paperMotion.roll", "finite angle"},
        };
        for (const Bad& bad : cases)
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                FrameInfo f = singleImageFrame(cmd, gbuffer, imageStates::discard, output, kHdrExtent);
                f.frameIndex = frameIndex++;
                f.paperMotion = bad.motion;
                const std::string message = errorOf([&] { context.record(f); });
                EXPECT_NE(message.find(std::string("FrameInfo::") + bad.field), std::string::npos) << message;
                EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
            });
    }
    destroyEngineImage(device(), gbuffer);
    destroyEngineImage(device(), output);
}

// The page magnified and turned, on a larger bare picture through the offline renderer (the path
// `charcoal composite --dynamic-paper` takes): a grey page whose texels are two pixels, in high relief, so
// 8 bits show its tooth.
class PaperZoomAndRoll : public GpuTest {
protected:
    static constexpr uint32_t kSize = 128;

    static Params greyPage() {
        Params params;
        params.paperScale = float(kSize) / 1024.0f; // the 512-texel tile over 8 image heights: 2 px a texel
        params.paperRelief = 2.0f;
        params.paperEmboss = 1.0f; // the lit relief shown: the default page is flat
        params.paperColor = {0.6f, 0.6f, 0.6f};
        return params;
    }
    std::vector<uint8_t> page(const PaperMotion& motion, const Params& params = greyPage()) {
        if (!renderer_)
            renderer_ = std::make_unique<render::OfflineRenderer>(device(), VkExtent2D{kSize, kSize},
                                                                  render::OutputEncoding::Srgb8);
        render::HostGBuffer bare;
        bare.width = bare.height = kSize;
        bare.normalCoverage.assign(size_t(kSize) * kSize * 4, 0.0f);
        bare.intensityUv.assign(size_t(kSize) * kSize * 4, 0.0f);
        return renderer_->renderGBuffer(bare, params, motion).rgba8;
    }
    static double grey(const std::vector<uint8_t>& image, uint32_t x, uint32_t y) {
        return image[(size_t(y) * kSize + x) * 4];
    }
    // The image's grey at a point (pixel centres at + 0.5), bilinear.
    static double sample(const std::vector<uint8_t>& image, double x, double y) {
        const double fx = x - 0.5, fy = y - 0.5;
        const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        const double tx = fx - x0, ty = fy - y0;
        auto at = [&](int i, int j) {
            return grey(image, uint32_t(std::clamp(i, 0, int(kSize) - 1)),
                        uint32_t(std::clamp(j, 0, int(kSize) - 1)));
        };
        return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) +
               ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
    }
    // The tooth's contrast at the scale of a pixel: the mean |difference| of horizontal neighbours.
    static double neighbourContrast(const std::vector<uint8_t>& image) {
        double sum = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 1; x < kSize; ++x)
                sum += std::abs(grey(image, x, y) - grey(image, x - 1, y));
        return sum / double(kSize * (kSize - 1));
    }
    static double meanDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
        double sum = 0;
        for (size_t i = 0; i < a.size(); i += 4)
            sum += std::abs(int(a[i]) - int(b[i]));
        return sum / double(a.size() / 4);
    }
    // Pearson correlation of `image` with `expected(x, y)` over the pixels farther than `inner` from the
    // point `fixed` (where a page that did not zoom would be as far off as it gets).
    template <typename Expected>
    static double correlation(const std::vector<uint8_t>& image, Expected expected, glm::dvec2 fixed,
                              double inner) {
        std::vector<double> shown, wanted;
        for (uint32_t y = 4; y + 4 < kSize; ++y)
            for (uint32_t x = 4; x + 4 < kSize; ++x) {
                if (glm::length(glm::dvec2(x + 0.5, y + 0.5) - fixed) < inner) continue;
                shown.push_back(grey(image, x, y));
                wanted.push_back(expected(x + 0.5, y + 0.5));
            }
        return pearson(shown, wanted);
    }

private:
    std::unique_ptr<render::OfflineRenderer> renderer_;
};

TEST_F(PaperZoomAndRoll, AZoomMagnifiesThePageAboutItsFixedPoint) {
    const std::vector<uint8_t> still = page({});
    constexpr double kZoom = 1.25;
    const glm::dvec2 offset(10, -6), fixed = glm::dvec2(kSize / 2.0) + offset;
    const std::vector<uint8_t> zoomed = page({{float(offset.x), float(offset.y)}, float(kZoom), 0.0f});
    // What a page magnified about the fixed point shows: the unmoved page at the point that came there.
    const double magnified = correlation(
        zoomed,
        [&](double x, double y) {
            const glm::dvec2 from = glm::dvec2(kSize / 2.0) + (glm::dvec2(x, y) - fixed) / kZoom;
            return sample(still, from.x, from.y);
        },
        fixed, 24.0);
    // A page that only slid, and one that did not move at all.
    const double slid = correlation(
        zoomed, [&](double x, double y) { return sample(still, x - offset.x, y - offset.y); }, fixed, 24.0);
    std::printf("zoom %.2f about (%.0f, %.0f): correlation %.2f with the magnified page, %.2f with the slid "
                "one\n",
                kZoom, fixed.x, fixed.y, magnified, slid);
    EXPECT_GT(magnified, 0.6);
    EXPECT_LT(slid, 0.3);
}

TEST_F(PaperZoomAndRoll, TheToothKeepsItsSizeOnScreenAtAnyZoom) {
    const double base = neighbourContrast(page({}));
    for (float zoom : {0.3f, 0.7f, 1.5f, 2.5f, 8.0f, 100.0f}) {
        const double contrast = neighbourContrast(page({{0, 0}, zoom, 0.0f}));
        std::printf("zoom %6.2f: neighbour contrast %.2f/255 (unzoomed %.2f)\n", double(zoom), contrast,
                    base);
        // A page only magnified 8x would have an eighth of it; only shrunk, it would average to grey.
        EXPECT_GT(contrast, 0.75 * base) << "zoom " << zoom;
        EXPECT_LT(contrast, 1.33 * base) << "zoom " << zoom;
    }
}

TEST_F(PaperZoomAndRoll, AZoomIsContinuousAcrossTheOctaves) {
    const std::vector<uint8_t> justBelow = page({{0, 0}, 1.996f, 0.0f}), atTwo = page({{0, 0}, 2.0f, 0.0f});
    const double across = meanDifference(justBelow, atTwo), apart = meanDifference(page({}), atTwo);
    std::printf("mean change: %.3f/255 from zoom 1.996 to 2 (an octave's boundary), %.2f/255 from 1 to 2\n",
                across, apart);
    EXPECT_LT(across, 0.1 * apart);
}

TEST_F(PaperZoomAndRoll, AQuarterTurnTurnsThePageClockwise) {
    Params params = greyPage();
    params.paperLight = {0.0f, 0.0f, 1.0f}; // lit straight on: the shade does not depend on which way is up
    const std::vector<uint8_t> still = page({}, params);
    const std::vector<uint8_t> turned = page({{0, 0}, 1.0f, 1.5707963f}, params);
    int largest = 0;
    size_t varied = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            // Clockwise: what was at the top right is at the bottom right.
            const int expected = int(grey(still, y, kSize - 1 - x));
            largest = std::max(largest, std::abs(int(grey(turned, x, y)) - expected));
            varied += grey(still, x, y) != expected;
        }
    EXPECT_LE(largest, 1);
    EXPECT_GT(varied, kSize * kSize / 4) << "the page has relief, so a wrong turn would show";
}

// The relief turns with the page: a turned page lit from L shades as the unturned one lit from L turned
// the other way, (-L.y, L.x) in the paper's y-up axes for a quarter turn clockwise on the screen.
TEST_F(PaperZoomAndRoll, AQuarterTurnTurnsTheReliefWithThePage) {
    Params lit = greyPage(), counterLit = greyPage();
    lit.paperLight = {-0.5f, 0.4f, 1.0f};
    counterLit.paperLight = {-0.4f, -0.5f, 1.0f};
    const std::vector<uint8_t> turned = page({{0, 0}, 1.0f, 1.5707963f}, lit);
    const std::vector<uint8_t> still = page({}, counterLit), stillSameLight = page({}, lit);
    int largest = 0, largestSameLight = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const int shown = int(grey(turned, x, y));
            largest = std::max(largest, std::abs(shown - int(grey(still, y, kSize - 1 - x))));
            largestSameLight =
                std::max(largestSameLight, std::abs(shown - int(grey(stillSameLight, y, kSize - 1 - x))));
        }
    EXPECT_LE(largest, 1);
    EXPECT_GT(largestSameLight, 8) << "a relief that did not turn would be lit as the unturned page is";
}
} // namespace
} // namespace charcoal::testing
