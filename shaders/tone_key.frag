#version 460
// The automatic key (Params::key = KeyMode::Auto; passes/tone_key.h): the frame's white and black points,
// one fragment for the whole frame. It samples the covered pixels' intensities (after the exposure, as the
// key takes them: key.glsl) on a fixed grid, histograms their log2, and keys the lights' and the black
// percentiles (shaders/shared/key_params.h): the black point at the darkest, the white point where the
// lights' percentile lands on the lightest value before the closure's bare paper. A fixed grid and
// integer counts: the same frame gives the same key on every run.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require // [[dont_unroll]] (standing)
#include "shared/charcoal_params.h"
#include "shared/key_params.h"

layout(push_constant) uniform Push { CharcoalPushConstants pc; };
#include "drawing_uniforms.glsl"

const bool kClassicTone = false;
#include "gbuffer_decode.glsl"

// Texel 0: (black point, white point, 0, 0). Texel 1: the key light (xyz, unit, in the normals' space)
// and the fit's confidence (w, 0 to 1). Texels 2 and 3: the subject standing on bare paper (standing).
// tone_key.h.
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
    bool covered;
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
    k.covered = decodeCoverage(pixel) >= 0.5;
    k.counts = k.covered && exposed == exposed;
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

// The subject standing on bare paper, for the shadow an artist sets under an object drawn on nothing
// (figure_ground.glsl, pageShadow). Texel 2: (its lowest covered row, the left and right of what is covered
// near that row - its base - in pixels, and how much it stands on nothing, 0 to 1); texel 3: (its left and
// right, in pixels, and the side, -1 to 1, its shadow falls to: away from the key light, `light`). Nothing stands on
// nothing where nothing is covered, where the covered samples fill most of the frame (a floor, a wall)
// or where the subject runs out of the frame's bottom (a figure cropped by it); both fade in over a margin,
// so a subject moving into such a frame loses its shadow gradually. Every extent is found on the grid,
// then to the pixel along the grid's row or column from the last covered sample, so it moves smoothly
// as the subject does.
const int kBaseRows = 2; // the grid rows above the lowest that are the base: an object's foot, not its body

// From `pixel` (covered) along `step` for up to one cell: the last covered pixel's coordinate on that axis.
float lastCovered(ivec2 pixel, ivec2 step, int cellPixels, vec2 extent) {
    int steps = min(cellPixels, 16), stride = max(cellPixels / steps, 1);
    float last = step.x != 0 ? float(pixel.x) : float(pixel.y);
    for (int k = 1; k <= steps; ++k) {
        ivec2 q = pixel + step * (k * stride);
        if (q.x < 0 || q.y < 0 || q.x >= int(extent.x) || q.y >= int(extent.y)) break;
        if (decodeCoverage(q) >= 0.5) last = step.x != 0 ? float(q.x) : float(q.y);
    }
    return last;
}

// `lowest`: the grid's lowest row with a covered sample, `covered` how many samples are (main's count).
vec4 standing(vec2 extent, bool sideTexel, vec4 light, int lowest, float covered) {
    vec2 cell = extent / vec2(kKeySamplesX, kKeySamplesY);
    float share = covered / float(kKeySamplesX * kKeySamplesY);
    if (lowest < 0 || share > 0.6) return vec4(0.0);
    float left = extent.x, right = -1.0, baseLeft = extent.x, baseRight = -1.0, bottom = 0.0;
    vec3 screenLeft = vec3(0.0); // the normals' space's direction toward the screen's left
    for (uint y = 0u; y < kKeySamplesY; ++y) {
        int first = -1, last = -1;
        for (uint x = 0u; x < kKeySamplesX; ++x) {
            ivec2 pixel = ivec2((vec2(x, y) + 0.5) * cell);
            if (decodeCoverage(pixel) < 0.5) continue;
            if (first < 0) first = int(x);
            last = int(x);
            if (int(y) == lowest)
                bottom = max(bottom, lastCovered(pixel, ivec2(0, 1), int(cell.y), extent) + 1.0);
        }
        if (first < 0) continue;
        // The row's two ends, in one loop: each search is code the driver compiles at every start.
        vec2 ends;
        [[dont_unroll]] for (int end = 0; end < 2; ++end) {
            ivec2 from = ivec2((vec2(end == 0 ? first : last, y) + 0.5) * cell);
            ends[end] = lastCovered(from, ivec2(end == 0 ? -1 : 1, 0), int(cell.x), extent);
        }
        float rowLeft = ends[0], rowRight = ends[1] + 1.0;
        left = min(left, rowLeft);
        right = max(right, rowRight);
        // A silhouette's normal lies in the screen's plane, pointing out of the form: on the row's left end
        // toward the screen's left, on its right end away from it.
        int row = int((float(y) + 0.5) * cell.y);
        screenLeft += decodeNormal(ivec2(rowLeft, row)) - decodeNormal(ivec2(rowRight - 1.0, row));
        if (int(y) >= lowest - kBaseRows) {
            baseLeft = min(baseLeft, rowLeft);
            baseRight = max(baseRight, rowRight);
        }
    }
    float strength = (1.0 - smoothstep(0.45, 0.6, share)) * smoothstep(0.5 * cell.y, 2.0 * cell.y, extent.y - bottom);
    if (!sideTexel) return vec4(bottom, baseLeft, baseRight, strength);
    // The shadow falls away from the light: to the right of a subject lit from the left. The key light is in
    // the normals' space (keyLight), so is screenLeft; as sure as the fit is.
    float fromLeft = dot(light.xyz, screenLeft) * inversesqrt(max(dot(screenLeft, screenLeft), 1e-12));
    return vec4(left, right, clamp(2.0 * fromLeft, -1.0, 1.0) * light.w, 0.0);
}

void main() {
    uint perStop[kKeyStops];
    for (uint s = 0u; s < kKeyStops; ++s) perStop[s] = 0u;
    vec2 extent = vec2(pc.frame.yz);
    float total = 0.0, covered = 0.0;
    int lowest = -1;
    for (uint y = 0u; y < kKeySamplesY; ++y)
        for (uint x = 0u; x < kKeySamplesX; ++x) {
            KeySample k = keySample(x, y, extent);
            if (k.covered) lowest = int(y), covered += 1.0;
            if (!k.counts) continue;
            perStop[k.bin / kKeyBinsPerStop] += 1u;
            total += 1.0;
        }
    int texel = int(gl_FragCoord.x);
    if (total < 1.0) {
        // Nothing covered: the identity, which draws nothing anyway, no light, and nothing standing.
        outKey = texel == 0 ? vec4(0.0, 1.0, 0.0, 0.0) : texel == 1 ? vec4(0.0, 0.0, 1.0, 0.0) : vec4(0.0);
        return;
    }
    float lights = max(percentile(perStop, total, kKeyLightsPercentile, extent), kKeyLeastLight);
    float darks = percentile(perStop, total, kKeyBlackPercentile, extent);
    if (texel >= 1) {
        vec4 light = keyLight(extent, percentile(perStop, total, kKeyLightFitPercentile, extent), lights);
        outKey = texel == 1 ? light : standing(extent, texel == 3, light, lowest, covered);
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
