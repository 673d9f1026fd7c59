// The seed article's look, asserted as properties of rendered images of the Stanford bunny, for both grain
// models: the coherent default must keep every property the article's technique is for.
#include "gpu_test.h"
#include "offline/render/offline_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSize = 256;
constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

struct Frame {
    render::RenderedImage image;
    render::HostGBuffer gbuffer;
};

float gray(const render::RenderedImage& image, size_t pixel) {
    return image.rgba8[pixel * 4] / 255.0f;
}

// Mean of the local standard deviation over 5x5 windows centred on the selected pixels: the grain.
float meanLocalStdDev(const render::RenderedImage& image, const std::vector<size_t>& pixels) {
    double total = 0;
    for (size_t p : pixels) {
        int cx = int(p % image.width), cy = int(p / image.width);
        double sum = 0, sum2 = 0;
        int n = 0;
        for (int y = cy - 2; y <= cy + 2; ++y)
            for (int x = cx - 2; x <= cx + 2; ++x) {
                if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) continue;
                double v = gray(image, size_t(y) * image.width + size_t(x));
                sum += v, sum2 += v * v, ++n;
            }
        double mean = sum / n;
        total += std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    }
    return float(total / double(pixels.size()));
}

// Mean magnitude of the 4-neighbour Laplacian: pixel-scale detail. Smooth shading has little of it, grain a
// lot, so it separates the two better than a windowed deviation does on a bumpy model.
float meanLaplacian(const render::RenderedImage& image, const std::vector<size_t>& pixels) {
    double total = 0;
    for (size_t p : pixels) {
        size_t w = image.width;
        total += std::abs(4 * gray(image, p) - gray(image, p - 1) - gray(image, p + 1) - gray(image, p - w) -
                          gray(image, p + w));
    }
    return float(total / double(pixels.size()));
}

float meanGray(const render::RenderedImage& image, const std::vector<size_t>& pixels) {
    double sum = 0;
    for (size_t p : pixels)
        sum += gray(image, p);
    return float(sum / double(pixels.size()));
}

// Pixels whose whole 5x5 neighbourhood is covered and whose G-buffer intensity is in [low, high]: interior
// surface only, so silhouettes do not count as grain.
std::vector<size_t> interiorPixels(const render::HostGBuffer& g, float low, float high) {
    std::vector<size_t> pixels;
    for (uint32_t y = 2; y + 2 < g.height; ++y)
        for (uint32_t x = 2; x + 2 < g.width; ++x) {
            bool covered = true;
            for (int dy = -2; dy <= 2 && covered; ++dy)
                for (int dx = -2; dx <= 2 && covered; ++dx)
                    covered = g.normalCoverage[((y + dy) * g.width + (x + dx)) * 4 + 3] > 0.5f;
            float intensity = g.intensityUv[(size_t(y) * g.width + x) * 4];
            if (covered && intensity >= low && intensity <= high) pixels.push_back(size_t(y) * g.width + x);
        }
    return pixels;
}

class Look : public GpuTest, public ::testing::WithParamInterface<GrainModel> {
protected:
    static void SetUpTestSuite() {
        GpuTest::SetUpTestSuite();
        mesh_ = std::make_unique<raster::Mesh>(raster::loadMesh(kBunny));
    }
    static void TearDownTestSuite() {
        mesh_.reset();
        GpuTest::TearDownTestSuite();
    }

    // The Params under test: the defaults with the grain model of this instantiation.
    static Params base() {
        Params params;
        params.grain = GetParam();
        return params;
    }

    Frame render(Params params) {
        params.grain = GetParam();
        render::OfflineRenderer renderer(device(), {kSize, kSize}, render::OutputEncoding::Srgb8);
        renderer.setMesh(*mesh_);
        Frame frame;
        frame.image = renderer.renderMesh({kSize, kSize}, {}, params);
        frame.gbuffer = renderer.readGBuffer();
        return frame;
    }

    static const raster::Mesh& mesh() { return *mesh_; }

    // The bare paper the pass draws where nothing is covered, for the same size and Params.
    render::RenderedImage barePaper(Params params) {
        params.grain = GetParam();
        render::OfflineRenderer renderer(device(), {kSize, kSize}, render::OutputEncoding::Srgb8);
        render::HostGBuffer empty;
        empty.width = empty.height = kSize;
        empty.normalCoverage.assign(size_t(kSize) * kSize * 4, 0.0f);
        empty.intensityUv.assign(size_t(kSize) * kSize * 4, 0.0f);
        return renderer.renderGBuffer(empty, params);
    }

private:
    static inline std::unique_ptr<raster::Mesh> mesh_;
};

TEST_P(Look, BackgroundIsTheBarePaper) {
    Params params = base();
    params.paperRelief = 0.0f; // a flat page: every background pixel is exactly the lit paper tone
    // The shadow set under a figure on bare paper is ink on the background by design
    // (Drawing.AnObjectOnBarePaperStandsOnAShadowCastAwayFromTheLight); nothing else is.
    params.groundShadow = 0.0f;
    Frame frame = render(params);
    // The article's bump leaves a flat page at the paper light's z times the paper colour; the coherent
    // model draws it in the paper colour itself.
    const Vec3& l = params.paperLight;
    float lz = l.z / std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
    int expected =
        int(std::lround(params.paperColor.x * (GetParam() == GrainModel::Classic ? lz : 1.0f) * 255.0f));
    size_t background = 0;
    for (size_t p = 0; p < size_t(kSize) * kSize; ++p) {
        if (frame.gbuffer.normalCoverage[p * 4 + 3] > 0.0f) continue;
        ++background;
        ASSERT_NEAR(int(frame.image.rgba8[p * 4]), expected, 1) << "background pixel " << p;
    }
    EXPECT_GT(background, size_t(kSize) * kSize / 3);
}

TEST_P(Look, PaperGrainShowsInTheBackground) {
    Frame frame = render(base());
    std::vector<size_t> background;
    for (size_t p = 0; p < size_t(kSize) * kSize; ++p)
        if (frame.gbuffer.normalCoverage[p * 4 + 3] == 0.0f) background.push_back(p);
    EXPECT_GT(meanGray(frame.image, background), 0.8f) << "paper should be light";
    EXPECT_GT(meanLocalStdDev(frame.image, background), 0.01f) << "paper should have visible grain";
}

TEST_P(Look, LitRegionsAreLighterThanUnlitOnes) {
    Frame frame = render(base());
    std::vector<size_t> lit = interiorPixels(frame.gbuffer, 0.7f, 1.0f);
    std::vector<size_t> unlit = interiorPixels(frame.gbuffer, 0.0f, 0.15f);
    ASSERT_GT(lit.size(), 200u);
    ASSERT_GT(unlit.size(), 200u);
    EXPECT_GT(meanGray(frame.image, lit), meanGray(frame.image, unlit) + 0.3f);
}

TEST_P(Look, GrainIsStrongerInDarkRegionsThanInBrightOnes) {
    Frame frame = render(base());
    std::vector<size_t> bright = interiorPixels(frame.gbuffer, 0.75f, 1.0f);
    std::vector<size_t> dark = interiorPixels(frame.gbuffer, 0.05f, 0.35f);
    ASSERT_GT(bright.size(), 200u);
    ASSERT_GT(dark.size(), 200u);
    float brightGrain = meanLocalStdDev(frame.image, bright), darkGrain = meanLocalStdDev(frame.image, dark);
    EXPECT_GT(darkGrain, brightGrain * 1.5f) << "dark " << darkGrain << " bright " << brightGrain;
}

TEST_P(Look, RatioMovesBetweenSharpAndSmudged) {
    // ratio 0 is the enhanced intensity alone (sharp), ratio 1 the noise texture alone (smudged): each step
    // towards 1 adds pixel-scale grain and takes the picture further from the sharp one.
    std::vector<float> grain, fromSharp;
    std::vector<size_t> surface;
    render::RenderedImage sharp;
    for (float ratio : {0.0f, 0.3f, 0.6f, 1.0f}) {
        Params params = base();
        params.ratio = ratio;
        params.paperRelief = 0.0f; // isolate the smudge from the paper's grain
        Frame frame = render(params);
        if (surface.empty()) surface = interiorPixels(frame.gbuffer, 0.0f, 1.0f), sharp = frame.image;
        grain.push_back(meanLaplacian(frame.image, surface));
        double distance = 0;
        for (size_t p : surface)
            distance += std::abs(gray(frame.image, p) - gray(sharp, p));
        fromSharp.push_back(float(distance / double(surface.size())));
    }
    for (size_t i = 1; i < grain.size(); ++i) {
        EXPECT_GT(grain[i], grain[i - 1]) << "ratio step " << i;
        EXPECT_GT(fromSharp[i], fromSharp[i - 1] + 0.01f) << "ratio step " << i;
    }
    EXPECT_GT(grain.back(), grain.front() * 2.0f) << "ratio 1 should be far grainier than ratio 0";
}

// Issue 9's form of the article's "grain strongest in the darks": the covered interior's pixels ranked by
// the intensity the drawing uses (the intensity debug view: the G-buffer's, or its tone abstraction), the
// darkest third's grain at least twice the brightest third's. The grain is what the smudge adds to the
// sharp picture (the render minus the ratio-0 render, on a flat page), so neither the shading's own
// gradients nor the paper count; its strength is the 5x5 local deviation.
TEST_P(Look, DarkestThirdHasTwiceTheGrainOfTheBrightestThird) {
    Params params = base();
    params.paperRelief = 0.0f;
    Frame frame = render(params);
    params.ratio = 0.0f;
    Frame sharp = render(params);
    render::RenderedImage grain = frame.image;
    for (size_t i = 0; i < grain.rgba8.size(); i += 4) // 128 + the smudge's contribution
        grain.rgba8[i] =
            uint8_t(std::clamp(128 + int(frame.image.rgba8[i]) - int(sharp.image.rgba8[i]), 0, 255));
    params.ratio = base().ratio;
    params.debugView = DebugView::Intensity;
    const Frame drawn = render(params);
    std::vector<size_t> interior = interiorPixels(frame.gbuffer, 0.0f, 1.0f);
    ASSERT_GT(interior.size(), 3000u);
    // Ties of the 8-bit view broken by the G-buffer's intensity.
    auto key = [&](size_t p) {
        return std::pair(drawn.image.rgba8[p * 4], frame.gbuffer.intensityUv[p * 4]);
    };
    std::sort(interior.begin(), interior.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
    const size_t third = interior.size() / 3;
    std::vector<size_t> darkest(interior.begin(), interior.begin() + ptrdiff_t(third));
    std::vector<size_t> brightest(interior.end() - ptrdiff_t(third), interior.end());
    float dark = meanLocalStdDev(grain, darkest), bright = meanLocalStdDev(grain, brightest);
    EXPECT_GE(dark, 2.0f * bright) << "darkest third " << dark << ", brightest third " << bright;
    std::printf("grain (local deviation of the smudge's contribution): darkest third %.4f, brightest %.4f\n",
                dark, bright);
}

// Closure: where the oversaturated intensity reaches 1 the surface is the bare paper, exactly.
TEST_P(Look, SaturatedIntensityIsTheBarePaper) {
    Params params = base();
    Frame frame = render(params);
    render::RenderedImage paper = barePaper(params);
    // (ambient + lambert) * oversaturation >= 1 with a margin, and the whole neighbourhood saturated: the
    // pass's screen derivatives see only saturated pixels there (3x3), and so do the tone abstraction's
    // taps, out to 3 sigma (its sigma is in pixels of a 1080-line image), whose mean is then exactly 1.
    const float saturating = 1.0f / params.oversaturation - params.ambient + 0.02f;
    const int reach = GetParam() == GrainModel::Coherent
                          ? 1 + int(std::ceil(3.0f * params.abstraction * float(kSize) / 1080.0f))
                          : 1;
    size_t checked = 0;
    for (uint32_t y = uint32_t(reach); y + reach < kSize; ++y)
        for (uint32_t x = uint32_t(reach); x + reach < kSize; ++x) {
            bool saturated = true;
            for (int dy = -reach; dy <= reach && saturated; ++dy)
                for (int dx = -reach; dx <= reach && saturated; ++dx) {
                    const size_t q = size_t(y + dy) * kSize + (x + dx);
                    saturated = frame.gbuffer.normalCoverage[q * 4 + 3] > 0.99f &&
                                frame.gbuffer.intensityUv[q * 4] >= saturating;
                }
            if (!saturated) continue;
            const size_t p = size_t(y) * kSize + x;
            ASSERT_EQ(int(frame.image.rgba8[p * 4]), int(paper.rgba8[p * 4])) << "pixel " << x << "," << y;
            ++checked;
        }
    // The abstraction's wider neighbourhood leaves fewer such pixels (70 of the bunny's at 256x256).
    EXPECT_GT(checked, GetParam() == GrainModel::Coherent ? 50u : 500u)
        << "too few saturated pixels to test closure";
}

TEST_P(Look, SameSeedSameBytesAndSeedChangesTheGrain) {
    Params params = base();
    Frame a = render(params), b = render(params);
    EXPECT_EQ(a.image.rgba8, b.image.rgba8);
    params.seed = 2;
    Frame c = render(params);
    EXPECT_NE(a.image.rgba8, c.image.rgba8);
}

// A Context uploads only the textures of the grain a frame draws (textures/texel_cache.h): switching the
// grain on one Context, there and back, must draw what a fresh Context draws with that grain.
TEST_P(Look, SwitchingTheGrainOnOneContextDrawsWhatAFreshContextDraws) {
    const Frame fresh = render(base());
    Params other = base();
    other.grain = GetParam() == GrainModel::Classic ? GrainModel::Coherent : GrainModel::Classic;
    render::OfflineRenderer renderer(device(), {kSize, kSize}, render::OutputEncoding::Srgb8);
    renderer.setMesh(mesh());
    for (int round = 0; round < 2; ++round) {
        const render::RenderedImage before = renderer.renderMesh({kSize, kSize}, {}, other);
        EXPECT_NE(before.rgba8, fresh.image.rgba8);
        EXPECT_EQ(renderer.renderMesh({kSize, kSize}, {}, base()).rgba8, fresh.image.rgba8)
            << "round " << round;
    }
}

// The paper by (seed, pattern) (textures/texel_cache.h, the paper bake's key): switching wove and laid on
// one Context, there and back, draws what a fresh Context draws with each.
TEST_P(Look, SwitchingThePaperPatternOnOneContextDrawsWhatAFreshContextDraws) {
    Params laid = base();
    laid.paperPattern = PaperPattern::Laid;
    const Frame freshWove = render(base()), freshLaid = render(laid);
    EXPECT_NE(freshWove.image.rgba8, freshLaid.image.rgba8);
    render::OfflineRenderer renderer(device(), {kSize, kSize}, render::OutputEncoding::Srgb8);
    renderer.setMesh(mesh());
    for (int round = 0; round < 2; ++round) {
        EXPECT_EQ(renderer.renderMesh({kSize, kSize}, {}, laid).rgba8, freshLaid.image.rgba8)
            << "round " << round;
        EXPECT_EQ(renderer.renderMesh({kSize, kSize}, {}, base()).rgba8, freshWove.image.rgba8)
            << "round " << round;
    }
}

INSTANTIATE_TEST_SUITE_P(GrainModels, Look, ::testing::Values(GrainModel::Coherent, GrainModel::Classic),
                         [](const ::testing::TestParamInfo<GrainModel>& model) {
                             return model.param == GrainModel::Classic ? "Classic" : "Coherent";
                         });

} // namespace
} // namespace charcoal::testing
