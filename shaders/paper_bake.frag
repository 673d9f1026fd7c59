#version 460
// The paper term of the charcoal pass, once per pixel of the output extent (shaders/shared/paper_params.h):
// the screen-space bump of Nuebel's step 6, the paper normal map lit by the light in paper space.
#extension GL_GOOGLE_include_directive : require
#include "shared/paper_params.h"

layout(set = 0, binding = kPaperBindingNormals) uniform sampler2D paperNormals;

layout(push_constant) uniform Push { PaperPushConstants pc; };
layout(constant_id = kPaperSpecMovingPage) const bool kMovingPage = false;

layout(location = 0) out float outPaper;
layout(location = 1) out float outHeight;

// The page's height (standard deviations about its mean) and slopes (the normal's xy over its z) at a point
// of the page, the slopes turned into screen axes by the page's roll.
struct PageSample {
    float height;
    vec2 slope;
};

// The tooth: the height less its mean over 8x8 texels (three levels coarser), in standard deviations of
// that fine height, so the ink catches on the page's grain and not on its slow undulation (which would
// blot a dark tone with white patches).
float fineHeight(float height, float coarse) {
    return (height - coarse) * pc.height.y;
}

PageSample pageAt(vec2 uv, float lod) {
    vec4 texel = textureLod(paperNormals, uv, lod);
    vec3 n = texel.xyz * 2.0 - 1.0;
    PageSample s;
    s.height = fineHeight(texel.a, textureLod(paperNormals, uv, lod + 3.0).a);
    s.slope = n.xy / max(n.z, 1e-3);
    return s;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec2 extent = pc.frame.yz;
    vec3 paperNormal;
    float height;
    if (!kMovingPage) {
        // Bumping in screen space (not tangent space) keeps the paper continuous across silhouettes: the
        // model is drawn on the paper, not wrapped in it. Square tiles, pc.frame.x of them over the image
        // height, so the paper keeps its size relative to the picture at any resolution. The page slid by
        // pc.height.zw (dynamic paper): this pixel shows the page where it was that far back.
        vec2 screenUv = (vec2(pixel) - pc.height.zw + 0.5) / extent;
        vec2 paperUv = vec2(screenUv.x * extent.x / extent.y, screenUv.y) * pc.frame.x;
        vec4 texel = texture(paperNormals, paperUv);
        paperNormal = texel.xyz * 2.0 - 1.0;
        height = fineHeight(texel.a, texture(paperNormals, paperUv, 3.0).a);
    } else {
        // The page turned by the roll and magnified by the zoom about its fixed point, and fractal so that
        // its tooth keeps its size on screen at any zoom (Cunzi et al.'s dynamic canvas; the infinite zoom
        // the coherent grain makes of its noise): of the octaves of the page, copies of it 2^j times finer,
        // the two whose texels are nearest the unzoomed page's, blended variance-preserving by the fraction
        // of log2 zoom, each octave shifted by its own fixed amount so the two are independent
        // (passes/paper_bake.cpp sets out both octaves' coordinates).
        vec2 at = gl_FragCoord.xy;
        vec2 uv0 = vec2(dot(pc.octave0.xy, at), dot(vec2(-pc.octave0.y, pc.octave0.x), at)) + pc.octave0.zw;
        vec2 uv1 = vec2(dot(pc.octave1.xy, at), dot(vec2(-pc.octave1.y, pc.octave1.x), at)) + pc.octave1.zw;
        PageSample s0 = pageAt(uv0, pc.turn.z);
        PageSample s1 = pageAt(uv1, pc.turn.z + 1.0);
        height = pc.blend.x * s0.height + pc.blend.y * s1.height;
        vec2 slope = pc.blend.x * s0.slope + pc.blend.y * s1.slope;
        // The page's slopes turned with it. They are in the normal map's axes, y up, where a turn clockwise
        // on the screen (y down) is the rotation by -roll.
        slope = vec2(pc.turn.x * slope.x + pc.turn.y * slope.y, -pc.turn.y * slope.x + pc.turn.x * slope.y);
        paperNormal = normalize(vec3(slope, 1.0));
    }
    paperNormal = normalize(vec3(paperNormal.xy * pc.light.w, max(paperNormal.z, 1e-3)));
    outPaper = clamp(dot(pc.light.xyz, paperNormal), 0.0, 1.0);
    // The paper's tooth for the coherent grain: its fine height in standard deviations around its mean.
    outHeight = height;
}
