// The marks (Params::marks, strokeSpacing, strokeLength, strokeAngle, strokeJitter, strokeFollow;
// docs/drawing.md, "Marks"): the tone laid as a draughtsman lays it, in patches of parallel strokes of
// charcoal, each patch at the hand's angle give or take, or along the form, each stroke pressed at its
// start and lifted at its end. Darker tones add a second and a third direction over the first (tonal art
// maps' nesting: Praun, Hoppe, Webb and Finkelstein 2001; Webb, Praun, Finkelstein and Hoppe 2002 for the
// fine steps of tone), and within a direction a darker tone only widens and deepens the strokes already
// there, never moves one.
//
// The patches are placed on the surface (surface_frame.glsl): a jittered lattice of the anchor's
// coordinates, one patch per cell, so they move with the surface. Their size is in screen pixels: the
// lattice is the octave of the anchor whose cells measure a patch on screen, and the two octaves nearest
// that size cross-fade by the fraction of the surface's scale (Benard et al. 2009's infinite zoom), so a
// dolly neither stretches the strokes nor packs them. Each pixel reads the 3x3 cells around it: with
// centres jittered by a third of a cell, every patch within 1.17 cells of the pixel, and a patch reaches
// at most 1.07 cells from its centre.
// Needs: hash.glsl, surface_frame.glsl, figure_ground.glsl (the finish), drawing, pc.

const int kMarkLayers = 3;

// Each layer's darkness from which it is laid and its turn from the hand's direction: the first direction
// alone in the light mid-tones, the cross-hatch from the middle of the range, the third in the darks.
const float kLayerStart[kMarkLayers] = float[](0.1, 0.7, 0.86);
const float kLayerTurn[kMarkLayers] = float[](0.0, -1.05, 0.62);
// Their cosines and sines, spelled out: a CPU rasterizer would otherwise evaluate them per pixel.
const float kLayerCos[kMarkLayers] = float[](1.0, 0.49757, 0.81388);
const float kLayerSin[kMarkLayers] = float[](0.0, -0.86742, 0.58104);

// The marks' tone curve (shared/marks_curve.h): the darkness the strokes are laid at, so that their mean ink
// is the darkness to draw.
#include "shared/marks_curve.h"

float marksDarkness(float darkness) {
    float at = clamp(darkness, 0.0, 1.0) * 10.0;
    int i = min(int(at), int(kMarksCurveSteps) - 2);
    return mix(kMarksCurve[i], kMarksCurve[i + 1], at - float(i));
}

// The charcoal rubbed in under the darks' strokes, at the darkest (marksInk). 0.35, not 0.55: the two were
// judged side by side in blind panel 16 and first in five and three of nine rankings.
const float kRubbedUnderDarks = 0.35;

// How far a patch's centre strays from its cell's, in cells.
const float kPatchJitter = 0.33;
// How much longer and wider apart the ground's strokes are than the subject's, where the pixel is wholly
// ground: 2.2 times (1.6 before blind panel 32: the wall laid in long drags of the side of the stick).
const float kGroundLoose = 1.2;

// Where the stick skips the page (its height along the stroke, in the fine height's deviations): the
// valleys below kToothLow take none, those above kToothHigh all; both fall as the tone darkens (by
// kToothFill at the darkest), so a darker tone fills more of them (a skip only ever fills: nesting), but
// the darkest keep some: the paper's flecks through compressed charcoal, and the article's "grain strongest
// in the darks" (Look.DarkestThirdHasTwiceTheGrainOfTheBrightestThird).
const float kToothFill = 0.15;
const float kToothLow = -1.0, kToothHigh = -0.6;

// One stroke's ink at local coordinates (along, across) in screen pixels from its patch's centre, for a
// patch `halfSize` pixels either side of its centre (along its strokes, and across them) whose strokes are
// `spacing` apart; `h` is the patch's
// hash and `press` the layer's pressure (its darkness to the 0.6). The pressure is the darkness: a light
// tone is laid as thin, pale strokes, a dark one as broad, full ones, so a darker tone only widens and
// deepens the marks already there (nesting) and a slow change of tone changes them slowly. `skip`: the
// tooth (Params::tooth). One hash for the stroke, its bytes its random values. `keep`: the share of the
// strokes drawn at this pixel (toward the finish, figure_ground.glsl); each stroke has a draw of its own
// and ends where the share falls below it.
float strokeInk(vec2 local, uint h, float spacing, vec2 halfSize, float layerPress, float keep) {
    // The stroke nearest the pixel across the patch, within the patch's width.
    float widest = max(floor(halfSize.y / spacing), 0.0);
    float index = clamp(round(local.y / spacing), -widest, widest);
    uint hs = pcgHash(h + uint(int(index) + 8));
    vec4 u = bytesOf(hs);
    // Toward the finish each stroke ends on its own, where the share drawn falls below its draw, lifted over
    // kFinishTaper of the share: the share is the pixel's, so the stroke runs on to its own line across the
    // finish instead of standing or going whole with its patch (and no noise is evaluated per patch).
    float ends =
        keep < 1.0 ? smoothstep(0.0, kFinishTaper, keep * (1.0 + kFinishTaper) - unitOf(nextHash(hs))) : 1.0;
    if (ends <= 0.0) return 0.0;
    // Strokes of 75 to 100 % of the patch's length, placed along it at random: a patch's strokes cover about
    // the same share of it as the next patch's, so an even tone stays even.
    float length = halfSize.x * (0.75 + 0.25 * u.y);
    float t = (local.x - (u.z - 0.5) * 2.0 * (halfSize.x - length)) / length; // -1 .. 1 over the stroke
    if (abs(t) >= 1.0) return 0.0;
    // The stroke bows a little, as an arm's arc does, and sits a little off its slot.
    float centre = (index + (u.w - 0.5) * 0.3) * spacing + (u.y - 0.5) * 0.4 * spacing * t * t;
    // Pressed at the start (t = -1), lifted towards the end: the width and the ink follow the pressure,
    // and each stroke is pressed a little differently. A dark layer is pressed to the end (a lifted end in
    // every stroke of a dark passage left pale blotches across it: blind panel 16, docs/drawing.md).
    float lift = 1.0 - smoothstep(0.2, 1.0, t) * (1.0 - 0.6 * layerPress);
    float press = layerPress * smoothstep(-1.0, -0.6, t) * lift * (0.8 + 0.2 * u.x);
    // How much charcoal reaches the page across the stroke: a soft profile, wider and fuller as it is
    // pressed, but never past half the spacing, so the strokes of a dark passage stay apart and it keeps
    // their direction (widened until they closed, the darks read as "granite mottle": panels 12 to 15). A
    // stick dragged over the page breaks into streaks along its path where the grains catch and skip (a
    // value noise along the stroke, on the stroke itself, so the streaks move with it).
    float halfWidth = spacing * (0.2 + 0.3 * press);
    float across = abs(local.y - centre);
    float profile = 1.0 - smoothstep(0.35 * halfWidth, halfWidth + 0.5, across);
    float reached = profile * (0.45 + 0.55 * press);
    float along = local.x * 0.12 / drawing.hand.w, cell = floor(along), f = along - cell;
    float streak = mix(unitOf(pcgHash(hs + uint(int(cell) & 0xffff))), unitOf(pcgHash(hs + uint(int(cell + 1.0) & 0xffff))),
                       f * f * (3.0 - 2.0 * f)) - 0.5;
    float caught = smoothstep(0.15, 0.65, reached + 0.55 * streak);
    // A light touch leaves a paler grey as well as fewer grains.
    return caught * (0.1 + 0.9 * press * press) * smoothstep(0.0, 0.35, press) * ends;
}

// The page's height as the stick meets it: on wove paper the mean of the fine height along the stroke
// (shared/drawing_params.h), so a valley the charcoal skips is a short streak the way the stroke runs, not a
// round speck of the page's own grain, and of that only the page's fine grain (kToothFine: its small pits,
// not its broad valleys); on laid paper the height at the pixel, whose ribs streak the ink across any
// stroke (Params::paperPattern).
float heightAlongStroke(ivec2 pixel, vec2 direction) {
    // Clamped to the rendered extent, not the image's (a viewer's page is baked for its largest window):
    // the same pixels read whatever the image around them.
    ivec2 last = ivec2(pc.frame.yz) - 1;
    float here = imageLoad(paperHeight, pixel).r;
    if (drawing.page.z != 0.0) return here;
    float sum = here;
    for (int k = 1; k <= kToothAlongHalfTaps; ++k) {
        ivec2 step = ivec2(round(direction * (kToothAlongStep * float(k))));
        sum += imageLoad(paperHeight, clamp(pixel + step, ivec2(0), last)).r +
               imageLoad(paperHeight, clamp(pixel - step, ivec2(0), last)).r;
    }
    int reach = int(kToothFineReach);
    float coarse = 0.25 * (imageLoad(paperHeight, clamp(pixel + ivec2(reach, 0), ivec2(0), last)).r +
                           imageLoad(paperHeight, clamp(pixel - ivec2(reach, 0), ivec2(0), last)).r +
                           imageLoad(paperHeight, clamp(pixel + ivec2(0, reach), ivec2(0), last)).r +
                           imageLoad(paperHeight, clamp(pixel - ivec2(0, reach), ivec2(0), last)).r);
    return (sum / float(2 * kToothAlongHalfTaps + 1) - coarse) * kToothFine;
}

// The ink of the marks at a pixel: `darkness` 1 - the tone to draw, `direction` the strokes' direction on
// screen (pixels, y down, unit), `ground` how much the pixel is ground (looser marks), `keep` the share of
// the strokes drawn here (1 but toward the finish of the ground: figure_ground.glsl; the rubbed ink between
// and under them goes with it), `pixel` where the page's height is read (heightAlongStroke).
float marksInk(SurfaceFrame f, float darkness, vec2 direction, float ground, float keep, ivec2 pixel) {
    // Past where the last stroke ends (the finish) nothing is laid: no layer's loop is entered there.
    darkness = keep > 0.0 ? marksDarkness(darkness) : 0.0;
    if (darkness <= kLayerStart[0]) return 0.0;
    float loose = 1.0 + kGroundLoose * ground;
    float spacing = drawing.marks.y * loose, patchSize = 2.0 * drawing.marks.z * loose;
    // The lattice octave whose cells are a quarter of the stroke length to a half on screen, and the next
    // (a half to one): a patch's strokes run about two cells.
    float k = f.octave + log2(patchSize) - 1.0;
    float k0 = floor(k), t = k - k0;
    // The hand's angle drifts slowly across the drawing (a noise of the surface some 250 pixels of a
    // 1080-line image across) and a little from patch to patch, so neighbouring patches run nearly parallel
    // and the hatching does not break into a patchwork.
    float drift = (surfaceNoise(f, 250.0 * drawing.hand.w, 0x7f4a7c15u) - 0.5) * 2.0 * drawing.hand.z;
    float cd = cos(drift), sd = sin(drift);
    direction = vec2(cd * direction.x - sd * direction.y, sd * direction.x + cd * direction.y);
    float ink = 0.0;
    for (int layer = 0; layer < kMarkLayers; ++layer) {
        float start = kLayerStart[layer];
        if (darkness <= start) break;
        float layerDarkness = (darkness - start) / (1.0 - start);
        float ct = kLayerCos[layer], st = kLayerSin[layer];
        vec2 layerDirection = vec2(ct * direction.x - st * direction.y, st * direction.x + ct * direction.y);
        // The layer's ink: the patches reaching the pixel, each weighed by how far inside it the pixel is
        // (a window that falls to 0 at its edge, sharpened) and by its octave's share, normalised by the
        // weights, so the tone does not depend on how many patches overlap here and a patch fades into the
        // next rather than ending on a seam; the octaves cross-fade as the distance changes.
        float inkSum = 0.0, weightSum = 0.0;
        float layerPress = pow(layerDarkness, 0.6);
        for (int octave = 0; octave < 2; ++octave) {
            float level = k0 + float(octave);
            float share = octave == 0 ? 1.0 - t : t;
            if (share <= 0.02) continue;
            float cellSize = exp2(level);
            // Each patch long along its strokes and narrower across them, so a stroke runs about two cells and
            // the patches' ends are staggered instead of stepping in a grid; reaching at most 1.07 cells from
            // its centre, within the 1.17 cells the 3x3 read holds.
            float cellPixels = exp2(level - f.octave);
            vec2 halfSize = vec2(0.95, 0.5) * cellPixels;
            vec2 at = f.s / cellSize;
            ivec2 base = ivec2(floor(at));
            uint salt = pcgHash(uint(layer) * 0x3c6ef372u + uint(int(level) & 1023) * 0x1b873593u);
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i) {
                    ivec2 cell = base + ivec2(i, j);
                    // One hash for the patch: its centre's jitter and its turn from its bytes.
                    uint h = cellHash(cell, salt);
                    vec4 u = bytesOf(h);
                    vec2 centre = (vec2(cell) + 0.5 + (u.xy - 0.5) * 2.0 * kPatchJitter) * cellSize;
                    vec2 offset = f.toScreen * (f.s - centre); // screen pixels from the patch's centre
                    if (max(abs(offset.x), abs(offset.y)) > 1.1 * cellPixels) continue;
                    // A small turn (a quarter of the jitter, at most 0.13 rad): cos and sin by their series,
                    // no transcendental per patch.
                    float jitter = (u.z - 0.5) * 0.5 * drawing.hand.z;
                    float c = 1.0 - 0.5 * jitter * jitter, sn = jitter * (1.0 - jitter * jitter / 6.0);
                    vec2 d = vec2(c * layerDirection.x - sn * layerDirection.y,
                                  sn * layerDirection.x + c * layerDirection.y);
                    vec2 local = vec2(dot(offset, d), dot(offset, vec2(-d.y, d.x)));
                    vec2 inside = abs(local) / halfSize;
                    if (max(inside.x, inside.y) >= 1.0) continue;
                    // Sharpened, so where patches overlap the one the pixel is deepest inside mostly wins and
                    // its strokes stay crisp; the blend between two is a short fade, not a grey mush.
                    float window = (1.0 - smoothstep(0.55, 1.0, inside.x)) * (1.0 - smoothstep(0.55, 1.0, inside.y));
                    float w = window * window;
                    w = w * w * share;
                    float stroke = strokeInk(local, h, spacing, halfSize, layerPress, keep);
                    inkSum += w * stroke;
                    weightSum += w;
                }
        }
        // Between patches, where none reaches, the layer's mean ink as a smudge: the hatching's gaps are
        // charcoal rubbed in, not holes.
        const float gap = 0.02;
        float layerInk = (inkSum + gap * 0.6 * layerPress * keep) / (weightSum + gap);
        ink = 1.0 - (1.0 - ink) * (1.0 - layerInk);
    }
    // The tooth (Params::tooth; Sousa and Buchanan's graphite on paper): the page's valleys take the
    // charcoal last, so under all the layers the deepest stay white, fewer as the tone darkens but some even
    // in the darkest - the grain of the paper breaking through the marks, against the densest ink. A
    // valley's speck only fills as the tone darkens (its threshold falls, its strength is fixed), so a darker
    // tone still only adds ink.
    // And under the hatching of the darks, charcoal rubbed in (kRubbedUnderDarks of the page at the darkest,
    // growing with the darkness: nesting): the darkness is the strokes' over a lighter rubbed ground, not
    // strokes widened into one mass.
    ink = 1.0 - (1.0 - ink) * (1.0 - kRubbedUnderDarks * keep * smoothstep(0.45, 1.0, darkness));
    float along = heightAlongStroke(pixel, direction);
    float valley = 1.0 - smoothstep(kToothLow - kToothFill * darkness, kToothHigh - kToothFill * darkness, along);
    return ink * (1.0 - min(drawing.page.y * 2.6, 1.0) * valley);
}
