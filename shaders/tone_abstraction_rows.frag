#version 460
// Tone abstraction, first pass (passes/tone_abstraction.h): the surface's intensity blurred along the rows,
// edge-aware, so the charcoal pass shades the form and not every ripple of the mesh. A cross-bilateral
// filter split into rows then columns (tone_abstraction_columns.frag):
//   * spatial: a Gaussian of sigma pixels, sampled by taps spaced at most sigma / 2 apart;
//   * the silhouette: background texels take no part, and partly covered ones in proportion to their
//     coverage, so no paper value is blurred into the surface and the edge keeps its own tone;
//   * the tone's own edges: a neighbour's weight falls with its intensity's distance from this pixel's
//     (a Gaussian of sigma_range on the saturated intensities the picture shows, edge_stop.glsl), so a cast
//     shadow's or an occlusion's step stays a step.
// What is averaged is the oversaturated intensity before its saturation, so highlights past 1 stay bare
// paper (the closure) and only the mid-tones' ripples go. The form's own edges stop it too: a neighbour
// whose normal has turned, or whose depth has stepped, takes little part (edge_stop.glsl), so the features
// of a face survive. Writes (filtered oversaturated intensity, this pixel's own saturated intensity, its
// normal octahedral), or (0, -1, 0, 0) where nothing is covered: the column pass needs them all. The
// filtered intensity carries the contact accents (contact.glsl), darkened where an object meets another.
#extension GL_GOOGLE_include_directive : require
#include "shared/abstraction_params.h"
#include "shared/charcoal_params.h"

layout(push_constant) uniform Push { CharcoalPushConstants pc; };
#include "drawing_uniforms.glsl"

const bool kClassicTone = false; // the abstraction is the coherent model's
#include "gbuffer_decode.glsl"
#include "edge_stop.glsl"
#include "hash.glsl"
#include "figure_ground.glsl"
#include "contact.glsl"

layout(location = 0) out vec4 outRows;

void main() {
    // One texel per block of kAbstractionDownsample^2 pixels of the output (passes/tone_abstraction.h):
    // this texel filters the row of its block's first pixel, at the full resolution's tap positions.
    ivec2 pixel = ivec2(gl_FragCoord.xy) * int(kAbstractionDownsample);
    if (decodeCoverage(pixel) <= 0.0) {
        outRows = vec4(0.0, -1.0, 0.0, 0.0);
        return;
    }
    float own = litIntensity(pixel);
    vec3 normal = decodeNormal(pixel);
    float depth = decodeViewDepth(pixel);
    int lastColumn = int(pc.frame.y) - 1, taps = int(pc.abstraction.z);
    float sum = 0.0, weights = 0.0;
    for (int k = -taps; k <= taps; ++k) {
        float d = float(k) * pc.abstraction.y;
        ivec2 q = ivec2(clamp(pixel.x + int(round(d)), 0, lastColumn), pixel.y);
        float coverage = decodeCoverage(q);
        if (coverage <= 0.0) continue;
        float intensity = oversaturatedIntensity(q), step = clamp(intensity, 0.0, 1.0) - own;
        float w = exp(-d * d * pc.abstraction.x) * rangeWeight(step, pc.abstraction.w) * coverage *
                  normalWeight(normal, decodeNormal(q)) * depthWeight(depth, decodeViewDepth(q));
        sum += w * intensity;
        weights += w;
    }
    // weights > 0: k = 0 is this covered pixel. A zero normal (Lambert from no normal) encodes as (0, 0).
    // The contact accents (contact.glsl) darken what is blurred, not the pixel's own intensity, so the
    // edge-stops of the blur and of its upsampling still see the surface's own tone; a hollow within the
    // subject by kSelfHollow of that, and none where the surface is saturated (the lights stay paper).
    vec2 hollow = drawing.geometry.x > 0.0 ? contactAccent(pixel) : vec2(0.0);
    float accent = drawing.geometry.x * (hollow.x + kSelfHollow * hollow.y * (1.0 - smoothstep(0.8, 1.0, own)));
    // A light medium's intensity is the light's absence (gbuffer_decode.glsl): a contact, dark, takes less
    // chalk, so the accent raises it.
    if (pc.inkColor.a != 0.0) accent = -accent;
    outRows = vec4(sum / weights - accent, own, dot(normal, normal) > 0.0 ? encodeOctahedral(normal) : vec2(0.0));
}
