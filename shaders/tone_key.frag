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

// The samples' histogram is kept in two levels: a count per stop (kKeyBins / kKeyBinsPerStop of them) as
// the grid is read, then, for a percentile, its stop's kKeyBinsPerStop bins (counts, and their samples'
// log2 summed) from a second read of that stop's samples alone. The answer is the 128-bin histogram's to the
// bit (the same samples summed in the same order), but no array is indexed by a sample's bin: llvmpipe
// turns each such access into a branch per entry, and the two 128-entry arrays cost 57 ms at every
// pipeline's creation (docs/performance.md).
const uint kKeyStops = kKeyBins / kKeyBinsPerStop;

// A sample of the grid: its log2 intensity from kKeyLog2Min (`stop`, clamped to the histogram's range),
// whether it counts (covered and not NaN).
struct KeySample {
    bool counts;
    float stop;
    uint bin;
};

KeySample keySample(uint x, uint y, vec2 extent) {
    KeySample k;
    ivec2 pixel = ivec2((vec2(x, y) + 0.5) * extent / vec2(kKeySamplesX, kKeySamplesY));
    float exposed = storedIntensity(pixel) * drawing.key.x;
    // NaN (an engine's garbage) lands in no bin: max, clamp and uint() of it are undefined, so it is tested
    // first.
    k.counts = decodeCoverage(pixel) >= 0.5 && exposed == exposed;
    k.stop = k.counts ? clamp(log2(max(exposed, 1e-30)) - kKeyLog2Min, 0.0, float(kKeyBins) / float(kKeyBinsPerStop)) : 0.0;
    k.bin = min(uint(k.stop * float(kKeyBinsPerStop)), kKeyBins - 1u);
    return k;
}

// The intensity below which `share` of the `total` samples lie: the bin where the running count crosses it,
// and there the mean of the bin's own samples (their log2), so a frame whose lights are all one value keys
// that value exactly, not a point of the bin's range.
float percentile(uint perStop[kKeyStops], float total, float share, vec2 extent) {
    float wanted = total * share, below = 0.0;
    for (uint s = 0u; s < kKeyStops; ++s) {
        float count = float(perStop[s]);
        if (below + count >= wanted && count > 0.0) {
            // The stop's bins, from its samples.
            vec4 counts = vec4(0.0), sums = vec4(0.0);
            for (uint y = 0u; y < kKeySamplesY; ++y)
                for (uint x = 0u; x < kKeySamplesX; ++x) {
                    KeySample k = keySample(x, y, extent);
                    if (!k.counts || k.bin / kKeyBinsPerStop != s) continue;
                    vec4 one = vec4(equal(uvec4(k.bin % kKeyBinsPerStop), uvec4(0u, 1u, 2u, 3u)));
                    counts += one;
                    sums += one * k.stop;
                }
            for (int b = 0; b < 4; ++b) {
                if (below + counts[b] >= wanted && counts[b] > 0.0) return exp2(kKeyLog2Min + sums[b] / counts[b]);
                below += counts[b];
            }
        }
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
    uint perStop[kKeyStops];
    for (uint s = 0u; s < kKeyStops; ++s) perStop[s] = 0u;
    vec2 extent = vec2(pc.frame.yz);
    float total = 0.0;
    for (uint y = 0u; y < kKeySamplesY; ++y)
        for (uint x = 0u; x < kKeySamplesX; ++x) {
            KeySample k = keySample(x, y, extent);
            if (!k.counts) continue;
            perStop[k.bin / kKeyBinsPerStop] += 1u;
            total += 1.0;
        }
    bool lightTexel = gl_FragCoord.x >= 1.0;
    if (total < 1.0) {
        // Nothing covered: the identity, which draws nothing anyway, and no light.
        outKey = lightTexel ? vec4(0.0, 0.0, 1.0, 0.0) : vec4(0.0, 1.0, 0.0, 0.0);
        return;
    }
    float lights = max(percentile(perStop, total, kKeyLightsPercentile, extent), kKeyLeastLight);
    float darks = percentile(perStop, total, kKeyBlackPercentile, extent);
    if (lightTexel) {
        outKey = keyLight(extent, percentile(perStop, total, kKeyLightFitPercentile, extent), lights);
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
