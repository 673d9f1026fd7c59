// The GPU pass over a synthetic G-buffer (see syntheticGBuffer) against the plain C++ evaluation in
// reference_charcoal.cpp, for the article's grain (GrainModel::Classic; the coherent grain's properties are
// tests/test_coherent_grain.cpp's). The paper scale maps one paper texel to one pixel; everything else
// (every formula, every parameter) is free to vary.
#include "gpu_test.h"
#include "reference_charcoal.h"

#include <cmath>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 64;

struct Case {
    const char* name;
    Params params;
    bool hasIntensity;
};

std::vector<Case> cases() {
    std::vector<Case> all;
    Params base;
    base.grain = GrainModel::Classic;
    base.paperScale = float(kSize) / 512.0f; // one paper texel per pixel: level 0, texel centres
    all.push_back({"defaults", base, true});
    all.push_back({"lambert from normals", base, false});
    Params soft = base;
    soft.alpha = 0.5f, soft.ratio = 0.4f, soft.ambient = 0.3f, soft.oversaturation = 1.0f;
    soft.light = {0.2f, -0.5f, 0.9f};
    all.push_back({"soft", soft, false});
    Params hard = base;
    hard.alpha = 4.5f, hard.ratio = 1.0f, hard.uScale = 0.2f, hard.vScale = 0.1f, hard.grainScale = 3.0f;
    hard.paperRelief = 2.0f, hard.paperLight = {0.3f, -0.2f, 1.0f}, hard.seed = 7;
    hard.inkColor = {0.1f, 0.05f, 0.2f}, hard.paperColor = {0.95f, 0.9f, 0.8f};
    all.push_back({"hard", hard, true});
    Params chalk = soft;
    chalk.medium = Medium::Light;
    chalk.inkColor = {0.98f, 0.97f, 0.94f}, chalk.paperColor = {0.38f, 0.4f, 0.44f};
    all.push_back({"white chalk on toned paper", chalk, false});
    return all;
}

class PassMath : public GpuTest {};

TEST_F(PassMath, GpuMatchesReferenceWithinTwoLevels) {
    render::OfflineRenderer renderer(device(), {kSize, kSize}, render::OutputEncoding::Srgb8);
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        render::HostGBuffer g = syntheticGBuffer(kSize, c.params, c.hasIntensity, 5);
        render::RenderedImage image = renderer.renderGBuffer(g, c.params);
        ReferenceTextures textures = makeReferenceTextures(c.params);
        int worst = 0, worstX = 0, worstY = 0;
        for (uint32_t y = 0; y < kSize; ++y) {
            for (uint32_t x = 0; x < kSize; ++x) {
                std::array<float, 3> expected = referencePixel(g, c.params, textures, x, y);
                for (int ch = 0; ch < 3; ++ch) {
                    int want = int(std::lround(std::clamp(expected[ch], 0.0f, 1.0f) * 255.0f));
                    int got = image.rgba8[(size_t(y) * kSize + x) * 4 + ch];
                    if (std::abs(want - got) > worst)
                        worst = std::abs(want - got), worstX = int(x), worstY = int(y);
                }
            }
        }
        EXPECT_LE(worst, 2) << "worst pixel (" << worstX << ", " << worstY << ")";
    }
}

// The reference is only worth something if it can fail: a pass with another smudge ratio must not match.
TEST_F(PassMath, ReferenceDetectsAWrongParameter) {
    render::OfflineRenderer renderer(device(), {kSize, kSize}, render::OutputEncoding::Srgb8);
    Params params = cases().front().params;
    render::HostGBuffer g = syntheticGBuffer(kSize, params, true, 5);
    Params other = params;
    other.ratio = params.ratio - 0.1f;
    render::RenderedImage image = renderer.renderGBuffer(g, other);
    ReferenceTextures textures = makeReferenceTextures(params);
    int over = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            int want = int(std::lround(referencePixel(g, params, textures, x, y)[0] * 255.0f));
            over += std::abs(want - int(image.rgba8[(size_t(y) * kSize + x) * 4])) > 2;
        }
    EXPECT_GT(over, int(kSize * kSize / 10));
}

} // namespace
} // namespace charcoal::testing
