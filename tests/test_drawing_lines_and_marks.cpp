// The drawing's lines and marks (docs/drawing.md, "Lines", "Marks with a direction"), as properties of
// rendered pictures of G-buffers built here: lines at occluding contours in the light and in the shadow,
// firm in the shadow and lost toward the light, and none at a cast shadow's edge; marks nested by tone, at
// the stroke angle, with a floor's perspective or round a cylinder, strokes rather than a mottle, and the
// same from half-float UVs as from float ones.
#include "drawing_params.h"
#include "drawing_scene.h"
#include "offline/imagediff/drawing_metrics.h"
#include "stroke_orientation.h"

#include <half.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

namespace charcoal::testing {
namespace {

// A square at depth 5 in front of a wall at depth 10, both lit on the left half of the picture and in
// shadow on the right: the square's contour is an occluding one in both.
render::HostGBuffer squareInLightAndShadow() {
    return scene([](uint32_t x, uint32_t y) {
        Surface s;
        const bool square = x >= 48 && x < 144 && y >= 48 && y < 144;
        s.depth = square ? 5.0f : 10.0f;
        s.id = square ? 2.0f : 1.0f;
        s.intensity = x < 96 ? 0.95f : 0.12f;
        return s;
    });
}

// The lines alone (their debug view) ink the square's contour in both halves, firmer in the shadow, and
// never lose the lit side: a silhouette in the light keeps a line.
TEST_F(Drawing, LinesAppearAtOccludingContoursInTheLightAndInTheShadow) {
    const render::HostGBuffer g = squareInLightAndShadow();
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

// The contour's weight follows the tone (Params::lineWidth, lineBreaks; blind panel 27, docs/drawing.md): on
// the square in light and shadow, the edge in the shadow is firm - unbroken along its length - and as wide
// as a line in the darks is, where the edge in the light is a thinner line, lost over stretches.
TEST_F(Drawing, AContourIsFirmAndWideInTheShadowThinAndBrokenInTheLight) {
    const render::HostGBuffer g = squareInLightAndShadow();
    Params params;
    params.debugView = DebugView::Lines;
    params.lineWidth = 16.0f; // three pixels of this 192-line picture
    const render::RenderedImage lines = draw(g, params);
    // Along the edge (rows 56 to 136), the share of rows whose line reaches half ink, and the mean count of
    // pixels across it with a quarter ink or more, over the square's pixels within 6 of its edge.
    struct Edge {
        double found = 0, width = 0;
    };
    auto edge = [&](uint32_t from, int step) {
        Edge e;
        for (uint32_t y = 56; y < 136; ++y) {
            double most = 0;
            for (int i = 0; i < 6; ++i) {
                const double ink = 1.0 - grey(lines, uint32_t(int(from) + i * step), y);
                most = std::max(most, ink);
                e.width += ink >= 0.25;
            }
            e.found += most >= 0.5;
        }
        e.found /= 80.0, e.width /= 80.0;
        return e;
    };
    const Edge light = edge(48, 1), shadow = edge(143, -1);
    std::printf(
        "contour in the light: found on %.0f %% of its rows, %.2f px wide; in the shadow: %.0f %%, %.2f "
        "px\n",
        100.0 * light.found, light.width, 100.0 * shadow.found, shadow.width);
    EXPECT_GE(shadow.found, 0.97) << "the contour in shadow is unbroken";
    EXPECT_GE(shadow.width, 2.5) << "the contour in shadow is as wide as a line in the darks";
    EXPECT_LE(light.width, 0.6 * shadow.width) << "toward the light the line thins";
    EXPECT_LE(light.found, 0.9) << "toward the light the line is lost over stretches";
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
        const StrokeOrientation o = strokeOrientation(marks, 0, 0, kSide, kSide);
        const double strokes = o.degrees, coherence = o.coherence;
        std::printf("stroke angle %.0f: the marks run at %.1f degrees, coherence %.2f\n", angle, strokes,
                    coherence);
        EXPECT_NEAR(strokes, angle, 10.0);
        EXPECT_GE(coherence, 0.3);
    }
}

// The ground's strokes run with its planes (Params::strokePlanes; blind panels 33 and 34, docs/drawing.md):
// a level pinhole view of a floor below the eye, its horizon the frame's middle row, and a wall facing the
// view above it, both ground at one mid-tone. On the floor's right the strokes run up and left toward the
// vanishing point in the middle of the horizon (about -48 degrees), where the hand's angle is 45; on the
// wall facing the view they keep the hand's angle. With strokePlanes 0 the floor's right keeps the hand's.
TEST_F(Drawing, TheGroundsStrokesRunIntoAFloorsPerspective) {
    const Params base = asLit();
    const float intensity = std::pow(0.55f, 1.0f / base.alpha) / base.oversaturation - base.ambient;
    const render::HostGBuffer g = scene([intensity](uint32_t, uint32_t y) {
        Surface s;
        s.intensity = intensity, s.ground = 1.0f;
        const float below = float(y) + 0.5f - 0.5f * float(kSide); // pixels below the horizon
        if (below > 4.0f) {
            // The floor, 2 units below an eye of focal length 230 px: its inverse depth is linear in y.
            s.id = 1.0f, s.depth = 2.0f * 230.0f / below;
            s.nx = 0.0f, s.ny = 1.0f, s.nz = 0.0f;
        } else {
            s.id = 3.0f, s.depth = 120.0f; // the wall behind, facing the view
        }
        return s;
    });
    Params params = base;
    params.strokeFollow = 0; // no isophote to follow: the planes alone
    params.strokeJitter = 0; // nor the hand's slow drift
    params.strokeSpacing = 16.0f;
    params.strokeLength = 64.0f;
    params.tooth = 0.0f;
    params.vignette = 0.0f; // the ground drawn to the frame's edges
    params.debugView = DebugView::Marks;
    const render::RenderedImage planes = draw(g, params);
    const StrokeOrientation floorRight = strokeOrientation(planes, 128, 140, 60, 48);
    const StrokeOrientation wall = strokeOrientation(planes, 8, 8, 176, 72);
    Params flat = params;
    flat.strokePlanes = 0.0f;
    const StrokeOrientation floorRightFlat = strokeOrientation(draw(g, flat), 128, 140, 60, 48);
    std::printf(
        "the floor's right: %.1f degrees (coherence %.2f), %.1f with strokePlanes 0; the wall: %.1f\n",
        floorRight.degrees, floorRight.coherence, floorRightFlat.degrees, wall.degrees);
    // Toward (96, 96) from the rectangle's centre (158, 164): 62 left, 68 up.
    EXPECT_NEAR(floorRight.degrees, -std::atan2(68.0, 62.0) * 180.0 / std::numbers::pi, 15.0);
    EXPECT_GE(floorRight.coherence, 0.2);
    EXPECT_NEAR(wall.degrees, 45.0, 12.0) << "a plane facing the view keeps the hand's angle";
    EXPECT_NEAR(floorRightFlat.degrees, 45.0, 12.0) << "strokePlanes 0: the hand's angle on the floor too";
}

// The subject's strokes wrap round its forms (Params::strokeWrap; blind panels 43 to 50, docs/drawing.md):
// an upright cylinder, its depth rounding away from the view across the frame, before a wall, at one
// mid-tone (no isophote to follow). Its cross-contours, the sections of the tilted planes (a view from a
// little above), run level across its middle and dip toward it from either side, as a ring's near half
// does seen from above: on its left the strokes run down to the right, on its right up. With strokeWrap 0
// they keep the hand's angle everywhere.
TEST_F(Drawing, TheSubjectsStrokesWrapRoundACylinder) {
    const Params base = asLit();
    const float intensity = std::pow(0.6f, 1.0f / base.alpha) / base.oversaturation - base.ambient;
    constexpr float kRadius = 80.0f, kAxisDepth = 10.0f, kFocal = 230.0f;
    const render::HostGBuffer g = scene([intensity](uint32_t x, uint32_t) {
        Surface s;
        s.intensity = intensity;
        const float u = float(x) + 0.5f - 0.5f * float(kSide); // pixels right of the axis
        if (std::abs(u) < kRadius) {
            const float bulge = std::sqrt(kRadius * kRadius - u * u);
            s.id = 2.0f, s.depth = kAxisDepth - bulge * kAxisDepth / kFocal;
            s.nx = u / kRadius, s.ny = 0.0f, s.nz = bulge / kRadius;
        } else {
            s.id = 1.0f, s.depth = 20.0f, s.ground = 1.0f; // the wall behind
        }
        return s;
    });
    Params params = base;
    params.strokeWrap = 1.0f;
    params.strokeFollow = 0; // no isophote: the cross-contours alone
    params.strokeJitter = 0;
    params.strokeSpacing = 32.0f;
    params.strokeLength = 128.0f;
    params.tooth = 0.0f;
    params.vignette = 0.0f;
    params.debugView = DebugView::Marks;
    const render::RenderedImage wrapped = draw(g, params);
    const StrokeOrientation left = strokeOrientation(wrapped, 28, 76, 32, 40);
    const StrokeOrientation middle = strokeOrientation(wrapped, 80, 76, 32, 40);
    const StrokeOrientation right = strokeOrientation(wrapped, 132, 76, 32, 40);
    Params hand = params;
    hand.strokeWrap = 0.0f;
    const render::RenderedImage handOnly = draw(g, hand);
    const StrokeOrientation leftHand = strokeOrientation(handOnly, 28, 76, 32, 40);
    const StrokeOrientation rightHand = strokeOrientation(handOnly, 132, 76, 32, 40);
    std::printf("wrapped: left %.1f, middle %.1f, right %.1f degrees (coherence %.2f %.2f %.2f); "
                "strokeWrap 0: left %.1f, right %.1f\n",
                left.degrees, middle.degrees, right.degrees, left.coherence, middle.coherence,
                right.coherence, leftHand.degrees, rightHand.degrees);
    EXPECT_NEAR(middle.degrees, 0.0, 12.0) << "level across the cylinder's middle";
    EXPECT_LT(left.degrees, -12.0) << "down to the right on its left";
    EXPECT_GT(left.degrees, -60.0);
    EXPECT_GT(right.degrees, 12.0) << "up to the right on its right";
    EXPECT_LT(right.degrees, 60.0);
    for (const StrokeOrientation& o : {left, middle, right})
        EXPECT_GE(o.coherence, 0.2);
    EXPECT_NEAR(leftHand.degrees, 45.0, 12.0) << "strokeWrap 0: the hand's angle";
    EXPECT_NEAR(rightHand.degrees, 45.0, 12.0) << "strokeWrap 0: the hand's angle";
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

} // namespace
} // namespace charcoal::testing
