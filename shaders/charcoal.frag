#version 460
// The charcoal pass of Majumder & Gopi (NPAR 2002), one fullscreen pass over a G-buffer. The formulas are
// written out in include/charcoal/params.h; the parameter block, bindings and specialization constants are
// shaders/shared/charcoal_params.h, the output's colour maths (scRGB, HDR10) shaders/shared/output_encoding.h.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require // [[dont_unroll]] (lines.glsl)
#include "shared/abstraction_params.h"
#include "shared/charcoal_params.h"
#include "shared/output_encoding.h"
#include "shared/r2_sequence.h"
#include "shared/tone_curve_params.h"

layout(set = 0, binding = kBindingRandomNoise) uniform sampler2D randomNoise;
layout(set = 0, binding = kBindingContrastNoise) uniform sampler2D contrastNoise;
// The baked paper is read as storage images (passes/charcoal_descriptors.h: kCharcoalStorageImages).
layout(set = 0, binding = kBindingPaperShade, r32f) uniform readonly image2D paperShade;
layout(set = 0, binding = kBindingGrainNoise) uniform sampler2D grainNoise;
layout(set = 0, binding = kBindingToneCurve) uniform sampler2D toneCurve;
layout(set = 0, binding = kBindingPaperHeight, r32f) uniform readonly image2D paperHeight;
layout(set = 0, binding = kBindingAbstractTone) uniform sampler2D abstractTone;

// The output encoding, grain model, debug view and tone abstraction: decided when the pipeline is specialized, as the layout is.
layout(constant_id = kSpecOutputEncoding) const uint kOutputEncoding = kOutputDisplayReferred;
layout(constant_id = kSpecGrainModel) const uint kGrainModel = kGrainCoherent;
layout(constant_id = kSpecDebugView) const uint kDebugView = kDebugNone;
layout(constant_id = kSpecAbstraction) const uint kAbstraction = 0u;
layout(constant_id = kSpecOutputLayer) const uint kOutputLayer = kLayerDrawing;

layout(push_constant) uniform Push { CharcoalPushConstants pc; };
#include "drawing_uniforms.glsl"

// The article's intensity for the classic grain; the key's (key.glsl) for the drawing.
const bool kClassicTone = kGrainModel == kGrainClassic;
#include "gbuffer_decode.glsl"
#include "edge_stop.glsl"
#include "abstract_tone.glsl"

layout(location = 0) out vec4 outColor;

#include "grain_classic.glsl"
#include "smooth_uv.glsl"
#include "grain_coherent.glsl"
#include "hash.glsl"
#include "surface_frame.glsl"
#include "figure_ground.glsl"
#include "marks.glsl"
#include "lines.glsl"

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

#include "ink_layer.glsl"

// The drawing's layers over the article's tone (the coherent model; docs/drawing.md): the ground drawn
// lighter, the tone laid in marks, the lines over both.
struct Drawn {
    float tone;   // the tone after the ground's lift, before the marks
    float marks;  // the marks' tone (1: no ink), blended with the coherent grain by Params::marks
    float lines;  // the lines' ink
    float ground; // how much the pixel is ground
    float page;   // the page's own tone where the surface does not cover the pixel: 1, or a shadow on it
};

// The cross-contours' planes (strokeDirection): tilted 0.45 rad (26 degrees) from the view's level ones, as
// a world's level planes are to a camera looking down on them by that much, the focal length taken as 1.4
// frame heights. Spelled out: a CPU rasterizer would otherwise evaluate them per pixel.
const float kWrapCos = 0.90045, kWrapSin = -0.43497, kWrapFocal = 1.4;

// Directions, not vectors: `from` turned toward `to` by `amount` (0..1), blended in the doubled angle, where
// +d and -d are the same stroke; the result keeps `from`'s sense.
vec2 turnToward(vec2 from, vec2 to, float amount) {
    if (amount <= 0.0) return from;
    vec2 f2 = vec2(from.x * from.x - from.y * from.y, 2.0 * from.x * from.y);
    vec2 t2 = vec2(to.x * to.x - to.y * to.y, 2.0 * to.x * to.y);
    vec2 m = mix(f2, t2, amount);
    float len = length(m);
    if (len < 1e-4) return from;
    m /= len;
    vec2 d = normalize(vec2(sqrt(max(0.5 * (1.0 + m.x), 0.0)), sqrt(max(0.5 * (1.0 - m.x), 0.0)) * (m.y < 0.0 ? -1.0 : 1.0)));
    return dot(d, from) < 0.0 ? -d : d;
}

// The strokes' direction on screen (pixels, y down): the hand's; on the ground turned to run with its
// planes, by Params::strokePlanes; the subject's turned to wrap round its forms, by Params::strokeWrap;
// then, where they do not wrap, turned toward the form's isophote (the direction along which the tone does
// not change: strokes that wrap round a sphere and run down a cylinder lit from the side) where the
// abstracted tone has a gradient to follow, by Params::strokeFollow. `depth` the view depth (0 without
// one), `ground` how much the pixel is ground.
vec2 strokeDirection(vec2 gradient, float depth, float coverage, float ground, ivec2 pixel) {
    vec2 hand = vec2(drawing.hand.x, -drawing.hand.y);
    // The derivatives first, in the quad's uniform flow.
    float inverse = depth > 0.0 ? 1.0 / depth : 0.0;
    vec2 slope = vec2(dFdxFine(inverse), dFdyFine(inverse)); // per pixel, y down
    bool across = quadCrossesSilhouette(coverage);
    // The ground's planes (blind panels 33 and 34, docs/drawing.md): a plane's inverse depth is linear on
    // screen, w = slope . x + c about the frame's centre, so its vanishing line is where w = 0. Where the
    // plane is turned from the view its strokes run toward the point of that line nearest the centre (a
    // floor's into the distance, a side wall's level toward its vanishing point); on a plane facing the
    // view, whose vanishing line is far off, they keep the hand's angle (upright there, the judges read
    // "wood grain"). Not across a silhouette or a step of depth within the quad (its slope is no plane's).
    // The centre is the rendered rectangle's: a symmetric frustum's, as a viewport's projection is; an
    // off-centre one (a VR eye's) moves the point the strokes run to along the vanishing line.
    if (kHasViewDepth && drawing.geometry.y > 0.0 && ground > 0.0 && depth > 0.0 && !across &&
        length(slope) < 0.05 * inverse) {
        vec2 x = vec2(pixel) + 0.5 - 0.5 * vec2(pc.frame.yz);
        float c = inverse - dot(slope, x);
        float g2 = dot(slope, slope);
        vec2 toVanishing = -c * slope - g2 * x; // (the point - x) times g2
        // How far the plane is turned from the view, the same over the whole plane: its inverse depth's
        // slope over its value at the frame's centre, times the frame's height (about 0.4 for a wall turned
        // 30 degrees, 1.3 for a floor seen from 30 degrees above it, at a 40-degree field of view).
        float recedes = smoothstep(0.5, 1.0, sqrt(g2) * float(pc.frame.z) / max(abs(c), 1e-30));
        if (recedes > 0.0 && dot(toVanishing, toVanishing) > 1e-30)
            hand = turnToward(hand, normalize(toVanishing), recedes * ground * drawing.geometry.y);
    }
    // Cross-contours (Params::strokeWrap): the subject's strokes run along the lines where its surface meets
    // a stack of parallel planes, the "bracelets" a draughtsman wraps round a cylinder, a sphere or a limb.
    // The planes are the view's level ones tilted by kWrapCos and kWrapSin's angle, as a world's level
    // planes are to a camera looking down on them, so their sections of a round form curve as they do on a
    // form seen a little from above. A plane's height at a pixel is the view position's along the planes' normal, from the view
    // depth: depth * ((centre row - y) * cos / focal + sin), the focal length taken as kWrapFocal frame
    // heights (a 40-degree lens's); the strokes run across its gradient on screen. Not across a
    // silhouette, and not where the height hardly changes on screen (a surface lying in the planes).
    float planeHeight = depth * ((0.5 * float(pc.frame.z) - (float(pixel.y) + 0.5)) * kWrapCos /
                                     (kWrapFocal * float(pc.frame.z)) + kWrapSin);
    vec2 heightSlope = vec2(dFdxFine(planeHeight), dFdyFine(planeHeight)); // per pixel, y down
    float wrapped = 0.0;
    if (kHasViewDepth && drawing.geometry.z > 0.0 && ground < 1.0 && depth > 0.0 && !across) {
        // The slope in the planes' units per pixel over the depth's per pixel at that distance: about cos on
        // a face turned to the view, toward 0 on one lying in the planes.
        float steepness = length(heightSlope) * kWrapFocal * float(pc.frame.z) / depth;
        wrapped = drawing.geometry.z * (1.0 - ground) * smoothstep(0.05, 0.2, steepness);
        if (wrapped > 0.0) hand = turnToward(hand, normalize(vec2(-heightSlope.y, heightSlope.x)), wrapped);
    }
    if (drawing.marks.w <= 0.0) return hand;
    // Followed fully where the tone turns by a tenth over 15 pixels of a 1080-line image, not at all where
    // it turns by less than a tenth over 60 (a flat face, whose gradient is its noise).
    // Where the strokes wrap round the form they no longer turn with its isophotes.
    float strength =
        smoothstep(0.25, 1.0, length(gradient) * 150.0 * drawing.hand.w) * drawing.marks.w * (1.0 - wrapped);
    if (strength <= 0.0) return hand;
    return turnToward(hand, normalize(vec2(-gradient.y, gradient.x)), strength);
}

// The smooth tone as charcoal rubbed into the page shows it: the ridges of the tooth darker, the valleys
// lighter, by Params::tooth, about the same mean ink. On the ground (`ground`, figure_ground.glsl), the wash
// rubbed in behind the subject, the dust lodges on the ridges first and fills the valleys only as the tone
// darkens, so a light wash shows the paper's grain and a dark one is nearly solid; the subject's lights stay
// clean paper. A lighter tone only ever has less ink at each pixel (nesting): the ridges' share falls as the
// darkness grows, slower than the darkness does. kWashTooth: the ridges' share in the lightest wash (blind
// panel 13, docs/drawing.md: the flat grey wall was every judge's first giveaway); 0.4, not 0.9, since the
// wash is laid in strokes (kGroundMarks): at 0.9 under them the judges of panel 32 read it as "mottled
// grain", "blotchy noise rather than strokes".
const float kWashTooth = 0.4;
// The ground's marks (drawOverTone): the share of their ink laid over the wash, and how much of what is
// left is taken back into the smooth tone. 0.75 and 0.2, not 0.3 and 0.5: the wall laid in long, soft
// diagonal drags "like charcoal laid in with the side of the stick" was first in four of panel 32's six
// rankings (mean 5.17 against the lighter hatch's 4.33), the drawing teacher keeping the lighter one on the
// interior, where it leaves the walls "blended with a stump and the floor hatched".
const float kGroundMarks = 0.75, kGroundTakenBack = 0.2;
float rubbedTone(float tone, float paperHeight, float ground) {
    float darkness = 1.0 - tone;
    float ridges = 0.1 + kWashTooth * ground * (1.0 - smoothstep(0.0, 0.8, darkness));
    return clamp(1.0 - darkness * (1.0 + ridges * drawing.page.y * clamp(paperHeight, -3.0, 3.0)), 0.0, 1.0);
}

Drawn drawOverTone(float enhanced, float isotropicGrain, float coverage, SmoothUv anchorUv, vec3 surfacePosition,
                   ivec2 pixel, float paperHeight, vec2 toneGradient) {
    Drawn d;
    d.page = 1.0 - pageShadow(pixel);
    // Nothing covers the pixel: only a shadow on the page is drawn, as the ground is (loose, in marks); its
    // tone is set below, and the grain under its marks is that tone, not the G-buffer's.
    bool onPage = coverage <= 0.0;
    if (onPage) isotropicGrain = d.page;
    d.ground = onPage ? 1.0 : groundness(pixel);
    // The ground's lights and half-tones lifted toward the paper, its darks (a cast shadow on the floor,
    // which sets the object on it) kept; then its lights toned down to the page a draughtsman rubs in
    // behind the subject (Params::groundTone), lighter on the planes facing the light and darker on those
    // turned from it (figure_ground.glsl), so the subject's lit side reads light against it.
    d.tone = mix(enhanced, 1.0, drawing.ground.x * d.ground * smoothstep(0.0, 0.6, enhanced));
    float wash = 1.0 - groundPlaneTone(decodeNormal(pixel)) * d.ground;
    // Where the ground is darker than its wash, a shadow is cast on it (a plane turned from the light is
    // only the wash's darker tone): drawn in marks below.
    float castShadow = smoothstep(0.05, 0.25, wash - d.tone);
    d.tone = min(d.tone, wash);
    // Unfinished toward the margins (Params::vignette; figure_ground.glsl): the ground's strokes are laid at
    // its tone and end one by one toward the finish (`keep`, the share of them that reaches the pixel); the
    // rubbed tone between them fades to the page before they do (`unfinished`), and its lines with it.
    float finish = pastTheFinish(vec2(pixel) + 0.5);
    float unfinished = drawing.page.w > 0.0 ? d.ground * smoothstep(-kFinishFade, 0.0, finish) : 0.0;
    float keep =
        drawing.page.w > 0.0 ? 1.0 - d.ground * smoothstep(kFinishStrokesFrom, kFinishStrokesTo, finish) : 1.0;
    // A shadow on the page is drawn with the subject, as the ground's cast shadows are: neither lifted nor
    // left unfinished.
    if (onPage) {
        d.tone = d.page;
        castShadow = 1.0;
        unfinished = 0.0;
        keep = 1.0;
    }
    // The page's shadow is on the page: held to the screen, as the paper is, and nothing of the G-buffer's
    // where nothing is covered (an engine's garbage, even NaN) reaches it.
    SurfaceFrame f = onPage ? screenFrame() : anchorFrame(anchorUv, surfacePosition, coverage);
#ifdef CHARCOAL_BENCH_WITHOUT_MARKS
    float marked = d.tone;
#else
    // Nothing is drawn off the surface but the shadow on the page: the marks are made for nothing else there.
    vec2 direction = strokeDirection(toneGradient, decodeViewDepth(pixel), coverage, d.ground, pixel);
    if (onPage) direction = vec2(0.985, -0.174); // a ground seen from above: its strokes lie nearly level
    float marked = drawing.marks.x > 0.0 && (coverage > 0.0 || d.page < 1.0)
                       ? 1.0 - marksInk(f, 1.0 - d.tone, direction, d.ground, keep, pixel)
                       : 1.0;
#endif
    // The rubbed tone fades where the strokes do not reach: toward the finish it is left under them (their
    // ink over the tone's darkness), so the drawing's edge is the strokes' ends, not a feathered wash.
    float underStrokes = clamp((1.0 - marked) / max(1.0 - d.tone, 0.05), 0.0, 1.0);
    d.tone = mix(d.tone, 1.0, unfinished * (1.0 - underStrokes));
    // The ground is drawn looser: the rubbed tone laid over in long strokes of the side of the stick, wider
    // apart than the subject's (marks.glsl: kGroundLoose), most of their ink kept (blind panel 32, above);
    // and a shadow cast on it is laid in marks as the subject's darks are, not airbrushed (blind panel 27).
    d.marks = mix(isotropicGrain, marked, drawing.marks.x);
    d.marks = mix(d.marks, 1.0 - (1.0 - d.marks) * mix(kGroundMarks, 1.0, castShadow), d.ground);
    d.marks = mix(d.marks, d.tone, kGroundTakenBack * d.ground * (1.0 - castShadow));
#ifdef CHARCOAL_BENCH_WITHOUT_LINES
    d.lines = 0.0;
#else
    d.lines = onPage ? 0.0 : lineInk(pixel, f, d.tone, d.ground, paperHeight) * (1.0 - unfinished);
#endif
    return d;
}

// One stage of the drawing, as grey (or the normal and the anchor in colour), for docs/figures.md and for
// checking a G-buffer's inputs. The tone stages are white where nothing is covered, as on the page.
vec3 debugColor(float coverage, float intensity, float enhanced, float grain, float smudged, float paper,
                ivec2 pixel, vec2 surfaceUv, Drawn drawn) {
    bool covered = coverage > 0.0;
    switch (kDebugView) {
    case kDebugIntensity: return vec3(covered ? mix(1.0, intensity, coverage) : 1.0);
    case kDebugEnhanced: return vec3(covered ? mix(1.0, enhanced, coverage) : 1.0);
    case kDebugGrain: return vec3(covered ? mix(1.0, grain, coverage) : 1.0);
    case kDebugSmudged: return vec3(covered ? mix(1.0, smudged, coverage) : 1.0);
    case kDebugPaper: return vec3(paper);
    case kDebugPaperHeight: return vec3(clamp(0.5 + imageLoad(paperHeight, pixel).r / 6.0, 0.0, 1.0));
    case kDebugCoverage: return vec3(coverage);
    case kDebugNormal: return covered ? decodeNormal(pixel) * 0.5 + 0.5 : vec3(0.0);
    case kDebugLines: return vec3(1.0 - drawn.lines);
    case kDebugMarks: return vec3(covered ? mix(1.0, drawn.marks, coverage) : 1.0);
    case kDebugGround: return vec3(covered ? mix(1.0, 1.0 - 0.6 * drawn.ground, coverage) : 1.0);
    default: return covered ? vec3(fract(surfaceUv), 0.0) : vec3(0.0);
    }
}

// CHARCOAL_BENCH_WITHOUT_* (defined only in bench/bench_pass.cpp's ablation variants, never in the library)
// replace one stage by a cheap stand-in, so the benchmark can tell what each stage costs.

void main() {
    // From the rectangle's corner (FrameInfo::outputOffset): the G-buffer, paper and abstraction agree on it.
    ivec2 pixel = ivec2(gl_FragCoord.xy) - ivec2(pc.frame.w & 0xffffu, pc.frame.w >> 16u);
    vec2 toneGradient = vec2(0.0); // the abstracted tone's, for the marks' direction
#ifdef CHARCOAL_BENCH_WITHOUT_GBUFFER
    float coverage = 1.0;
    vec2 surfaceUv = gl_FragCoord.xy * 0.01;
    float intensity = clamp((pc.lightAmbient.w + fract(gl_FragCoord.x * 0.001)) * pc.tone.x, 0.0, 1.0);
    vec3 surfacePosition = vec3(surfaceUv, 0.0);
#else
    float coverage = decodeCoverage(pixel);
    // The grain's anchor: the UV, or a position (whose x and y are the classic grain's UV).
    vec3 surfacePosition = kAnchor == kAnchorPosition ? fetchChannels(kPositionRef, 3u, pixel) : vec3(0.0);
    vec2 surfaceUv = kAnchor == kAnchorUv ? fetchChannels(kUvRef, 2u, pixel).xy : surfacePosition.xy;

    // 1. Intensity: ambient plus Lambert, oversaturated to whiten the lit side (closure); or, with tone
    // abstraction, the same simplified the way an artist would (tone_abstraction_columns.frag).
    float intensity = litIntensity(pixel);
    if (kAbstraction != 0u) {
        AbstractTone abstracted = abstractedTone(pixel, intensity, decodeNormal(pixel));
        intensity = abstracted.intensity;
        toneGradient = abstracted.gradient;
    }
#endif
    // The coherent model's UV anchor, read over a few pixels so a half-float UV draws as a float one does
    // (smooth_uv.glsl).
    SmoothUv anchorUv = SmoothUv(surfaceUv, vec2(0.0), vec2(0.0));
    if (kGrainModel == kGrainCoherent && kAnchor == kAnchorUv) anchorUv = smoothUv(pixel, surfaceUv);
    // 2. Contrast enhancement y = x^alpha.
    float enhanced = pow(intensity, pc.tone.y);
    // 3-4. The grain tone at the enhanced intensity (grain_classic.glsl, grain_coherent.glsl).
    float grain = kGrainModel == kGrainClassic  ? classicGrain(surfaceUv, enhanced)
                  : drawing.marks.x >= 1.0      ? 1.0
                  : kAnchor == kAnchorPosition ? coherentGrainOnPosition(surfacePosition, enhanced, coverage, pixel)
                                               : coherentGrain(anchorUv, enhanced, coverage, pixel);
    // 4b. The drawing (coherent): the ground lighter, the tone laid in marks along a direction, the lines
    // (figure_ground.glsl, marks.glsl, lines.glsl).
    Drawn drawn = Drawn(enhanced, grain, 0.0, 0.0, 1.0);
    if (kGrainModel == kGrainCoherent) {
        drawn = drawOverTone(enhanced, grain, coverage, anchorUv, surfacePosition, pixel,
                             imageLoad(paperHeight, pixel).r, toneGradient);
        enhanced = drawn.tone;
        grain = drawn.marks;
    }
    // 5. Smudge between the sharp enhanced intensity and the grain (the marks), then the lines over both.
    // The drawing's smooth tone is charcoal rubbed into the page: its ridges hold more of it.
    if (kGrainModel == kGrainCoherent)
        enhanced = rubbedTone(enhanced, imageLoad(paperHeight, pixel).r, drawn.ground);
    float smudge = pc.tone.z;
    float smudged = mix(enhanced, grain, smudge) * (1.0 - drawn.lines);
    // 6. Paper: the screen-space bump, baked per extent and paper setting (shaders/paper_bake.frag).
#ifdef CHARCOAL_BENCH_WITHOUT_PAPER
    float paper = 1.0;
#else
    float paper = imageLoad(paperShade, pixel).r;
#endif
    // The coherent model draws bare flat paper in exactly the paper colour, the relief around it (the
    // article's bump leaves even a flat page at the light's z, 243/255 by default), and by default none of
    // it: the page flat, its tooth showing only where the medium skips (Params::paperEmboss).
    if (kGrainModel == kGrainCoherent) paper = mix(1.0, paper * pc.noise.w, drawing.page.x);

    // A select, not only the mix: garbage (even NaN) under zero coverage must not reach the picture.
    float tone = coverage > 0.0 ? mix(drawn.page, smudged, coverage) : drawn.page < 1.0 ? smudged : 1.0;
    if (kOutputLayer != kLayerDrawing && kDebugView == kDebugNone) {
        outColor = inkLayer(tone, paper);
        return;
    }
    // The relief shades the paper, not the medium over it: black ink on any paper is as the article's
    // mix(ink, paper, tone * shade); a light medium is not darkened in the paper's valleys.
    vec3 color = kDebugView == kDebugNone ? mix(pc.inkColor.rgb, pc.paperColor.rgb * paper, tone)
                                          : debugColor(coverage, intensity, enhanced, grain, smudged, paper, pixel,
                                                       surfaceUv, drawn);
    // The tone is display-referred; a linear target gets its decode so it displays the same (scaled to the
    // paper white in scRGB), an HDR10 one that decode in BT.2020 nits, PQ-encoded (shared/output_encoding.h).
#ifndef CHARCOAL_BENCH_WITHOUT_OUTPUT_DECODE
    if (kOutputEncoding == kOutputLinear) color = srgbToLinear(color) * pc.paperColor.a;
    if (kOutputEncoding == kOutputPq) color = hdr10FromLinearRec709(srgbToLinear(color), pc.paperColor.a * kScRgbUnitNits);
#endif
    outColor = vec4(color, 1.0);
}
