// HDR10 output: a Context whose outputColorSpace is VK_COLOR_SPACE_HDR10_ST2084_EXT writes into its
// A2B10G10R10 target the PQ code values of BT.2020 colour at absolute luminance, bare white paper at
// FrameInfo::paperWhiteNits. The expected codes come from shaders/shared/output_encoding.h, the maths the
// shader itself compiles, checked first against the standards' own numbers. Under synchronization validation.
#include "drawing_params.h"
#include "gpu_test.h"
#include "hdr_render.h"

#include "shaders/shared/output_encoding.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace charcoal::testing {
namespace {

using shader::hdr10FromLinearRec709;
using shader::pqInverseEotf;

constexpr float kPaperWhite = 203.0f; // ITU-R BT.2408's reference white
constexpr HdrTarget kHdr10{VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_COLOR_SPACE_HDR10_ST2084_EXT, 4};

// The 10-bit code of a PQ value in [0, 1], as a UNORM attachment stores it (round to nearest).
uint32_t code10(float pq) {
    return uint32_t(std::lround(pq * 1023.0f));
}

float pqOfNits(float nits) {
    return pqInverseEotf(shader::vec3(nits)).x;
}

TEST(Hdr10Maths, PqAndTheBt2020MatrixAgreeWithTheStandards) {
    EXPECT_FLOAT_EQ(pqOfNits(10000.0f), 1.0f) << "PQ's peak";
    EXPECT_LT(pqOfNits(0.0f), 1e-6f) << "c1^m2: black is code 0";
    EXPECT_NEAR(pqOfNits(100.0f), 0.5081f, 1e-4f) << "ST 2084's table: 100 nits";
    EXPECT_NEAR(pqOfNits(203.0f), 0.5806f, 1e-4f) << "BT.2408: reference white at 58% PQ";
    EXPECT_EQ(code10(pqOfNits(203.0f)), 594u);
    // White stays white; BT.709's red primary is inside BT.2020 (BT.2087's first column).
    const shader::vec3 white = shader::rec709ToRec2020() * shader::vec3(1.0f);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(white[c], 1.0f, 1e-6f) << "channel " << c;
    const shader::vec3 red = shader::rec709ToRec2020() * shader::vec3(1.0f, 0.0f, 0.0f);
    const float bt2087Red[3] = {0.6274f, 0.0691f, 0.0164f};
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(red[c], bt2087Red[c], 1e-4f) << "channel " << c;
}

class Hdr10Output : public GpuTest {
protected:
    static std::vector<HdrTexel> uniform(HdrTexel texel) {
        return std::vector<HdrTexel>(kHdrExtent.width * kHdrExtent.height, texel);
    }
};

TEST_F(Hdr10Output, BareWhitePaperReadsThePqCodeOfThePaperWhite) {
    Params params;
    params.paperRelief = 0.0f; // a flat page: bare paper is exactly paperColor, here white
    params.paperColor = kArticlePaperColor;
    std::vector<uint8_t> texels = drawForHdr(device(), uniform({}), kHdr10, params, kPaperWhite);
    const uint32_t expected = code10(pqOfNits(kPaperWhite)); // 0.5806 of 1023: 594
    for (size_t p = 0; p < texels.size() / 4; ++p) {
        Codes10 c = codes10Texel(texels, p);
        ASSERT_NEAR(c.r, expected, 1) << "pixel " << p;
        ASSERT_NEAR(c.g, expected, 1) << "pixel " << p;
        ASSERT_NEAR(c.b, expected, 1) << "pixel " << p;
    }
}

TEST_F(Hdr10Output, FullBlackInkReadsThePqCodeOfZeroNits) {
    // Covered, unlit, no ambient and no smudge towards the grain: the tone is 0, the colour the ink, black.
    // The intensity as lit (a uniform frame's own key would draw it as its lights) and no tooth (whose
    // specks of paper break a drawing's darks).
    Params params = asLit();
    params.tooth = 0.0f;
    params.ambient = 0.0f;
    params.ratio = 0.0f;
    params.abstraction = 0.0f;
    std::vector<uint8_t> texels =
        drawForHdr(device(), uniform({1.0f, 0.0f, 0.3f, 0.7f}), kHdr10, params, kPaperWhite);
    const uint32_t expected = code10(hdr10FromLinearRec709(shader::vec3(0.0f), kPaperWhite).x); // 0
    for (size_t p = 0; p < texels.size() / 4; ++p) {
        Codes10 c = codes10Texel(texels, p);
        ASSERT_EQ(c.r, expected) << "pixel " << p;
        ASSERT_EQ(c.g, expected) << "pixel " << p;
        ASSERT_EQ(c.b, expected) << "pixel " << p;
    }
}

TEST_F(Hdr10Output, MidTonesInColourAreThePqOfTheLinearPictureWithinOneCode) {
    // Coloured ink on toned paper, lit by a ramp, with grain, relief and abstraction: the same picture is
    // drawn into an SDR RGBA16F target (its linear BT.709 values) and into HDR10, and each HDR10 pixel must
    // be the CPU's PQ of the linear one. The pipelines differ only in the output encoding.
    Params params;
    params.inkColor = {0.25f, 0.12f, 0.3f};
    params.paperColor = {0.95f, 0.86f, 0.7f};
    std::vector<HdrTexel> gbuffer;
    for (uint32_t y = 0; y < kHdrExtent.height; ++y)
        for (uint32_t x = 0; x < kHdrExtent.width; ++x)
            gbuffer.push_back(
                {y < 2 ? 0.0f : 1.0f, float(x) / float(kHdrExtent.width - 1), x * 0.37f, y * 0.41f});
    std::vector<uint8_t> linear = drawForHdr(device(), gbuffer, {}, params, 0.0f);
    std::vector<uint8_t> hdr10 = drawForHdr(device(), gbuffer, kHdr10, params, kPaperWhite);
    uint32_t lowest = 1023, highest = 0;
    for (size_t p = 0; p < hdr10.size() / 4; ++p) {
        Rgb l = halfTexel(linear, p);
        shader::vec3 pq = hdr10FromLinearRec709(shader::vec3(l.r, l.g, l.b), kPaperWhite);
        Codes10 c = codes10Texel(hdr10, p);
        ASSERT_NEAR(c.r, code10(pq.x), 1) << "pixel " << p << " linear red " << l.r;
        ASSERT_NEAR(c.g, code10(pq.y), 1) << "pixel " << p << " linear green " << l.g;
        ASSERT_NEAR(c.b, code10(pq.z), 1) << "pixel " << p << " linear blue " << l.b;
        lowest = std::min(lowest, c.g), highest = std::max(highest, c.g);
    }
    // Mid tones were there to check: the ramp spans well over a hundred codes between ink and paper.
    EXPECT_GT(highest - lowest, 100u) << lowest << " to " << highest;
}

} // namespace
} // namespace charcoal::testing
