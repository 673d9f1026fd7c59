// The drawing's lines (docs/drawing.md, "Lines"), as properties of rendered pictures of G-buffers built
// here: at occluding contours in the light and in the shadow, firm in the shadow and lost toward the
// light, and none at a cast shadow's edge.
#include "drawing_params.h"
#include "drawing_scene.h"

#include <algorithm>
#include <cstdio>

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

} // namespace
} // namespace charcoal::testing
