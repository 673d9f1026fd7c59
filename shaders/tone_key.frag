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

layout(location = 0) out vec2 outKey;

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
    if (total < 1.0) {
        outKey = vec2(0.0, 1.0); // nothing covered: the identity, which draws nothing anyway
        return;
    }
    float lights = max(percentile(bins, stops, total, kKeyLightsPercentile), kKeyLeastLight);
    float darks = percentile(bins, stops, total, kKeyBlackPercentile);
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
    outKey = vec2(black, max(white, black * 1.05 + 1e-6));
}
