#version 460
// The charcoal pass of Majumder & Gopi (NPAR 2002), one fullscreen pass over a G-buffer. The formulas are
// written out in include/charcoal/params.h; the parameter block, bindings and specialization constants are
// shaders/shared/charcoal_params.h, the output's colour maths (scRGB, HDR10) shaders/shared/output_encoding.h.
#extension GL_GOOGLE_include_directive : require
#include "shared/abstraction_params.h"
#include "shared/charcoal_params.h"
#include "shared/output_encoding.h"
#include "shared/r2_sequence.h"
#include "shared/tone_curve_params.h"

layout(set = 0, binding = kBindingRandomNoise) uniform sampler2D randomNoise;
layout(set = 0, binding = kBindingContrastNoise) uniform sampler2D contrastNoise;
layout(set = 0, binding = kBindingPaperShade) uniform sampler2D paperShade;
layout(set = 0, binding = kBindingGrainNoise) uniform sampler2D grainNoise;
layout(set = 0, binding = kBindingToneCurve) uniform sampler2D toneCurve;
layout(set = 0, binding = kBindingPaperHeight) uniform sampler2D paperHeight;
layout(set = 0, binding = kBindingAbstractTone) uniform sampler2D abstractTone;

// The output encoding, grain model, debug view and tone abstraction: decided when the pipeline is specialized, as the layout is.
layout(constant_id = kSpecOutputEncoding) const uint kOutputEncoding = kOutputDisplayReferred;
layout(constant_id = kSpecGrainModel) const uint kGrainModel = kGrainCoherent;
layout(constant_id = kSpecDebugView) const uint kDebugView = kDebugNone;
layout(constant_id = kSpecAbstraction) const uint kAbstraction = 0u;
layout(constant_id = kSpecOutputLayer) const uint kOutputLayer = kLayerDrawing;

layout(push_constant) uniform Push { CharcoalPushConstants pc; };

#include "gbuffer_decode.glsl"
#include "edge_stop.glsl"
#include "abstract_tone.glsl"

layout(location = 0) out vec4 outColor;

#include "grain_classic.glsl"
#include "grain_coherent.glsl"

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

#include "ink_layer.glsl"

// One stage of the drawing, as grey (or the normal and the anchor in colour), for docs/figures.md and for
// checking a G-buffer's inputs. The tone stages are white where nothing is covered, as on the page.
vec3 debugColor(float coverage, float intensity, float enhanced, float grain, float smudged, float paper,
                ivec2 pixel, vec2 surfaceUv) {
    bool covered = coverage > 0.0;
    switch (kDebugView) {
    case kDebugIntensity: return vec3(covered ? mix(1.0, intensity, coverage) : 1.0);
    case kDebugEnhanced: return vec3(covered ? mix(1.0, enhanced, coverage) : 1.0);
    case kDebugGrain: return vec3(covered ? mix(1.0, grain, coverage) : 1.0);
    case kDebugSmudged: return vec3(covered ? mix(1.0, smudged, coverage) : 1.0);
    case kDebugPaper: return vec3(paper);
    case kDebugPaperHeight: return vec3(clamp(0.5 + texelFetch(paperHeight, pixel, 0).r / 6.0, 0.0, 1.0));
    case kDebugCoverage: return vec3(coverage);
    case kDebugNormal: return covered ? decodeNormal(pixel) * 0.5 + 0.5 : vec3(0.0);
    default: return covered ? vec3(fract(surfaceUv), 0.0) : vec3(0.0);
    }
}

// CHARCOAL_BENCH_WITHOUT_* (defined only in bench/bench_pass.cpp's ablation variants, never in the library)
// replace one stage by a cheap stand-in, so the benchmark can tell what each stage costs.

void main() {
    // From the rectangle's corner (FrameInfo::outputOffset): the G-buffer, paper and abstraction agree on it.
    ivec2 pixel = ivec2(gl_FragCoord.xy) - ivec2(pc.frame.w & 0xffffu, pc.frame.w >> 16u);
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
    if (kAbstraction != 0u) intensity = abstractedIntensity(pixel, intensity);
#endif
    // 2. Contrast enhancement y = x^alpha.
    float enhanced = pow(intensity, pc.tone.y);
    // 3-4. The grain tone at the enhanced intensity (grain_classic.glsl, grain_coherent.glsl).
    float grain = kGrainModel == kGrainClassic  ? classicGrain(surfaceUv, enhanced)
                  : kAnchor == kAnchorPosition ? coherentGrainOnPosition(surfacePosition, enhanced, coverage, pixel)
                                               : coherentGrain(surfaceUv, enhanced, coverage, pixel);
    // 5. Smudge between the sharp enhanced intensity and the grain.
    float smudged = mix(enhanced, grain, pc.tone.z);
    // 6. Paper: the screen-space bump, baked per extent and paper setting (shaders/paper_bake.frag).
#ifdef CHARCOAL_BENCH_WITHOUT_PAPER
    float paper = 1.0;
#else
    float paper = texelFetch(paperShade, pixel, 0).r;
#endif
    // The coherent model draws bare flat paper in exactly the paper colour, the relief around it (the
    // article's bump leaves even a flat page at the light's z, 243/255 by default).
    if (kGrainModel == kGrainCoherent) paper *= pc.noise.w;

    // A select, not only the mix: garbage (even NaN) under zero coverage must not reach the picture.
    float tone = coverage > 0.0 ? mix(1.0, smudged, coverage) : 1.0;
    if (kOutputLayer != kLayerDrawing && kDebugView == kDebugNone) {
        outColor = inkLayer(tone, paper);
        return;
    }
    // The relief shades the paper, not the medium over it: black ink on any paper is as the article's
    // mix(ink, paper, tone * shade); a light medium is not darkened in the paper's valleys.
    vec3 color = kDebugView == kDebugNone ? mix(pc.inkColor.rgb, pc.paperColor.rgb * paper, tone)
                                          : debugColor(coverage, intensity, enhanced, grain, smudged, paper, pixel,
                                                       surfaceUv);
    // The tone is display-referred; a linear target gets its decode so it displays the same (scaled to the
    // paper white in scRGB), an HDR10 one that decode in BT.2020 nits, PQ-encoded (shared/output_encoding.h).
#ifndef CHARCOAL_BENCH_WITHOUT_OUTPUT_DECODE
    if (kOutputEncoding == kOutputLinear) color = srgbToLinear(color) * pc.paperColor.a;
    if (kOutputEncoding == kOutputPq) color = hdr10FromLinearRec709(srgbToLinear(color), pc.paperColor.a * kScRgbUnitNits);
#endif
    outColor = vec4(color, 1.0);
}
