// Charcoal on paper (issue 10): bare flat paper is exactly the paper colour, the relief modulates around
// it, and the coherent grain's ink lands on the paper's tooth — the ridges first — where the classic
// grain's ignores the page.
#include "drawing_params.h"
#include "gpu_test.h"
#include "offline/render/offline_renderer.h"
#include "pearson.h"
#include "shaders/shared/drawing_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSide = 256;

render::HostGBuffer emptyPage() {
    render::HostGBuffer g;
    g.width = g.height = kSide;
    g.normalCoverage.assign(size_t(kSide) * kSide * 4, 0.0f);
    g.intensityUv.assign(size_t(kSide) * kSide * 4, 0.0f);
    return g;
}

// A flat surface covering the frame at one intensity, its UV a uniform stretch of the pixel grid.
render::HostGBuffer litSurface(float intensity) {
    render::HostGBuffer g = emptyPage();
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            const size_t i = (size_t(y) * kSide + x) * 4;
            g.normalCoverage[i + 2] = 1, g.normalCoverage[i + 3] = 1;
            g.intensityUv[i] = intensity, g.intensityUv[i + 1] = 0.2f + x * 0.004f,
            g.intensityUv[i + 2] = 0.3f + y * 0.004f;
        }
    return g;
}

class Paper : public GpuTest {
protected:
    render::RenderedImage draw(const render::HostGBuffer& g, const Params& params) {
        render::OfflineRenderer renderer(device(), {kSide, kSide}, render::OutputEncoding::Srgb8);
        return renderer.renderGBuffer(g, params);
    }
    static double meanOf(const render::RenderedImage& image, int channel) {
        double sum = 0;
        for (size_t i = size_t(channel); i < image.rgba8.size(); i += 4)
            sum += image.rgba8[i];
        return sum / double(image.rgba8.size() / 4);
    }
};

TEST_F(Paper, BareFlatPaperIsThePaperColourAndTheReliefModulatesAroundIt) {
    for (Vec3 colour : {Vec3{1, 1, 1}, Vec3{0.97f, 0.93f, 0.84f}, Vec3{0.55f, 0.5f, 0.45f}}) {
        Params params;
        params.paperColor = colour;
        params.paperRelief = 0;
        render::RenderedImage flat = draw(emptyPage(), params);
        params.paperRelief = Params{}.paperRelief;
        render::RenderedImage relief = draw(emptyPage(), params);
        const float want[3] = {colour.x * 255, colour.y * 255, colour.z * 255};
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(meanOf(flat, c), want[c], 1.0) << "flat page, channel " << c;
            EXPECT_NEAR(meanOf(relief, c), want[c], 3.0) << "relief, channel " << c;
        }
        std::printf("paper %.2f,%.2f,%.2f: flat mean %.2f, with relief %.2f (want %.2f)\n", colour.x,
                    colour.y, colour.z, meanOf(flat, 0), meanOf(relief, 0), want[0]);
    }
}

// In the mid-tone third of a lit surface, where the ink is on the page correlates with the paper's height
// as the stick meets it (drawn by the paper-height debug view, then averaged along the strokes and its fine
// grain taken as the marks take it: shared/drawing_params.h): the medium skips the valleys, the rubbed tone
// holds on the ridges.
// The strokes are held to the hand's 45° (no jitter, no following), so the test knows their direction. The
// classic grain's ink does not follow it.
TEST_F(Paper, InkLandsOnTheToothOfThePaperInTheMidTones) {
    const Params defaults;
    const float tone = 0.5f; // the mid-tone third of the enhanced tone
    const float intensity =
        std::pow(tone, 1.0f / defaults.alpha) / defaults.oversaturation - defaults.ambient;
    Params heightView;
    heightView.debugView = DebugView::PaperHeight;
    render::RenderedImage height = draw(litSurface(intensity), heightView);
    for (GrainModel model : {GrainModel::Coherent, GrainModel::Classic}) {
        Params params = asLit(); // the tone as the article's formula sets it
        params.grain = model;
        params.paperRelief = 0; // the ink alone: no shading of the page on top
        params.strokeJitter = 0;
        params.strokeFollow = 0;
        render::RenderedImage drawing = draw(litSurface(intensity), params);
        std::vector<double> ink, ridge;
        const int w = int(kSide), h = int(kSide);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                ink.push_back(255.0 - drawing.rgba8[(size_t(y) * w + x) * 4]);
                // Along the 45° stroke on screen (y down): the marks' own taps, less the mean of the four
                // pixels kToothFineReach away (the page's fine grain, as the marks take it).
                auto at = [&](int sx, int sy) {
                    return double(
                        height.rgba8[(size_t(std::clamp(sy, 0, h - 1)) * w + std::clamp(sx, 0, w - 1)) * 4]);
                };
                double sum = 0;
                const int taps = int(shader::kToothAlongHalfTaps);
                for (int k = -taps; k <= taps; ++k) {
                    const int step = int(std::lround(std::sqrt(0.5) * shader::kToothAlongStep * std::abs(k)));
                    sum += at(x + (k < 0 ? -step : step), y + (k < 0 ? step : -step));
                }
                const int reach = int(shader::kToothFineReach);
                const double coarse =
                    0.25 * (at(x + reach, y) + at(x - reach, y) + at(x, y + reach) + at(x, y - reach));
                ridge.push_back(sum / double(2 * taps + 1) - coarse);
            }
        const double r = pearson(ink, ridge);
        std::printf("%s: correlation of ink with the paper's height %.3f\n",
                    model == GrainModel::Classic ? "classic" : "coherent", r);
        // The drawing's ink follows the page far less than the coherent grain alone did (r 0.51): its marks
        // are the surface's, most of the ink's variance is theirs, and the page decides only where they skip
        // (r 0.44 measured against the fine grain the marks take, 0.10 when they took the broad valleys; -0.01
        // with Params::tooth 0, as for the classic grain) and the rubbed tone's grain.
        if (model == GrainModel::Coherent)
            EXPECT_GE(r, 0.06);
        else
            EXPECT_LT(std::abs(r), 0.3) << "the classic grain should not follow the page";
    }
}

// A laid page streaks the charcoal along its ribs: in the mid-tones the ink's row means (across the ribs)
// vary far more than its column means (along them), where on the wove page the two are alike.
TEST_F(Paper, LaidPaperStreaksTheInkAlongItsRibs) {
    const Params defaults;
    const float intensity =
        std::pow(0.5f, 1.0f / defaults.alpha) / defaults.oversaturation - defaults.ambient;
    auto spread = [](const std::vector<double>& means) {
        double sum = 0, squares = 0;
        for (double m : means)
            sum += m, squares += m * m;
        const double mean = sum / double(means.size());
        return squares / double(means.size()) - mean * mean;
    };
    double ratio[2] = {0, 0};
    for (PaperPattern pattern : {PaperPattern::Wove, PaperPattern::Laid}) {
        Params params = asLit(); // the tone as the article's formula sets it
        params.paperPattern = pattern;
        params.paperRelief = 0;                    // the ink alone: no shading of the page on top
        params.paperScale = float(kSide) / 512.0f; // a texel a pixel: the 8-texel ribs 8 pixels apart
        const render::RenderedImage drawing = draw(litSurface(intensity), params);
        std::vector<double> rows(kSide, 0.0), columns(kSide, 0.0);
        for (uint32_t y = 0; y < kSide; ++y)
            for (uint32_t x = 0; x < kSide; ++x) {
                const double ink = 255.0 - drawing.rgba8[(size_t(y) * kSide + x) * 4];
                rows[y] += ink / kSide, columns[x] += ink / kSide;
            }
        ratio[uint32_t(pattern)] = spread(rows) / spread(columns);
        std::printf("%s paper: variance of the ink's row means / its column means %.2f\n",
                    pattern == PaperPattern::Laid ? "laid" : "wove", ratio[uint32_t(pattern)]);
    }
    EXPECT_LT(ratio[0], 2.0) << "the wove page has no direction";
    EXPECT_GT(ratio[1], 4.0) << "the laid page's ribs run along the rows";
}

} // namespace
} // namespace charcoal::testing
