#version 460
// The automatic key (Params::key = KeyMode::Auto; passes/tone_key.h): the frame's white and black points,
// one fragment for the whole frame. It samples the covered pixels' intensities (after the exposure, as the
// key takes them: key.glsl) on a fixed grid, histograms their log2, and keys the lights' and the black
// percentiles (shaders/shared/key_params.h): the black point at the darkest, the white point where the
// lights' percentile lands on the lightest value before the closure's bare paper. A fixed grid and
// integer counts: the same frame gives the same key on every run.
#extension GL_GOOGLE_include_directive : require
#include "shared/charcoal_params.h"
#include "shared/key_params.h"

layout(push_constant) uniform Push { CharcoalPushConstants pc; };
#include "drawing_uniforms.glsl"

const bool kClassicTone = false;
#include "gbuffer_decode.glsl"

// Texel 0: (black point, white point, 0, 0). Texel 1: the key light (xyz, unit, in the normals' space)
// and the fit's confidence (w, 0 to 1): tone_key.h.
layout(location = 0) out vec4 outKey;

// The intensity below which `share` of the `total` samples lie, from the histogram: the bin where the
// running count crosses it, and there the mean of the bin's own samples (their log2 summed in `stops`), so
// a frame whose lights are all one value keys that value exactly, not a point of the bin's range.
float percentile(uint bins[kKeyBins], float stops[kKeyBins], float total, float share) {
    float wanted = total * share, below = 0.0;
    for (uint b = 0u; b < kKeyBins; ++b) {
        float count = float(bins[b]);
        if (below + count >= wanted && count > 0.0) return exp2(kKeyLog2Min + stops[b] / count);
        below += count;
    }
    return exp2(kKeyLog2Min + float(kKeyBins) / float(kKeyBinsPerStop));
}

// The key light: the direction the frame is lit from, fitted to the lit samples (those above the fit's
// percentile) as intensity = c + n . v by least squares (v = k L, the light's strength k along its direction
// L), so the drawing can tell a form shadow (a surface turned from the light) from a cast shadow (a surface
// facing the light, shaded by something between). The confidence falls to 0 where the fit means nothing:
// too few samples, normals that do not vary (a flat wall: the system is singular), or a light too weak
// against the frame's own lights.
vec4 keyLight(vec2 extent, float threshold, float lights) {
    mat4 normalMatrix = mat4(0.0);
    vec4 moment = vec4(0.0);
    float count = 0.0;
    for (uint y = 0u; y < kKeySamplesY; ++y)
        for (uint x = 0u; x < kKeySamplesX; ++x) {
            ivec2 pixel = ivec2((vec2(x, y) + 0.5) * extent / vec2(kKeySamplesX, kKeySamplesY));
            if (decodeCoverage(pixel) < 0.5) continue;
            float exposed = storedIntensity(pixel) * drawing.key.x;
            if (!(exposed == exposed) || exposed < threshold) continue;
            vec4 row = vec4(decodeNormal(pixel), 1.0);
            normalMatrix += outerProduct(row, row);
            moment += row * exposed;
            count += 1.0;
        }
    if (count < 32.0) return vec4(0.0, 0.0, 1.0, 0.0);
    // Normalised by the count, and by the lights so the condition test below is unit-free.
    normalMatrix /= count;
    moment /= count * lights;
    // The normals must vary in all three directions for the light to be found: lit samples that are one
    // plane (a wall filling the view) or two (a floor and a wall, nothing on them) leave the system
    // singular, its determinant near 0 (a still life's is about 2e-5, a figure's 1e-3). The small ridge
    // keeps the inverse finite there; the confidence then falls to 0.
    float det = determinant(normalMatrix);
    for (int i = 0; i < 3; ++i) normalMatrix[i][i] += kKeyLightRidge;
    vec4 solution = inverse(normalMatrix) * moment;
    float strength = length(solution.xyz);
    if (!(strength > 1e-6) || !(det == det)) return vec4(0.0, 0.0, 1.0, 0.0);
    // The light explains the lit side when its strength is a good part of the lights' (1: all of them).
    float confidence = smoothstep(0.15, 0.4, strength) * smoothstep(1e-7, 1e-6, det);
    return vec4(solution.xyz / strength, confidence);
}

void main() {
    uint bins[kKeyBins];
    float stops[kKeyBins];
    for (uint b = 0u; b < kKeyBins; ++b) {
        bins[b] = 0u;
        stops[b] = 0.0;
    }
    vec2 extent = vec2(pc.frame.yz);
    float total = 0.0;
    for (uint y = 0u; y < kKeySamplesY; ++y)
        for (uint x = 0u; x < kKeySamplesX; ++x) {
            ivec2 pixel = ivec2((vec2(x, y) + 0.5) * extent / vec2(kKeySamplesX, kKeySamplesY));
            if (decodeCoverage(pixel) < 0.5) continue;
            float exposed = storedIntensity(pixel) * drawing.key.x;
            // NaN (an engine's garbage) lands in no bin: max, clamp and uint() of it are undefined, so it is
            // tested first.
            if (!(exposed == exposed)) continue;
            float stop = clamp(log2(max(exposed, 1e-30)) - kKeyLog2Min, 0.0, float(kKeyBins) / float(kKeyBinsPerStop));
            uint bin = min(uint(stop * float(kKeyBinsPerStop)), kKeyBins - 1u);
            bins[bin] += 1u;
            stops[bin] += stop;
            total += 1.0;
        }
    bool lightTexel = gl_FragCoord.x >= 1.0;
    if (total < 1.0) {
        // Nothing covered: the identity, which draws nothing anyway, and no light.
        outKey = lightTexel ? vec4(0.0, 0.0, 1.0, 0.0) : vec4(0.0, 1.0, 0.0, 0.0);
        return;
    }
    float lights = max(percentile(bins, stops, total, kKeyLightsPercentile), kKeyLeastLight);
    float darks = percentile(bins, stops, total, kKeyBlackPercentile);
    if (lightTexel) {
        outKey = keyLight(extent, percentile(bins, stops, total, kKeyLightFitPercentile), lights);
        return;
    }
    // The black point at the darkest percentile, but at least two stops below the lights.
    float black = min(darks, 0.25 * lights);
    // The value at which (ambient + value) * oversaturation reaches 1, as the key's curve (value =
    // x^(1 / gamma)) gives it: the white point puts the lights there.
    float closure = clamp(1.0 / pc.tone.x - pc.lightAmbient.w, 0.05, 1.0);
    float white = black + (lights - black) / pow(closure, 1.0 / drawing.key.y);
    // A frame with no range to key - a flat wall filling the view, a test's uniform G-buffer - is drawn as
    // it is lit (black 0, white 1), and the frame's own key takes over as its range grows from a quarter of
    // a stop between its darks and lights to a stop and a quarter (a lit scene has two to five), in log2, so
    // the key never jumps.
    float range = log2(lights / max(darks, lights * 1e-6));
    float own = smoothstep(0.25, 1.25, range);
    black = mix(0.0, black, own);
    white = exp2(mix(0.0, log2(white), own));
    outKey = vec4(black, max(white, black * 1.05 + 1e-6), 0.0, 0.0);
}
