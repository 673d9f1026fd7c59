#version 460
// Tone abstraction, second pass (passes/tone_abstraction.h): the first pass's rows blurred along the columns
// with the same spatial Gaussian and intensity edge-stop (tone_abstraction_rows.frag), each neighbour's
// distance measured between the two texels' own intensities. Both passes run at a reduced resolution; distances
// are in output pixels. Writes (the abstracted intensity, saturated; this texel's own intensity), or
// (0, -1) where nothing is covered: the charcoal pass upsamples it guided by the own intensities
// (abstract_tone.glsl).
#extension GL_GOOGLE_include_directive : require
#include "shared/abstraction_params.h"
#include "edge_stop.glsl"

layout(set = 0, binding = kAbstractionBindingRows) uniform sampler2D rows;

layout(push_constant) uniform Push { AbstractionPushConstants pc; };

layout(location = 0) out vec2 outTone;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float own = texelFetch(rows, pixel, 0).g;
    if (own < 0.0) {
        outTone = vec2(0.0, -1.0);
        return;
    }
    int lastRow = int(pc.frame.z) - 1, taps = int(pc.blur.z);
    float sum = 0.0, weights = 0.0;
    for (int k = -taps; k <= taps; ++k) {
        float d = float(k) * pc.blur.y; // output pixels, kAbstractionDownsample per texel
        int row = clamp(pixel.y + int(round(d * (1.0 / float(kAbstractionDownsample)))), 0, lastRow);
        vec2 texel = texelFetch(rows, ivec2(pixel.x, row), 0).rg;
        if (texel.g < 0.0) continue;
        float step = texel.g - own;
        float w = exp(-d * d * pc.blur.x) * rangeWeight(step, pc.blur.w);
        sum += w * texel.r;
        weights += w;
    }
    outTone = vec2(clamp(sum / weights, 0.0, 1.0), own);
}
