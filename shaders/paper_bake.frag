#version 460
// The paper term of the charcoal pass, once per pixel of the output extent (shaders/shared/paper_params.h):
// the screen-space bump of Nuebel's step 6, the paper normal map lit by the light in paper space.
#extension GL_GOOGLE_include_directive : require
#include "shared/paper_params.h"

layout(set = 0, binding = kPaperBindingNormals) uniform sampler2D paperNormals;

layout(push_constant) uniform Push { PaperPushConstants pc; };

layout(location = 0) out float outPaper;
layout(location = 1) out float outHeight;

// Square tiles, pc.frame.x of them over the image height, so the paper keeps its size relative to the
// picture at any resolution: the paper texture's coordinates of a point of the page, in output pixels (the
// plain lookup below writes the same out in the order whose rounding the goldens were made with).
vec2 paperUvOf(vec2 pagePoint) {
    return pagePoint / pc.frame.z * pc.frame.x;
}

// The page's height (standard deviations about its mean) and slopes (the normal's xy over its z) at a point
// of the page, the slopes turned into screen axes by the page's roll.
struct PageSample {
    float height;
    vec2 slope;
};

PageSample pageAt(vec2 uv) {
    vec4 texel = texture(paperNormals, uv);
    vec3 n = texel.xyz * 2.0 - 1.0;
    PageSample s;
    s.height = (texel.a - pc.height.x) * pc.height.y;
    s.slope = n.xy / max(n.z, 1e-3);
    return s;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec2 extent = pc.frame.yz;
    vec3 paperNormal;
    float height;
    if (pc.motion.w != 0.0) {
        // Bumping in screen space (not tangent space) keeps the paper continuous across silhouettes: the
        // model is drawn on the paper, not wrapped in it. The page slid by pc.height.zw (dynamic paper):
        // this pixel shows the page where it was that far back.
        vec2 screenUv = (vec2(pixel) - pc.height.zw + 0.5) / extent;
        vec2 paperUv = vec2(screenUv.x * extent.x / extent.y, screenUv.y) * pc.frame.x;
        vec4 texel = texture(paperNormals, paperUv);
        paperNormal = texel.xyz * 2.0 - 1.0;
        height = (texel.a - pc.height.x) * pc.height.y;
    } else {
        // The page turned by the roll and magnified by the zoom about its fixed point, and fractal so that
        // its tooth keeps its size on screen at any zoom (Cunzi et al.'s dynamic canvas; the infinite zoom
        // the coherent grain makes of its noise): of the octaves of the page, copies of it 2^j times finer,
        // the two whose texels are nearest the unzoomed page's are blended by the fraction of log2 zoom,
        // variance-preserving, each octave shifted by its own fixed amount so the two are independent.
        vec2 centre = 0.5 * extent;
        vec2 fromFixed = vec2(pixel) + 0.5 - centre - pc.height.zw;
        vec2 turned = vec2(pc.motion.y * fromFixed.x + pc.motion.z * fromFixed.y,
                           -pc.motion.z * fromFixed.x + pc.motion.y * fromFixed.y);
        float k0 = floor(pc.motion.x), t = pc.motion.x - k0;
        float w0 = 1.0 - t, w1 = t;
        vec2 shift0 = fract(vec2(0.7548776662, 0.5698402910) * k0) * extent.y;
        vec2 shift1 = fract(vec2(0.7548776662, 0.5698402910) * (k0 + 1.0)) * extent.y;
        PageSample s0 = pageAt(paperUvOf(centre + turned * exp2(-t) + shift0));
        PageSample s1 = pageAt(paperUvOf(centre + turned * exp2(1.0 - t) + shift1));
        float norm = 1.0 / sqrt(w0 * w0 + w1 * w1);
        height = (w0 * s0.height + w1 * s1.height) * norm;
        vec2 slope = (w0 * s0.slope + w1 * s1.slope) * norm;
        // The page's slopes turned with it. They are in the normal map's axes, y up, where a turn clockwise
        // on the screen (y down) is the rotation by -roll.
        slope = vec2(pc.motion.y * slope.x + pc.motion.z * slope.y, -pc.motion.z * slope.x + pc.motion.y * slope.y);
        paperNormal = normalize(vec3(slope, 1.0));
    }
    paperNormal = normalize(vec3(paperNormal.xy * pc.light.w, max(paperNormal.z, 1e-3)));
    outPaper = clamp(dot(pc.light.xyz, paperNormal), 0.0, 1.0);
    // The paper's tooth for the coherent grain: its height in standard deviations around its mean.
    outHeight = height;
}
