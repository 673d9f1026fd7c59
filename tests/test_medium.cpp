// The medium (Params::medium): a dark one is laid in the shadows and leaves the light as bare paper (the
// article); a light one, white chalk on toned paper, is laid where the light falls and leaves the shadows as
// bare paper. A surface lit from nothing to full light in columns shows both, and where each closes.
#include "gpu_test.h"
#include "offline/render/offline_renderer.h"

#include <cstdio>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{256, 128};

// A fully covered flat surface whose Lambert term is 0 in the left third, 0.5 in the middle and 1 in the
// right third (G-buffer intensity; the pass adds ambient and oversaturation).
render::HostGBuffer thirds() {
    render::HostGBuffer g;
    g.width = kExtent.width, g.height = kExtent.height;
    g.normalCoverage.assign(size_t(g.width) * g.height * 4, 0.0f);
    g.intensityUv.assign(g.normalCoverage.size(), 0.0f);
    for (uint32_t y = 0; y < g.height; ++y)
        for (uint32_t x = 0; x < g.width; ++x) {
            const size_t i = (size_t(y) * g.width + x) * 4;
            g.normalCoverage[i + 2] = 1, g.normalCoverage[i + 3] = 1;
            g.intensityUv[i] = x < g.width / 3 ? 0.0f : x < 2 * g.width / 3 ? 0.5f : 1.0f;
            g.intensityUv[i + 1] = x * 0.004f, g.intensityUv[i + 2] = y * 0.004f;
        }
    return g;
}

// Mean red channel (0..1) of the columns [x0, x1), 8 px in from the thirds' edges.
double meanRed(const render::RenderedImage& image, uint32_t x0, uint32_t x1) {
    double sum = 0;
    size_t n = 0;
    for (uint32_t y = 0; y < kExtent.height; ++y)
        for (uint32_t x = x0 + 8; x + 8 < x1; ++x, ++n)
            sum += image.rgba8[(size_t(y) * kExtent.width + x) * 4] / 255.0;
    return sum / double(n);
}

class MediumTest : public GpuTest {
protected:
    MediumTest() : renderer(device(), kExtent, render::OutputEncoding::Srgb8, 1) {}
    struct Thirds {
        double shadow, half, light;
    };
    Thirds draw(const Params& params) {
        const render::RenderedImage image = renderer.renderGBuffer(thirds(), params);
        const uint32_t third = kExtent.width / 3;
        Thirds t{meanRed(image, 0, third), meanRed(image, third, 2 * third),
                 meanRed(image, 2 * third, kExtent.width)};
        std::printf("medium %s: shadow %.3f, half light %.3f, full light %.3f\n",
                    params.medium == Medium::Light ? "light" : "dark", t.shadow, t.half, t.light);
        return t;
    }
    render::OfflineRenderer renderer;
};

// Flat paper (no relief) so that bare paper is the paper colour exactly.
Params flatPage() {
    Params p;
    p.paperRelief = 0;
    return p;
}

TEST_F(MediumTest, DarkMediumFillsTheShadowsAndLeavesTheLightAsPaper) {
    const Thirds t = draw(flatPage());
    EXPECT_LT(t.shadow, 0.25) << "black ink, dense in the shadow";
    EXPECT_GT(t.half, t.shadow + 0.1);
    EXPECT_NEAR(t.light, flatPage().paperColor.x, 1.0 / 255) << "closure: full light is bare paper";
}

TEST_F(MediumTest, LightMediumFillsTheLightAndLeavesTheShadowsAsPaper) {
    Params chalk = flatPage();
    chalk.medium = Medium::Light;
    chalk.inkColor = {1.0f, 1.0f, 1.0f};
    chalk.paperColor = {0.4f, 0.4f, 0.4f};
    const Thirds t = draw(chalk);
    EXPECT_NEAR(t.shadow, 0.4, 1.0 / 255) << "closure: the shadow is bare toned paper";
    EXPECT_GT(t.half, t.shadow + 0.05) << "some chalk at half light";
    EXPECT_GT(t.light, 0.85) << "white chalk, dense in the full light";
    EXPECT_GT(t.light, t.half + 0.1);
}

TEST_F(MediumTest, ClassicGrainTakesTheMediumToo) {
    Params chalk = flatPage();
    chalk.grain = GrainModel::Classic;
    chalk.medium = Medium::Light;
    chalk.inkColor = {1.0f, 1.0f, 1.0f};
    chalk.paperColor = {0.4f, 0.4f, 0.4f};
    const Thirds light = draw(chalk);
    chalk.medium = Medium::Dark;
    const Thirds dark = draw(chalk);
    EXPECT_GT(light.light, light.shadow + 0.3) << "light medium: the chalk is where the light is";
    EXPECT_LT(dark.light, dark.shadow - 0.3) << "dark medium with a white ink: the white is in the shadows";
}

} // namespace
} // namespace charcoal::testing
