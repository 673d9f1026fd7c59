// Tone abstraction (issue 10): the shading simplified to the form. At its default it removes at least half
// of the high-frequency energy of the bunny's shading; off, it is today's shading bit for bit; it does not
// blur across a silhouette nor across a step of tone.
#include "gpu_test.h"
#include "offline/render/offline_renderer.h"

#include <cmath>
#include <cstdio>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{256, 256};

// The shading's high-frequency energy: the mean squared difference between the intensity and its 5x5
// binomial blur (what varies over less than about 4 pixels), over the pixels whose 7x7 neighbourhood is all
// surface, so the silhouette's own step does not count.
double highFrequencyEnergy(const render::RenderedImage& intensity, const render::HostGBuffer& g) {
    const int w = int(g.width), h = int(g.height);
    auto value = [&](int x, int y) { return intensity.rgba8[(size_t(y) * w + x) * 4] / 255.0; };
    auto inside = [&](int x, int y) {
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx)
                if (g.normalCoverage[(size_t(y + dy) * w + x + dx) * 4 + 3] < 1.0f) return false;
        return true;
    };
    const double binomial[5] = {1, 4, 6, 4, 1};
    double energy = 0;
    size_t pixels = 0;
    for (int y = 3; y < h - 3; ++y)
        for (int x = 3; x < w - 3; ++x) {
            if (!inside(x, y)) continue;
            double blurred = 0;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx)
                    blurred += binomial[dy + 2] * binomial[dx + 2] * value(x + dx, y + dy);
            const double residual = value(x, y) - blurred / 256.0;
            energy += residual * residual;
            ++pixels;
        }
    EXPECT_GT(pixels, 5000u) << "the bunny should fill the frame's middle";
    return energy / double(pixels);
}

class ToneAbstraction : public GpuTest {
protected:
    ToneAbstraction() : renderer(device(), kExtent, render::OutputEncoding::Srgb8, 4) {
        renderer.setMesh(raster::loadMesh("/usr/share/glmark2/models/bunny.obj", raster::UpAxis::Y));
    }
    render::RenderedImage draw(const Params& params) { return renderer.renderMesh(kExtent, {}, params); }
    render::OfflineRenderer renderer;
};

TEST_F(ToneAbstraction, AtItsDefaultHalvesTheHighFrequencyEnergyOfTheBunnysShading) {
    Params shading;
    shading.debugView = DebugView::Intensity;
    shading.abstraction = 0;
    const render::RenderedImage lit = draw(shading);
    const render::HostGBuffer g = renderer.readGBuffer();
    const double before = highFrequencyEnergy(lit, g);
    for (float abstraction : {2.0f, Params{}.abstraction, 16.0f}) {
        shading.abstraction = abstraction;
        const double after = highFrequencyEnergy(draw(shading), g);
        std::printf("abstraction %g: high-frequency energy %.3g -> %.3g (%.0f%% removed)\n", abstraction,
                    before, after, 100 * (1 - after / before));
        if (abstraction == Params{}.abstraction) {
            EXPECT_LE(after, 0.5 * before);
        }
    }
}

// A host G-buffer: the left `split` columns lit to `left`, the rest to `right` (Lambert in the G-buffer;
// the pass adds ambient and oversaturation), background where `covered` says so.
render::HostGBuffer steps(uint32_t split, float left, float right, uint32_t coveredFrom = 0) {
    render::HostGBuffer g;
    g.width = kExtent.width, g.height = kExtent.height;
    g.normalCoverage.assign(size_t(g.width) * g.height * 4, 0.0f);
    g.intensityUv.assign(g.normalCoverage.size(), 0.0f);
    for (uint32_t y = 0; y < g.height; ++y)
        for (uint32_t x = coveredFrom; x < g.width; ++x) {
            const size_t i = (size_t(y) * g.width + x) * 4;
            g.normalCoverage[i + 2] = 1, g.normalCoverage[i + 3] = 1;
            g.intensityUv[i] = x < split ? left : right;
            g.intensityUv[i + 1] = x * 0.004f, g.intensityUv[i + 2] = y * 0.004f;
        }
    return g;
}

float intensityAt(const render::RenderedImage& image, uint32_t x) {
    return image.rgba8[(size_t(kExtent.height / 2) * kExtent.width + x) * 4] / 255.0f;
}

// Edge-aware: a step of tone (a cast shadow's) stays a step, and the surface's tone at a silhouette is its
// own, with nothing of the paper blurred in.
TEST_F(ToneAbstraction, KeepsAStepOfToneAndTheSilhouettesOwnTone) {
    Params view;
    view.debugView = DebugView::Intensity;
    const uint32_t split = kExtent.width / 2;
    // Lambert 0 and 0.55: intensities 0.15 and 0.975 after ambient 0.1 and oversaturation 1.5.
    const render::HostGBuffer step = steps(split, 0.0f, 0.55f);
    const render::RenderedImage sharp = [&] {
        Params off = view;
        off.abstraction = 0;
        return renderer.renderGBuffer(step, off);
    }();
    const render::RenderedImage abstracted = renderer.renderGBuffer(step, view);
    // The step's contrast a few pixels either side of it, as a fraction of the unblurred one: a plain Gaussian
    // of the default sigma, without the edge-stop, keeps 57 % of it 2 px out and 82 % 3 px out (measured).
    for (uint32_t d : {2u, 3u, 6u}) {
        const float kept = (intensityAt(abstracted, split + d - 1) - intensityAt(abstracted, split - d)) /
                           (intensityAt(sharp, split + d - 1) - intensityAt(sharp, split - d));
        std::printf("step of tone, %u px either side: %.0f%% of its contrast kept\n", d, 100.0 * kept);
        EXPECT_GE(kept, 0.85f) << d << " px either side";
    }
    // A uniform surface from column 64 on: its first covered column keeps the surface's tone exactly.
    const render::HostGBuffer edge = steps(0, 0.3f, 0.3f, 64);
    const render::RenderedImage edged = renderer.renderGBuffer(edge, view);
    EXPECT_EQ(intensityAt(edged, 64), intensityAt(edged, 128));
    EXPECT_EQ(intensityAt(edged, 63), 1.0f) << "the paper is white in the intensity view";
}

// (That off is today's shading bit for bit is the golden_bunny_256_coherent_unabstracted image test.)
TEST_F(ToneAbstraction, OffLeavesNothingBehindAndTheClassicGrainIgnoresIt) {
    Params off;
    off.abstraction = 0;
    Params classic;
    classic.grain = GrainModel::Classic;
    Params classicOff = classic;
    classicOff.abstraction = 0;
    EXPECT_EQ(draw(classic).rgba8, draw(classicOff).rgba8) << "the classic grain must not abstract";
    Params on;
    EXPECT_NE(draw(on).rgba8, draw(off).rgba8) << "the default abstracts";
    // Off after on: nothing of the abstraction's images is left in the picture.
    const std::vector<uint8_t> first = draw(off).rgba8;
    draw(on);
    EXPECT_EQ(draw(off).rgba8, first);
}

} // namespace
} // namespace charcoal::testing
