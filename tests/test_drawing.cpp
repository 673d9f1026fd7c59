// The drawing's own promises (docs/drawing.md), each a property of rendered pictures of G-buffers built
// here: lines at occluding contours in the light and in the shadow and none at a cast shadow's edge; marks
// with a direction, nested by tone, their size on screen kept; the ground lighter than the subject; a key
// that holds still across a sequence; and no cliff in any tone parameter.
#include "drawing_params.h"
#include "gpu_test.h"
#include "offline/imagediff/drawing_metrics.h"
#include "offline/render/figure_views.h"
#include "offline/render/offline_renderer.h"

#include <half.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr uint32_t kSide = 192;

// What the G-buffer holds at a pixel.
struct Surface {
    bool covered = true;
    float intensity = 0.5f;
    float depth = 10.0f;
    float id = 1.0f;
    float ground = 0.0f;
    float nx = 0.0f, ny = 0.0f, nz = 1.0f;
};

// A kSide x kSide G-buffer from `at(x, y)`, its UV a uniform stretch of the pixel grid (the marks' anchor),
// its view depth and object IDs always there.
render::HostGBuffer scene(const std::function<Surface(uint32_t, uint32_t)>& at) {
    render::HostGBuffer g;
    g.width = g.height = kSide;
    const size_t n = size_t(kSide) * kSide;
    g.normalCoverage.resize(n * 4);
    g.intensityUv.resize(n * 4);
    g.objects.resize(n * 4);
    g.hasViewDepth = true;
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            const Surface s = at(x, y);
            const size_t i = (size_t(y) * kSide + x) * 4;
            float* nc = &g.normalCoverage[i];
            float* iuv = &g.intensityUv[i];
            float* o = &g.objects[i];
            nc[0] = s.covered ? s.nx : 0, nc[1] = s.covered ? s.ny : 0, nc[2] = s.covered ? s.nz : 0;
            nc[3] = s.covered ? 1.0f : 0.0f;
            iuv[0] = s.intensity, iuv[1] = 0.3f + float(x) * 0.004f, iuv[2] = 0.7f + float(y) * 0.004f;
            iuv[3] = s.covered ? s.depth : 0.0f;
            o[0] = s.covered ? s.id : 0.0f, o[1] = s.covered ? s.ground : 0.0f, o[2] = o[3] = 0.0f;
        }
    return g;
}

double grey(const render::RenderedImage& image, uint32_t x, uint32_t y) {
    return image.rgba8[(size_t(y) * image.width + x) * 4] / 255.0;
}

class Drawing : public GpuTest {
protected:
    Drawing() : renderer(device(), {kSide, kSide}, render::OutputEncoding::Srgb8) {}
    render::RenderedImage draw(const render::HostGBuffer& g, const Params& params) {
        return renderer.renderGBuffer(g, params);
    }
    render::OfflineRenderer renderer;
};

// A square at depth 5 in front of a wall at depth 10, both lit on the left half of the picture and in
// shadow on the right: the square's contour is an occluding one in both. The lines alone (their debug
// view) ink it in both halves, firmer in the shadow, and never lose the lit side: a silhouette in the
// light keeps a line.
TEST_F(Drawing, LinesAppearAtOccludingContoursInTheLightAndInTheShadow) {
    const render::HostGBuffer g = scene([](uint32_t x, uint32_t y) {
        Surface s;
        const bool square = x >= 48 && x < 144 && y >= 48 && y < 144;
        s.depth = square ? 5.0f : 10.0f;
        s.id = square ? 2.0f : 1.0f;
        s.intensity = x < 96 ? 0.95f : 0.12f;
        return s;
    });
    Params params;
    params.debugView = DebugView::Lines;
    const render::RenderedImage lines = draw(g, params);
    auto columnInk = [&](uint32_t x) {
        double ink = 0;
        for (uint32_t y = 60; y < 132; ++y)
            ink += 1.0 - grey(lines, x, y);
        return ink / 72.0;
    };
    // The square's left edge is in the light, its right edge in the shadow; the line is on the near side
    // (the square's), within a line's width of the edge.
    const double light = std::max({columnInk(48), columnInk(49), columnInk(50)});
    const double shadow = std::max({columnInk(143), columnInk(142), columnInk(141)});
    // Well inside the square and on the open wall, nothing.
    const double inside = columnInk(70), wall = columnInk(20);
    std::printf("line ink: contour in the light %.3f, in the shadow %.3f; inside %.3f, open wall %.3f\n",
                light, shadow, inside, wall);
    EXPECT_GE(light, 0.2) << "the lit contour is never wholly lost";
    EXPECT_GE(shadow, 0.5) << "the contour in shadow is firm";
    EXPECT_GT(shadow, light) << "the line's weight follows the tone";
    EXPECT_LT(inside, 0.02);
    EXPECT_LT(wall, 0.02);
    // And the drawing itself is darker on the contour than the lines-off drawing: the line is drawn.
    Params drawn;
    const render::RenderedImage with = draw(g, drawn);
    drawn.lineWeight = 0;
    const render::RenderedImage without = draw(g, drawn);
    double added = 0;
    for (uint32_t y = 60; y < 132; ++y)
        added += grey(without, 48, y) - grey(with, 48, y);
    EXPECT_GT(added / 72.0, 0.1) << "the lit contour's line darkens the drawing";
}

// One flat wall whose light steps from full to shadow down the middle (a cast shadow's edge): tone, not
// geometry. The lines draw nothing anywhere; the tone steps.
TEST_F(Drawing, NoLineAtACastShadowsEdge) {
    const render::HostGBuffer g = scene([](uint32_t x, uint32_t) {
        Surface s;
        s.intensity = x < 96 ? 0.9f : 0.1f;
        return s;
    });
    Params params;
    params.debugView = DebugView::Lines;
    const render::RenderedImage lines = draw(g, params);
    double worst = 0;
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x)
            worst = std::max(worst, 1.0 - grey(lines, x, y));
    EXPECT_LT(worst, 1.0 / 255.0) << "a line was drawn where only the light changes";
    const render::RenderedImage drawing = draw(g, Params{});
    double lit = 0, shaded = 0;
    for (uint32_t y = 0; y < kSide; ++y)
        lit += grey(drawing, 40, y), shaded += grey(drawing, 150, y);
    EXPECT_GT(lit - shaded, 0.3 * kSide) << "the shadow is drawn as tone";
}

// A flat surface drawn at one tone and at a darker one: no pixel gets lighter, and the darker tone adds
// ink: a darker tone only widens, deepens and adds marks (tonal art maps' nesting), never moves one.
TEST_F(Drawing, DarkeningOnlyAddsMarks) {
    const Params params = asLit(); // the tone as the article's formula sets it
    auto surfaceAt = [&](float tone) {
        const float intensity = std::pow(tone, 1.0f / params.alpha) / params.oversaturation - params.ambient;
        return scene([intensity](uint32_t, uint32_t) {
            Surface s;
            s.intensity = intensity;
            return s;
        });
    };
    for (auto [lighter, darker] : {std::pair(0.7f, 0.55f), std::pair(0.45f, 0.3f), std::pair(0.25f, 0.1f)}) {
        const render::RenderedImage a = draw(surfaceAt(lighter), params), b = draw(surfaceAt(darker), params);
        size_t lightened = 0, darkened = 0;
        for (size_t i = 0; i < a.rgba8.size(); i += 4) {
            lightened += b.rgba8[i] > a.rgba8[i] + 1;
            darkened += b.rgba8[i] + 1 < a.rgba8[i];
        }
        std::printf("tone %.2f to %.2f: %zu pixels lighter, %zu darker\n", lighter, darker, lightened,
                    darkened);
        EXPECT_EQ(lightened, 0u) << "a pixel got lighter when the tone darkened from " << lighter;
        EXPECT_GT(darkened, a.rgba8.size() / 4 / 4) << "the darker tone should add ink";
    }
}

// The marks have a direction: on a flat mid-tone surface the structure tensor of the drawing is coherent
// and its strokes run at Params::strokeAngle on screen (45 degrees: lower left to upper right), and at
// another angle when told.
TEST_F(Drawing, MarksRunAtTheStrokeAngle) {
    const Params base = asLit();
    // A light mid-tone, laid in the first direction alone.
    const float intensity = std::pow(0.6f, 1.0f / base.alpha) / base.oversaturation - base.ambient;
    const render::HostGBuffer g = scene([intensity](uint32_t, uint32_t) {
        Surface s;
        s.intensity = intensity;
        return s;
    });
    for (float angle : {45.0f, -30.0f}) {
        Params params = base;
        params.strokeAngle = angle;
        params.strokeFollow = 0; // the hand's angle alone: the flat surface has no form to follow
        params.strokeJitter = 0; // nor its slow drift, which a picture this small sees one stretch of
        // Strokes as wide as a 1080-line picture's default ones are in this small one's pixels (its sizes are
        // in 1080-line pixels), and no tooth: the direction of the marks, not of the page's specks.
        params.strokeSpacing = 32.0f;
        params.strokeLength = 128.0f;
        params.tooth = 0.0f;
        params.debugView = DebugView::Marks;
        const render::RenderedImage marks = draw(g, params);
        // The structure tensor of the marks (gradients at a pixel, integrated over a Gaussian of 3 px), its
        // orientations averaged in the doubled angle weighted by their anisotropy l1 - l2: the gradients run
        // across the strokes, so the strokes run a quarter turn from them.
        std::vector<float> v(size_t(kSide) * kSide), gxx(v.size()), gxy(v.size()), gyy(v.size());
        for (uint32_t y = 0; y < kSide; ++y)
            for (uint32_t x = 0; x < kSide; ++x)
                v[size_t(y) * kSide + x] = float(grey(marks, x, y));
        for (uint32_t y = 1; y + 1 < kSide; ++y)
            for (uint32_t x = 1; x + 1 < kSide; ++x) {
                // Scharr's kernel, whose gradients keep their angle off the diagonals (central differences
                // pull a stroke at 30 degrees some 10 degrees towards 45).
                const size_t i = size_t(y) * kSide + x;
                auto at = [&](int dx, int dy) { return v[size_t(int(i) + dy * int(kSide) + dx)]; };
                const float gx = 3.0f * (at(1, -1) - at(-1, -1)) + 10.0f * (at(1, 0) - at(-1, 0)) +
                                 3.0f * (at(1, 1) - at(-1, 1));
                const float gy = 3.0f * (at(-1, 1) - at(-1, -1)) + 10.0f * (at(0, 1) - at(0, -1)) +
                                 3.0f * (at(1, 1) - at(1, -1));
                gxx[i] = gx * gx, gxy[i] = gx * gy, gyy[i] = gy * gy;
            }
        gxx = imagediff::gaussianBlur(gxx, kSide, kSide, 3.0f);
        gxy = imagediff::gaussianBlur(gxy, kSide, kSide, 3.0f);
        gyy = imagediff::gaussianBlur(gyy, kSide, kSide, 3.0f);
        double c2 = 0, s2 = 0, anisotropy = 0, energy = 0;
        for (size_t i = 0; i < v.size(); ++i) {
            const double d = double(gxx[i]) - gyy[i], o = 2.0 * double(gxy[i]), t = double(gxx[i]) + gyy[i];
            const double spread = std::sqrt(d * d + o * o);
            if (spread <= 0) continue;
            c2 += d, s2 += o; // spread * (cos 2 theta, sin 2 theta)
            anisotropy += spread, energy += t;
        }
        const double coherence = energy > 0 ? anisotropy / energy : 0.0;
        const double gradient = 0.5 * std::atan2(s2, c2); // image y down
        // The strokes' direction, counter-clockwise from +x with y up as Params::strokeAngle is.
        double strokes = -(gradient + std::numbers::pi / 2) * 180.0 / std::numbers::pi;
        while (strokes > 90)
            strokes -= 180;
        while (strokes < -90)
            strokes += 180;
        std::printf("stroke angle %.0f: the marks run at %.1f degrees, coherence %.2f\n", angle, strokes,
                    coherence);
        EXPECT_NEAR(strokes, angle, 10.0);
        EXPECT_GE(coherence, 0.3);
    }
}

// A dark passage keeps its strokes: on a flat surface drawn dark (0.2, where all three layers of marks are
// laid), the drawing's texture is at the strokes' scale, not in blotches a patch or more across. Widened
// with the pressure until they closed, and lifted at their ends, the strokes of a dark used to merge into a
// mass whose only texture was pale patches where strokes ended ("granite mottle", blind panels 12 to 16 in
// docs/drawing.md): measured then, the patch-scale variation was 0.36 of the stroke-scale one; now 0.21.
TEST_F(Drawing, ADarkPassageIsDrawnInStrokesNotAMottle) {
    Params params = asLit();
    const float intensity = std::pow(0.2f, 1.0f / params.alpha) / params.oversaturation - params.ambient;
    const render::HostGBuffer g = scene([intensity](uint32_t, uint32_t) {
        Surface s;
        s.intensity = intensity;
        return s;
    });
    // Strokes a few pixels apart in this small picture, as long for their spacing as the defaults (10 and 80
    // pixels of a 1080-line image), and no tooth: the marks' own texture, not the page's specks.
    params.strokeSpacing = 16.0f;
    params.strokeLength = 128.0f;
    params.tooth = 0.0f;
    params.debugView = DebugView::Marks;
    const render::RenderedImage marks = draw(g, params);
    std::vector<float> v(size_t(kSide) * kSide);
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x)
            v[size_t(y) * kSide + x] = float(grey(marks, x, y));
    // The strokes are about 3 px apart here: what a blur of that size keeps is the texture above their scale.
    const std::vector<float> patchScale = imagediff::gaussianBlur(v, kSide, kSide, 3.0f);
    double mean = 0, coarse = 0, fine = 0;
    size_t n = 0;
    for (uint32_t y = 16; y + 16 < kSide; ++y)
        for (uint32_t x = 16; x + 16 < kSide; ++x) {
            const size_t i = size_t(y) * kSide + x;
            mean += patchScale[i], ++n;
        }
    mean /= double(n);
    for (uint32_t y = 16; y + 16 < kSide; ++y)
        for (uint32_t x = 16; x + 16 < kSide; ++x) {
            const size_t i = size_t(y) * kSide + x;
            coarse += (patchScale[i] - mean) * (patchScale[i] - mean);
            fine += (v[i] - patchScale[i]) * (v[i] - patchScale[i]);
        }
    coarse = std::sqrt(coarse / double(n)), fine = std::sqrt(fine / double(n));
    std::printf("dark passage: tone %.3f, stroke-scale variation %.4f, patch-scale %.4f (%.2f of it)\n", mean,
                fine, coarse, coarse / fine);
    EXPECT_LT(mean, 0.35) << "the passage is dark";
    EXPECT_GT(fine, 0.04) << "the strokes show";
    EXPECT_LT(coarse, 0.28 * fine) << "the dark is drawn in strokes, not blotches";
}

// A UV stored in half floats (our raster G-buffer's RGBA16F, most engines' G-buffers, a half EXR) changes by
// less than its step a pixel once a surface spans a few hundred pixels. The marks drawn from it must be the
// marks drawn from the same UV in float, not broken into the 2x2 quads' grid, which is what derivatives
// taken across the quad alone drew (uv_slopes.glsl measures the change over a few pixels instead).
TEST_F(Drawing, HalfFloatUvsDrawTheMarksOfFloatOnes) {
    Params params = asLit();
    params.debugView = DebugView::Marks;
    params.tooth = 0.0f; // the page's specks are the same in both: the marks alone
    // Strokes as wide as a 1080-line picture's default ones are in this small one's pixels (its sizes are in
    // 1080-line pixels): a stroke a pixel wide would make any sub-pixel shift a whole pixel's difference.
    params.strokeSpacing = 32.0f;
    params.strokeLength = 128.0f;
    const float intensity = std::pow(0.45f, 1.0f / params.alpha) / params.oversaturation - params.ambient;
    auto ramp = [intensity](bool stored16) {
        render::HostGBuffer g = scene([intensity](uint32_t, uint32_t) {
            Surface s;
            s.intensity = intensity;
            return s;
        });
        // 0.0003 a pixel about 0.6, where a half's step is 1/2048 (0.00049): the stored UV steps every one
        // or two pixels, as a 1080-line render's does over a surface 0.3 of its UV range across.
        for (uint32_t y = 0; y < kSide; ++y)
            for (uint32_t x = 0; x < kSide; ++x) {
                float* uv = &g.intensityUv[(size_t(y) * kSide + x) * 4 + 1];
                uv[0] = 0.55f + 0.0003f * float(x), uv[1] = 0.6f + 0.00025f * float(x + y);
                if (stored16) uv[0] = float(half(uv[0])), uv[1] = float(half(uv[1]));
            }
        return g;
    };
    auto greys = [](const render::RenderedImage& image) {
        std::vector<float> v(size_t(kSide) * kSide);
        for (uint32_t y = 0; y < kSide; ++y)
            for (uint32_t x = 0; x < kSide; ++x)
                v[size_t(y) * kSide + x] = float(grey(image, x, y));
        return v;
    };
    const std::vector<float> exact = greys(draw(ramp(false), params));
    const std::vector<float> stored16 = greys(draw(ramp(true), params));
    // The mean difference, and the share of pixels that differ by over 32/255 once both are blurred by a
    // pixel: a stroke moved by a fraction of a pixel is the same stroke; a grid of blocks is not.
    const std::vector<float> exactBlurred = imagediff::gaussianBlur(exact, kSide, kSide, 1.0f);
    const std::vector<float> storedBlurred = imagediff::gaussianBlur(stored16, kSide, kSide, 1.0f);
    double sum = 0;
    size_t off = 0, counted = 0;
    for (uint32_t y = 8; y + 8 < kSide; ++y)
        for (uint32_t x = 8; x + 8 < kSide; ++x) {
            const size_t i = size_t(y) * kSide + x;
            sum += std::abs(exact[i] - stored16[i]);
            off += std::abs(exactBlurred[i] - storedBlurred[i]) > 32.0 / 255.0;
            ++counted;
        }
    const double mean = sum / double(counted), offShare = double(off) / double(counted);
    std::printf("marks from half against float UVs: mean difference %.4f; blurred, %.2f %% of pixels off by "
                "> 32/255\n",
                mean, 100.0 * offShare);
    // Measured: 0.064 and 0.6 %; the quads' derivatives and the stored UV as it is drew 0.20 and 42 %.
    EXPECT_LT(mean, 0.1);
    EXPECT_LT(offShare, 0.05);
}

// A subject, a square in the middle (ID 2, nearer), on a ground (ID 1, the ground mask set), both at the
// intensity `intensityOfRow` gives each row.
render::HostGBuffer squareOnGround(const std::function<float(uint32_t)>& intensityOfRow) {
    return scene([&](uint32_t x, uint32_t y) {
        Surface s;
        const bool subject = x >= 48 && x < 144 && y >= 48 && y < 144;
        s.id = subject ? 2.0f : 1.0f;
        s.depth = subject ? 5.0f : 10.0f;
        s.ground = subject ? 0.0f : 1.0f;
        s.intensity = intensityOfRow(y);
        return s;
    });
}

// The ground (the G-buffer's ground mask) is drawn lighter than the subject at the same tone.
// The ground (Params::groundLift, groundTone) beside the subject at the same intensities: its half-tones
// and darks drawn lighter and looser, its lights toned to the page a draughtsman rubs in behind a subject
// (panel 11 put that first in all six rankings, docs/drawing.md), which the subject's lit side stands out
// light against; with groundTone 0 those lights are as light as the subject's.
TEST_F(Drawing, TheGroundIsLighterThanTheSubjectInItsDarksAndTonedInItsLights) {
    // The same intensity gradient on both.
    const render::HostGBuffer g =
        squareOnGround([](uint32_t y) { return 0.1f + 0.7f * float(y) / float(kSide); });
    // Mean ink per pixel of the subject and of the ground over rows [y0, y1), 24 columns of each.
    struct Ink {
        double subject = 0, ground = 0;
    };
    auto inkOf = [](const render::RenderedImage& drawing, uint32_t y0, uint32_t y1) {
        Ink ink;
        for (uint32_t y = y0; y < y1; ++y)
            for (uint32_t dx = 0; dx < 24; ++dx)
                ink.subject += 1.0 - grey(drawing, 60 + dx, y), ink.ground += 1.0 - grey(drawing, 12 + dx, y);
        ink.subject /= 24.0 * (y1 - y0), ink.ground /= 24.0 * (y1 - y0);
        return ink;
    };
    // The ground is read at the frame's margin, where the finish would leave it bare: drawn to the edges.
    Params params;
    params.vignette = 0.0f;
    const render::RenderedImage drawing = draw(g, params);
    const Ink darks = inkOf(drawing, 56, 88), lights = inkOf(drawing, 104, 136);
    std::printf("darks: subject %.3f, ground %.3f; lights: subject %.3f, ground %.3f\n", darks.subject,
                darks.ground, lights.subject, lights.ground);
    EXPECT_LT(darks.ground, 0.6 * darks.subject) << "the ground's darks are drawn lighter";
    const double tone = params.groundTone;
    EXPECT_GT(lights.ground, 0.5 * tone) << "the ground's lights carry the toned page";
    EXPECT_LT(lights.ground, tone) << "no darker than the page's tone";
    EXPECT_GT(lights.ground, 2.0 * lights.subject) << "the subject's lights read light against the ground";
    Params bare = params;
    bare.groundTone = 0.0f;
    const Ink untoned = inkOf(draw(g, bare), 104, 136);
    std::printf("groundTone 0: lights: subject %.3f, ground %.3f\n", untoned.subject, untoned.ground);
    EXPECT_GT(lights.ground - untoned.ground, 0.25 * tone) << "the page's tone is groundTone's";
    EXPECT_LE(untoned.ground, untoned.subject + 0.01)
        << "untoned, the ground's lights are as light as the subject's";
}

// The ground's wash shows the paper's tooth: charcoal rubbed into a toned wall lodges on the ridges of the
// page and skips its valleys (rubbedTone, charcoal.frag; panels 13 and 14 in docs/drawing.md), where the
// subject's lights at the same intensity stay clean paper. The texture is the tooth's: it goes with
// Params::tooth = 0.
TEST_F(Drawing, TheGroundsWashShowsThePapersToothTheSubjectsLightsStayClean) {
    // The lights: the ground toned, the subject near paper.
    const render::HostGBuffer g = squareOnGround([](uint32_t) { return 0.8f; });
    // The mean deviation of the grey from its 5x5 neighbourhood's mean, over 24x24 pixels at (x0, 104).
    auto texture = [](const render::RenderedImage& drawing, uint32_t x0) {
        double sum = 0;
        for (uint32_t y = 104; y < 128; ++y)
            for (uint32_t x = x0; x < x0 + 24; ++x) {
                double mean = 0;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx)
                        mean += grey(drawing, uint32_t(int(x) + dx), uint32_t(int(y) + dy));
                sum += std::abs(grey(drawing, x, y) - mean / 25.0);
            }
        return sum / (24.0 * 24.0);
    };
    // The ground is read at the frame's margin, where the finish would leave it bare: drawn to the edges.
    Params params;
    params.vignette = 0.0f;
    const render::RenderedImage drawing = draw(g, params);
    Params flat = params;
    flat.tooth = 0.0f;
    const render::RenderedImage untoothed = draw(g, flat);
    const double ground = texture(drawing, 12), subject = texture(drawing, 60);
    const double groundFlat = texture(untoothed, 12);
    std::printf("texture: ground %.4f (tooth 0: %.4f), subject %.4f\n", ground, groundFlat, subject);
    EXPECT_GT(ground, 0.01) << "the wash shows the tooth (a grey step of 2.5/255 on average at least)";
    EXPECT_GT(ground, 2.0 * groundFlat) << "the texture is the tooth's";
    EXPECT_GT(ground, 2.0 * subject) << "the subject's lights stay clean";
}

// Unfinished toward the margins (Params::vignette; figure_ground.glsl): a frame of ground at one
// intensity, a band of subject (ID 2, no ground mask) across it from the centre to the left edge at the
// same intensity. The ground is drawn in the middle and is bare paper in the corners, past the finish; the
// subject is drawn to the edge as it is in the middle. With vignette 0 the ground is drawn to the edges.
TEST_F(Drawing, TheGroundIsLeftUnfinishedTowardTheMarginsTheSubjectIsNot) {
    const render::HostGBuffer g = scene([](uint32_t x, uint32_t y) {
        Surface s;
        const bool subject = x < 96 && y >= 88 && y < 104;
        s.id = subject ? 2.0f : 1.0f;
        s.ground = subject ? 0.0f : 1.0f;
        s.intensity = 0.05f; // a dark half-tone: one intensity is keyed as lit, through the key's gamma
        return s;
    });
    // Mean ink over a 16x16 square at (x0, y0).
    auto inkAt = [](const render::RenderedImage& drawing, uint32_t x0, uint32_t y0) {
        double ink = 0;
        for (uint32_t y = y0; y < y0 + 16; ++y)
            for (uint32_t x = x0; x < x0 + 16; ++x)
                ink += 1.0 - grey(drawing, x, y);
        return ink / 256.0;
    };
    const render::RenderedImage drawing = draw(g, Params{});
    // The middle of the ground (well inside the finish, whatever its ragged edge), its four corners (past
    // it), the subject's middle and its end at the frame's edge.
    const double middle = inkAt(drawing, 104, 56);
    const double corners = std::max({inkAt(drawing, 0, 0), inkAt(drawing, kSide - 16, 0),
                                     inkAt(drawing, 0, kSide - 16), inkAt(drawing, kSide - 16, kSide - 16)});
    const double subjectMiddle = inkAt(drawing, 72, 88), subjectEdge = inkAt(drawing, 0, 88);
    Params toTheEdges;
    toTheEdges.vignette = 0.0f;
    const render::RenderedImage whole = draw(g, toTheEdges);
    const double wholeMiddle = inkAt(whole, 104, 56), wholeCorner = inkAt(whole, 0, 0);
    std::printf(
        "ground: middle %.3f, corners at most %.3f; subject: middle %.3f, at the edge %.3f; vignette 0: "
        "ground middle %.3f, corner %.3f\n",
        middle, corners, subjectMiddle, subjectEdge, wholeMiddle, wholeCorner);
    EXPECT_GT(middle, 0.1) << "the ground is drawn in the middle";
    EXPECT_LT(corners, 0.1 * middle) << "the corners are past the finish: bare paper";
    EXPECT_GT(subjectEdge, 0.75 * subjectMiddle) << "the subject is drawn to the frame's edge";
    EXPECT_NEAR(wholeMiddle, middle, 0.1 * middle) << "the finish leaves the middle as it was";
    EXPECT_GT(wholeCorner, 0.6 * wholeMiddle) << "vignette 0: the ground is drawn to the edges";
}

// A ball lit from the upper left, its shadow side turned from the light, and a band of cast shadow across
// its lit side (the light there blocked: the ambient alone, as dark as the shadow side). The key finds the
// light in the frame (tone_key.frag) and draws the form shadow as a half-tone, lighter than the cast
// shadow at the same intensity, which keeps its dark; with Params::formShadows = 0 the two are drawn alike.
TEST_F(Drawing, AFormShadowIsHeldAtAHalfToneACastShadowKeepsItsDark) {
    const float lx = -0.6f, ly = 0.45f, lz = 0.66f; // unit, towards the light (y up in the normal)
    enum Region { kNone, kForm, kCast };
    std::vector<Region> region(size_t(kSide) * kSide, kNone);
    const render::HostGBuffer g = scene([&](uint32_t x, uint32_t y) {
        Surface s;
        const float u = (float(x) + 0.5f - 96.0f) / 90.0f, v = (96.0f - float(y) - 0.5f) / 90.0f;
        if (u * u + v * v >= 1.0f) {
            s.covered = false;
            return s;
        }
        s.nx = u, s.ny = v, s.nz = std::sqrt(1.0f - u * u - v * v);
        const float facing = s.nx * lx + s.ny * ly + s.nz * lz;
        const bool cast = facing > 0.3f && v > -0.15f && v < 0.15f;
        s.intensity = 0.05f + (cast ? 0.0f : 0.9f * std::max(facing, 0.0f));
        region[size_t(y) * kSide + x] = cast ? kCast : facing < -0.3f ? kForm : kNone;
        return s;
    });
    auto means = [&](const render::RenderedImage& image) {
        double form = 0, cast = 0;
        int formCount = 0, castCount = 0;
        for (uint32_t y = 0; y < kSide; ++y)
            for (uint32_t x = 0; x < kSide; ++x) {
                const Region r = region[size_t(y) * kSide + x];
                if (r == kForm) form += grey(image, x, y), ++formCount;
                if (r == kCast) cast += grey(image, x, y), ++castCount;
            }
        return std::pair{form / formCount, cast / castCount};
    };
    const auto [form, cast] = means(draw(g, Params{}));
    Params flat;
    flat.formShadows = 0.0f;
    const auto [formFlat, castFlat] = means(draw(g, flat));
    std::printf("form shadow %.3f, cast shadow %.3f; without: %.3f, %.3f\n", form, cast, formFlat, castFlat);
    EXPECT_GT(form - cast, 0.12) << "the form shadow is drawn lighter than the cast shadow";
    EXPECT_LT(cast, 0.25) << "the cast shadow keeps its dark";
    EXPECT_LT(std::abs(formFlat - castFlat), 0.06) << "formShadows 0: both shadows as they are keyed";
}

// The toned page plane by plane (groundPlaneTone, figure_ground.glsl): the ball of the test above lit from
// the upper left, on a ground of two planes lit as the ball is, the left one facing the light squarely (the
// frame's brightest: lifted to the toned page), the right one at 70 degrees to it. With the ball the frame's
// light is found, and the plane facing it is toned lighter than the page's tone, half of it; without the
// ball (two planes: no light can be fitted) it is toned as the page is.
TEST_F(Drawing, TheGroundsPlaneFacingTheLightIsTonedLighter) {
    const float lx = -0.6f, ly = 0.45f, lz = 0.66f; // unit, towards the light (y up in the normal)
    auto frame = [&](bool ball) {
        return scene([&, ball](uint32_t x, uint32_t y) {
            Surface s;
            const float u = (float(x) + 0.5f - 96.0f) / 70.0f, v = (96.0f - float(y) - 0.5f) / 70.0f;
            if (ball && u * u + v * v < 1.0f) {
                s.id = 2.0f, s.depth = 5.0f;
                s.nx = u, s.ny = v, s.nz = std::sqrt(1.0f - u * u - v * v);
                s.intensity = 0.05f + 0.9f * std::max(s.nx * lx + s.ny * ly + s.nz * lz, 0.0f);
                return s;
            }
            s.id = 1.0f, s.ground = 1.0f;
            const bool facing = x < kSide / 2;
            // Facing: the light's direction; turned: 0.35 of it and 0.94 of (-0.6, -0.8, 0), across it.
            s.nx = facing ? lx : 0.35f * lx - 0.562f, s.ny = facing ? ly : 0.35f * ly - 0.749f;
            s.nz = facing ? lz : 0.35f * lz;
            s.intensity = 0.05f + 0.9f * (facing ? 1.0f : 0.35f);
            return s;
        });
    };
    // The mean ink of 16x24 pixels of each plane, clear of the ball.
    auto inks = [](const render::RenderedImage& drawing) {
        double facing = 0, turned = 0;
        for (uint32_t y = 84; y < 108; ++y)
            for (uint32_t dx = 0; dx < 16; ++dx)
                facing += 1.0 - grey(drawing, 4 + dx, y), turned += 1.0 - grey(drawing, kSide - 20 + dx, y);
        return std::pair{facing / 384.0, turned / 384.0};
    };
    Params params;
    params.vignette = 0.0f; // the planes are read at the frame's margins
    const auto [facing, turned] = inks(draw(frame(true), params));
    const auto [facingAlone, turnedAlone] = inks(draw(frame(false), params));
    std::printf(
        "ground ink: facing the light %.3f, turned from it %.3f; no ball (no light found): %.3f, %.3f\n",
        facing, turned, facingAlone, turnedAlone);
    EXPECT_LT(facing, facingAlone - 0.3 * params.groundTone)
        << "with the frame's light found, the plane facing it is toned lighter";
    EXPECT_GT(turned, facing + 0.1) << "the plane turned from the light stays darker";
}

// The automatic key of a sequence: a lit wall with a small bright ball rolling across it (a few per cent of
// the frame). The wall's drawing holds still from frame to frame: the key follows the frame's distribution,
// which a small object hardly moves.
TEST_F(Drawing, TheAutomaticKeyHoldsStillAcrossASequence) {
    std::vector<render::RenderedImage> frames;
    for (int frame = 0; frame < 6; ++frame) {
        const float cx = 40.0f + 22.0f * float(frame), cy = 100.0f;
        frames.push_back(draw(scene([&](uint32_t x, uint32_t y) {
                                  Surface s;
                                  const float dx = float(x) - cx, dy = float(y) - cy;
                                  const bool ball = dx * dx + dy * dy < 14.0f * 14.0f;
                                  s.id = ball ? 2.0f : 1.0f;
                                  s.depth = ball ? 8.0f : 10.0f;
                                  // A scene-linear wall, darker at the bottom, and a ball four times brighter.
                                  s.intensity = ball ? 3.0f : 0.2f + 0.6f * (1.0f - float(y) / float(kSide));
                                  return s;
                              }),
                              Params{}));
    }
    // The wall's pixels away from every position of the ball.
    size_t wall = 0, changed = 0;
    for (uint32_t y = 0; y < kSide; ++y)
        for (uint32_t x = 0; x < kSide; ++x) {
            if (y > 70 && y < 130) continue;
            for (size_t f = 1; f < frames.size(); ++f) {
                ++wall;
                const int a = frames[f - 1].rgba8[(size_t(y) * kSide + x) * 4];
                const int b = frames[f].rgba8[(size_t(y) * kSide + x) * 4];
                changed += std::abs(a - b) > 2;
            }
        }
    std::printf("automatic key: %.2f %% of the wall's pixels change by more than 2/255 from frame to frame\n",
                100.0 * double(changed) / double(wall));
    EXPECT_LE(double(changed) / double(wall), 0.02);
}

// No cliff: every tone parameter, stepped across its range, moves the picture's mean tone by small steps
// and never changes a large part of it at once. (Issue 25 found the coherent grain's frame flipping from
// paper to grey static between an oversaturation of 1.1 and 1.5 on a scene-linear render.)
TEST_F(Drawing, EveryToneParameterChangesTheToneGradually) {
    // Mostly a light wall of one scene-linear value (0.6, where the article's closure, at oversaturation
    // 1.5, turns to bare paper), with a ball shaded from 0 to 2 on it: the frame the issue found flipping
    // from paper to static as a parameter crossed that value.
    const render::HostGBuffer g = scene([](uint32_t x, uint32_t y) {
        Surface s;
        const float dx = float(x) - 96.0f, dy = float(y) - 96.0f;
        const bool ball = dx * dx + dy * dy < 40.0f * 40.0f;
        s.intensity = ball ? 2.0f * float(x - 56) / 80.0f : 0.6f;
        s.id = ball ? 2.0f : 1.0f;
        s.depth = ball ? 8.0f : 10.0f;
        return s;
    });
    struct Sweep {
        const char* name;
        float from, to;
        std::function<void(Params&, float)> set;
    };
    const std::vector<Sweep> sweeps = {
        // The default key takes any exposure in (the manual key's sensitivity is the white point's, below).
        {"exposure", -4.0f, 4.0f, [](Params& p, float v) { p.exposure = v; }},
        // From 1 up: below it the lights never reach the paper, and the frame darkens as steeply as the
        // article's (ambient + I) * oversaturation squared says.
        {"oversaturation", 1.0f, 3.0f, [](Params& p, float v) { p.oversaturation = v; }},
        {"ambient", 0.0f, 0.6f, [](Params& p, float v) { p.ambient = v; }},
        {"alpha", 0.5f, 5.0f, [](Params& p, float v) { p.alpha = v; }},
        {"white-point", 0.5f, 8.0f,
         [](Params& p, float v) {
             p.key = KeyMode::Manual;
             p.whitePoint = v;
         }},
        {"black-point", 0.0f, 0.4f,
         [](Params& p, float v) {
             p.key = KeyMode::Manual;
             p.whitePoint = 2.0f;
             p.blackPoint = v;
         }},
        {"key-gamma", 0.5f, 3.0f, [](Params& p, float v) { p.keyGamma = v; }},
        {"ground-lift", 0.0f, 1.0f, [](Params& p, float v) { p.groundLift = v; }},
        {"ground-tone", 0.0f, 1.0f, [](Params& p, float v) { p.groundTone = v; }},
    };
    constexpr int kSteps = 24;
    for (const Sweep& sweep : sweeps) {
        double largestStep = 0, largestFlip = 0;
        std::vector<uint8_t> previous;
        double previousMean = 0;
        for (int i = 0; i <= kSteps; ++i) {
            Params params;
            sweep.set(params, sweep.from + (sweep.to - sweep.from) * float(i) / float(kSteps));
            const render::RenderedImage image = draw(g, params);
            double mean = 0;
            size_t flipped = 0;
            for (size_t p = 0; p < image.rgba8.size(); p += 4) {
                mean += image.rgba8[p] / 255.0;
                if (!previous.empty()) flipped += std::abs(int(image.rgba8[p]) - int(previous[p])) > 64;
            }
            mean /= double(kSide) * kSide;
            if (!previous.empty()) {
                largestStep = std::max(largestStep, std::abs(mean - previousMean));
                largestFlip = std::max(largestFlip, double(flipped) / (double(kSide) * kSide));
            }
            previous = image.rgba8, previousMean = mean;
        }
        std::printf("%-26s largest step of the mean tone %.3f, largest share flipped %.3f\n", sweep.name,
                    largestStep, largestFlip);
        // A 24th of each range moves the mean by at most 0.15 and changes at most 2 % of the picture by a
        // quarter of the range.
        EXPECT_LE(largestStep, 0.15) << sweep.name;
        EXPECT_LE(largestFlip, 0.02) << sweep.name;
    }
}

} // namespace
} // namespace charcoal::testing
