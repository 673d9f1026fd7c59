// The drawing's tone (docs/drawing.md, "The key", "Figure and ground"), as properties of rendered pictures
// of G-buffers built here: the ground lighter than the subject, toned plane by plane and left unfinished
// toward the margins; form shadows held at a half-tone; a key that holds still across a sequence; and no
// cliff in any tone parameter.
#include "drawing_params.h"
#include "drawing_scene.h"
#include "offline/imagediff/drawing_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

namespace charcoal::testing {
namespace {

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
    // Since blind panel 32 the ground's wash is laid in long strokes that keep three quarters of their ink
    // (kGroundMarks, charcoal.frag), so its lights carry a little over half the page's tone (0.109 of
    // 0.2, against 0.143 before) and stand at 1.56 times the subject's lights (2.0 before).
    const double tone = params.groundTone;
    EXPECT_GT(lights.ground, 0.4 * tone) << "the ground's lights carry the toned page";
    EXPECT_LT(lights.ground, tone) << "no darker than the page's tone";
    EXPECT_GT(lights.ground, 1.4 * lights.subject) << "the subject's lights read light against the ground";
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
    // The wash is laid in strokes since blind panel 32 (kGroundMarks, charcoal.frag), which are a texture of
    // their own (0.0067 with tooth 0), and rubbed onto the ridges by less (kWashTooth 0.4, not 0.9): the
    // tooth adds 0.0043 to it (0.0107 before the strokes).
    EXPECT_GT(ground, 0.008) << "the wash shows the tooth (a grey step of 2/255 on average at least)";
    EXPECT_GT(ground, 1.4 * groundFlat) << "the tooth shows in the wash beside the strokes";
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
        return 1.0 - meanGrey(drawing, x0, y0, 16, 16);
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

// The finish's edge is the strokes' ends (figure_ground.glsl, marksInk; blind panel 55, docs/drawing.md):
// toward the margins each of the ground's strokes ends on its own, and the rubbed tone between them is gone
// first, so where the drawing thins out its ink lies in strokes with bare paper between them - not a wash
// fading to the page under paler strokes, "a blurred, cloud-like blob". A frame of ground at one dark
// half-tone; its 8x8 blocks whose mean ink is 15 to 60 % of the middle block's are the edge, those within
// 90 % of it the middle. The measure is each part's contrast for its ink: the mean of |the ink's step to
// the next pixel| (across plus down) over the mean ink. Strokes ending on the paper have a step at each
// side; a feather's ink fades smoothly. Measured: 2.42 times the middle's, against 1.63 with the strokes
// kept or dropped by their patch over a feathered wash (the finish before panel 55).
TEST_F(Drawing, TheGroundsEdgeIsItsStrokesEndingNotAFeatheredWash) {
    const render::HostGBuffer g = scene([](uint32_t, uint32_t) {
        Surface s;
        s.ground = 1.0f;
        s.intensity = 0.05f;
        return s;
    });
    const render::RenderedImage drawing = draw(g, Params{});
    auto ink = [&](uint32_t x, uint32_t y) { return 1.0 - grey(drawing, x, y); };
    constexpr uint32_t kBlock = 8, kBlocks = kSide / kBlock;
    struct Part {
        double ink = 0, steps = 0;
        int blocks = 0;
    };
    auto blockInk = [&](uint32_t bx, uint32_t by) {
        return 1.0 - meanGrey(drawing, bx * kBlock, by * kBlock, kBlock, kBlock);
    };
    const double middleMean = blockInk(kBlocks / 2, kBlocks / 2);
    Part middle, edge;
    for (uint32_t by = 0; by < kBlocks; ++by)
        for (uint32_t bx = 0; bx < kBlocks; ++bx) {
            const double mean = blockInk(bx, by);
            Part* part = mean >= 0.9 * middleMean                                ? &middle
                         : mean >= 0.15 * middleMean && mean <= 0.6 * middleMean ? &edge
                                                                                 : nullptr;
            if (!part) continue;
            ++part->blocks;
            for (uint32_t y = by * kBlock; y < (by + 1) * kBlock; ++y)
                for (uint32_t x = bx * kBlock; x < (bx + 1) * kBlock; ++x) {
                    part->ink += ink(x, y);
                    if (x + 1 < kSide && y + 1 < kSide)
                        part->steps +=
                            std::abs(ink(x + 1, y) - ink(x, y)) + std::abs(ink(x, y + 1) - ink(x, y));
                }
        }
    ASSERT_GE(edge.blocks, 16) << "the frame has an edge to measure";
    ASSERT_GE(middle.blocks, 16);
    const double crispness = (edge.steps / edge.ink) / (middle.steps / middle.ink);
    std::printf("contrast for the ink: the edge's (%d blocks) %.2f times the middle's (%d blocks)\n",
                edge.blocks, crispness, middle.blocks);
    EXPECT_GT(crispness, 2.1)
        << "the drawing's edge is its strokes ending on the paper, not a feathered wash";
}

// A ball lit from the upper left, its shadow side turned from the light, and a band of cast shadow across
// its lit side (the light there blocked: the ambient alone, as dark as the shadow side). The key finds the
// light in the frame (tone_key.frag) and draws the form shadow as a half-tone, lighter than the cast
// shadow at the same intensity, which keeps its dark; with Params::formShadows = 0 the two are drawn alike.
TEST_F(Drawing, AFormShadowIsHeldAtAHalfToneACastShadowKeepsItsDark) {
    const float lx = -0.6f, ly = 0.45f, lz = 0.66f; // unit, towards the light (y up in the normal)
    enum Region { kNone, kForm, kCast };
    std::vector<Region> region(size_t(kSide) * kSide, kNone);
    const render::HostGBuffer g = ballOnPaper(96.0f, 96.0f, 90.0f, [&](Surface& s, uint32_t x, uint32_t y) {
        const float facing = s.nx * lx + s.ny * ly + s.nz * lz;
        const bool cast = facing > 0.3f && s.ny > -0.15f && s.ny < 0.15f;
        s.intensity = 0.05f + (cast ? 0.0f : 0.9f * std::max(facing, 0.0f));
        region[size_t(y) * kSide + x] = cast ? kCast : facing < -0.3f ? kForm : kNone;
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
    // Relative: the wash is laid in strokes (blind panel 32), so both inks are about 0.75 of the page's tone
    // before the strokes (0.071 against 0.141 then, 0.053 against 0.106 now).
    EXPECT_LT(facing, 0.6 * facingAlone)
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

// A shadow cast on the ground is laid in marks as the subject's darks are, not airbrushed (blind panel 27,
// docs/drawing.md), where the ground's lights stay the looser wash. A ground plane lit but for a shadow
// cast across its middle, and the same intensities on a subject: the texture of the marks (the mean
// difference of the drawing from its blur) in the ground's shadow is most of the subject's at the same
// intensity.
TEST_F(Drawing, AShadowCastOnTheGroundIsLaidInMarks) {
    auto plane = [](float ground) {
        return scene([ground](uint32_t x, uint32_t y) {
            Surface s;
            s.ground = ground;
            s.intensity = x >= 40 && x < 152 && y >= 56 && y < 136 ? 0.15f : 0.8f;
            return s;
        });
    };
    Params params;
    params.vignette = 0.0f; // drawn to the edges: the finish would thin the ground's marks
    auto texture = [&](const render::RenderedImage& drawing, uint32_t x0, uint32_t y0) {
        std::vector<float> v(size_t(kSide) * kSide);
        for (uint32_t y = 0; y < kSide; ++y)
            for (uint32_t x = 0; x < kSide; ++x)
                v[size_t(y) * kSide + x] = float(grey(drawing, x, y));
        const std::vector<float> blurred = imagediff::gaussianBlur(v, kSide, kSide, 2.0f);
        double sum = 0;
        for (uint32_t y = y0; y < y0 + 48; ++y)
            for (uint32_t x = x0; x < x0 + 48; ++x)
                sum += std::abs(v[size_t(y) * kSide + x] - blurred[size_t(y) * kSide + x]);
        return sum / (48.0 * 48.0);
    };
    const render::RenderedImage ground = draw(plane(1.0f), params), subject = draw(plane(0.0f), params);
    const double shadowOnGround = texture(ground, 72, 72), shadowOnSubject = texture(subject, 72, 72);
    const double lightOnGround = texture(ground, 72, 144);
    std::printf("marks' texture: the ground's cast shadow %.4f, the subject's at its intensity %.4f; the "
                "ground's light %.4f\n",
                shadowOnGround, shadowOnSubject, lightOnGround);
    EXPECT_GE(shadowOnGround, 0.7 * shadowOnSubject) << "the cast shadow on the ground is laid in marks";
    EXPECT_GE(shadowOnGround, 2.0 * lightOnGround) << "the ground's lights stay a wash";
}

// The contact accents (Params::contact; blind panel 29, docs/drawing.md): a box standing on a receding
// floor before a wall, all lit alike. With the accents the floor at the box's foot is drawn darker than
// without them, the floor away from the box is not, nor is the crease where the floor meets the wall (two
// planes of the ground); and the accent deepens gradually as Params::contact rises.
// The shadow on the page (Params::groundShadow; figure_ground.glsl, pageShadow): a ball standing on bare
// paper, lit from the upper left or the upper right, takes a pool of tone on the paper beneath it that
// falls away from the light; none with the option at 0; and a frame whose ground covers it (a box on a
// floor) is drawn alike with or without it, to the bit.
TEST_F(Drawing, AnObjectOnBarePaperStandsOnAShadowCastAwayFromTheLight) {
    auto ball = [](float lx) {
        const float ly = 0.45f, lz = 0.66f;
        return ballOnPaper(96.0f, 80.0f, 56.0f, [=](Surface& s, uint32_t, uint32_t) {
            s.intensity = 0.05f + 0.9f * std::max(s.nx * lx + s.ny * ly + s.nz * lz, 0.0f);
        });
    };
    struct Page {
        double left, right, far; // below the ball's base, left and right of its middle; paper far from it
    };
    auto page = [&](const render::HostGBuffer& g, float shadow) {
        Params params;
        params.groundShadow = shadow;
        const render::RenderedImage image = draw(g, params);
        // The ball's base is row 136; its middle column 96.
        return Page{meanGrey(image, 40, 138, 56, 14), meanGrey(image, 96, 138, 56, 14),
                    meanGrey(image, 4, 4, 40, 20)};
    };
    const Page fromLeft = page(ball(-0.6f), 1.0f), fromRight = page(ball(0.6f), 1.0f);
    const Page none = page(ball(-0.6f), 0.0f);
    std::printf(
        "below the ball, left and right of its middle, paper far from it: lit from the left %.3f %.3f "
        "%.3f, from the right %.3f %.3f %.3f, with no shadow %.3f %.3f %.3f\n",
        fromLeft.left, fromLeft.right, fromLeft.far, fromRight.left, fromRight.right, fromRight.far,
        none.left, none.right, none.far);
    EXPECT_LT(fromLeft.right, fromLeft.far - 0.04) << "the paper beneath the ball takes a shadow";
    EXPECT_LT(fromLeft.right, fromLeft.left - 0.03) << "lit from the left, it falls to the right";
    EXPECT_LT(fromRight.left, fromRight.right - 0.03) << "lit from the right, it falls to the left";
    EXPECT_NEAR(none.right, none.far, 0.03) << "groundShadow 0: the paper beneath it is the paper";
    EXPECT_NEAR(none.left, none.far, 0.03) << "groundShadow 0: the paper beneath it is the paper";

    const render::HostGBuffer floor = squareOnGround([](uint32_t y) { return 0.2f + 0.004f * float(y); });
    Params off;
    off.groundShadow = 0.0f;
    EXPECT_EQ(draw(floor, Params{}).rgba8, draw(floor, off).rgba8) << "a frame its ground covers takes none";
}

// What the G-buffer holds where nothing is covered is not the drawing's: NaN in every channel there (an
// engine's cleared garbage) draws what zeros draw, to the byte: the ball's marks near its silhouette, whose
// UV is read a few pixels either side (smooth_uv.glsl), and the shadow set on the page beside it.
TEST_F(Drawing, WhatLiesUnderNoCoverageDoesNotReachThePicture) {
    auto withBackground = [](float value) {
        render::HostGBuffer g = ballOnPaper(96.0f, 80.0f, 56.0f, [](Surface& s, uint32_t, uint32_t) {
            s.intensity = 0.05f + 0.9f * std::max(-0.6f * s.nx + 0.45f * s.ny + 0.66f * s.nz, 0.0f);
        });
        for (size_t p = 0; p < size_t(kSide) * kSide; ++p) {
            if (g.normalCoverage[p * 4 + 3] > 0.0f) continue;
            for (int c = 0; c < 4; ++c) {
                if (c < 3) g.normalCoverage[p * 4 + c] = value;
                g.intensityUv[p * 4 + c] = value, g.objects[p * 4 + c] = value;
            }
        }
        return g;
    };
    const render::RenderedImage clean = draw(withBackground(0.0f), Params{});
    EXPECT_EQ(draw(withBackground(std::numeric_limits<float>::quiet_NaN()), Params{}).rgba8, clean.rgba8);
    EXPECT_EQ(draw(withBackground(1e30f), Params{}).rgba8, clean.rgba8);
}

TEST_F(Drawing, AnObjectStandingOnTheGroundDarkensItsFootNotTheGroundsOwnCrease) {
    // The floor's inverse depth is linear down the frame (a plane), the wall's and the box's front constant;
    // the box's foot, at row 150, is as deep as the floor there.
    auto floorDepth = [](float y) { return 1200.0f / (y + 20.0f); };
    const render::HostGBuffer g = scene([&](uint32_t x, uint32_t y) {
        Surface s;
        s.intensity = 0.4f; // lit, (ambient + 0.4) * oversaturation 0.75: a light half-tone
        s.ground = 1.0f;
        if (x >= 72 && x < 120 && y >= 100 && y < 150) {
            s.id = 2.0f, s.ground = 0.0f, s.depth = floorDepth(150.0f);
        } else if (y < 80) {
            s.id = 3.0f, s.depth = floorDepth(80.0f);
        } else {
            s.id = 1.0f, s.depth = floorDepth(float(y)), s.nx = 0.0f, s.ny = 1.0f, s.nz = 0.0f;
        }
        return s;
    });
    struct Bands {
        double foot, away, crease;
    };
    auto bands = [&](float contact) {
        Params params = asLit();
        params.vignette = 0.0f; // drawn to the edges: the finish would fade the ground at the margins
        params.contact = contact;
        const render::RenderedImage image = draw(g, params);
        // The 6 rows below the foot, across the box; the same rows left of it; 4 rows either side of the
        // floor meeting the wall, left of the box.
        return Bands{meanGrey(image, 76, 150, 40, 6), meanGrey(image, 8, 150, 40, 6),
                     meanGrey(image, 8, 76, 40, 8)};
    };
    const Bands without = bands(0.0f), with = bands(1.0f);
    std::printf(
        "the floor at the box's foot %.3f -> %.3f with the accents, away from it %.3f -> %.3f, at the "
        "floor meeting the wall %.3f -> %.3f\n",
        without.foot, with.foot, without.away, with.away, without.crease, with.crease);
    EXPECT_LT(with.foot, without.foot - 0.1) << "the foot of the box takes a dark accent";
    EXPECT_NEAR(with.away, without.away, 0.02) << "the floor away from the box is untouched";
    EXPECT_NEAR(with.crease, without.crease, 0.02) << "the ground's own crease takes no accent";
    double previous = without.foot, largestStep = 0;
    for (int i = 1; i <= 24;
         ++i) { // a 24th of the range a step, as EveryToneParameterChangesTheToneGradually
        const double foot = bands(3.0f * float(i) / 24.0f).foot;
        EXPECT_LE(foot, previous + 0.01)
            << "contact " << 3.0f * float(i) / 24.0f << ": a deeper accent is darker";
        largestStep = std::max(largestStep, previous - foot);
        previous = foot;
    }
    std::printf("the largest step of the foot's tone over a 24th of the range %.3f\n", largestStep);
    EXPECT_LE(largestStep, 0.15) << "the accent deepens gradually";

    // White chalk on toned paper (Params::medium light, the white-chalk preset's colours) lays the light:
    // a contact, dark, takes less chalk, so it is darker, toward the paper's blue-grey.
    auto chalkFoot = [&](float contact) {
        Params params = asLit();
        params.medium = Medium::Light;
        params.inkColor = {0.95f, 0.94f, 0.9f};
        params.paperColor = {0.16f, 0.19f, 0.24f};
        params.vignette = 0.0f;
        params.contact = contact;
        return meanGrey(draw(g, params), 76, 150, 40, 6);
    };
    const double chalkWithout = chalkFoot(0.0f), chalkWith = chalkFoot(1.0f);
    std::printf("in white chalk, the box's foot %.3f -> %.3f with the accents\n", chalkWithout, chalkWith);
    // The ground's lift has taken most of the floor's chalk already: a tenth of what is left, at least.
    EXPECT_LT(chalkWith, chalkWithout - 0.1 * (chalkWithout - 0.16))
        << "the contact takes less chalk: darker, toward the paper";

    // A plane of the subject receding to the frame's edge, no ground mask: no hollow anywhere, so no
    // accent, the frame's edge included (a tap clamped to it would make the plane's slope read as one).
    const render::HostGBuffer plane = scene([&](uint32_t, uint32_t y) {
        Surface s;
        s.intensity = 0.4f;
        s.depth = floorDepth(float(y) + 100.0f);
        return s;
    });
    auto edge = [&](float contact) {
        Params params = asLit();
        params.contact = contact;
        params.vignette = 0.0f;
        return meanGrey(draw(plane, params), 16, 0, 160, 12);
    };
    EXPECT_NEAR(edge(1.0f), edge(0.0f), 0.01) << "a receding plane takes no accent at the frame's edge";
}

} // namespace
} // namespace charcoal::testing
