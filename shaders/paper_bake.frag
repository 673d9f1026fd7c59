#version 460
// The paper term of the charcoal pass, once per pixel of the output extent (shaders/shared/paper_params.h):
// the screen-space bump of Nuebel's step 6, the paper normal map lit by the light in paper space.
#extension GL_GOOGLE_include_directive : require
#include "shared/paper_params.h"

layout(set = 0, binding = kPaperBindingNormals) uniform sampler2D paperNormals;

layout(push_constant) uniform Push { PaperPushConstants pc; };

layout(location = 0) out float outPaper;
layout(location = 1) out float outHeight;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec2 extent = pc.frame.yz;
    // Square tiles, paperScale of them over the image height, so the paper keeps its size relative to the
    // picture at any resolution. Bumping in screen space (not tangent space) keeps the paper continuous
    // across silhouettes: the model is drawn on the paper, not wrapped in it.
    // The page slid by pc.height.zw (dynamic paper): this pixel shows the page where it was that far back.
    vec2 screenUv = (vec2(pixel) - pc.height.zw + 0.5) / extent;
    vec2 paperUv = vec2(screenUv.x * extent.x / extent.y, screenUv.y) * pc.frame.x;
    vec4 texel = texture(paperNormals, paperUv);
    vec3 paperNormal = texel.xyz * 2.0 - 1.0;
    paperNormal = normalize(vec3(paperNormal.xy * pc.light.w, max(paperNormal.z, 1e-3)));
    outPaper = clamp(dot(pc.light.xyz, paperNormal), 0.0, 1.0);
    // The paper's tooth for the coherent grain: its height in standard deviations around its mean.
    outHeight = (texel.a - pc.height.x) * pc.height.y;
}
