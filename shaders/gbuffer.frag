#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/gbuffer_params.h"

layout(push_constant) uniform Push { GBufferPushConstants pc; };

layout(location = 0) in vec3 worldNormal;
layout(location = 1) in vec2 surfaceUv;

layout(location = kGBufferLocationNormalCoverage) out vec4 outNormalCoverage;
layout(location = kGBufferLocationIntensityUv) out vec4 outIntensityUv;

void main() {
    // Open meshes show their inside: a back face is shaded with the normal that faces the viewer.
    vec3 n = normalize(worldNormal) * (gl_FrontFacing ? 1.0 : -1.0);
    float lambert = clamp(dot(n, pc.light.xyz), 0.0, 1.0);
    outNormalCoverage = vec4(n, 1.0);
    // w: the view depth (clip w of a perspective projection is the distance along the view axis), for the
    // drawing's lines (shaders/lines.glsl).
    outIntensityUv = vec4(lambert, surfaceUv, 1.0 / gl_FragCoord.w);
}
