#version 460
// Tone abstraction, second pass (passes/tone_abstraction.h): the first pass's rows blurred along the columns
// with the same spatial Gaussian and intensity edge-stop (tone_abstraction_rows.frag), each neighbour's
// distance measured between the two texels' own intensities. Both passes run at a reduced resolution; distances
// are in output pixels, and the form's edge-stop on the two texels' normals. Writes (the abstracted
// intensity, saturated; this texel's own intensity; its normal, octahedral), or (0, -1, 0, 0) where nothing
// is covered: the charcoal pass upsamples it guided by the own intensities and normals
// (abstract_tone.glsl).
#extension GL_GOOGLE_include_directive : require
#include "shared/abstraction_params.h"
#include "edge_stop.glsl"

layout(set = 0, binding = kAbstractionBindingRows) uniform sampler2D rows;

layout(push_constant) uniform Push { AbstractionPushConstants pc; };

layout(location = 0) out vec4 outTone;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 here = texelFetch(rows, pixel, 0);
    float own = here.g;
    if (own < 0.0) {
        outTone = vec4(0.0, -1.0, 0.0, 0.0);
        return;
    }
    vec3 normal = decodeOctahedralNormal(here.ba);
    int lastRow = int(pc.frame.z) - 1, taps = int(pc.blur.z);
    float sum = 0.0, weights = 0.0;
    for (int k = -taps; k <= taps; ++k) {
        float d = float(k) * pc.blur.y; // output pixels, kAbstractionDownsample per texel
        int row = clamp(pixel.y + int(round(d * (1.0 / float(kAbstractionDownsample)))), 0, lastRow);
        vec4 texel = texelFetch(rows, ivec2(pixel.x, row), 0);
        if (texel.g < 0.0) continue;
        float step = texel.g - own;
        float w = exp(-d * d * pc.blur.x) * rangeWeight(step, pc.blur.w) *
                  normalWeight(normal, decodeOctahedralNormal(texel.ba));
        sum += w * texel.r;
        weights += w;
    }
    outTone = vec4(clamp(sum / weights, 0.0, 1.0), own, here.ba);
}
