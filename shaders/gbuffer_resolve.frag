#version 460
// The raster G-buffer's multisample resolve (offline/raster/raster_pass.cpp): fractional coverage for clean
// silhouettes. Coverage is the fraction of the pixel's samples the mesh covers; the normal and intensity
// are the mean of the covered samples alone (the normal renormalised), so an edge pixel blends the
// surface's own shading with the paper by its coverage and no background value leaks in (no halo). The UV
// is one covered sample's, not a mean: it anchors the grain to a point of the surface, and a mean across a
// UV seam would be a point of no triangle. The view depth is the nearest covered sample's (a mean across an
// occlusion is a depth of neither surface): the surface in front, on whose side the lines are drawn, so a
// pixel an occluding contour crosses keeps the near depth until the contour has left all of its samples,
// not only the first one. The lines' flicker under a 0.05 degree yaw of the bunny (charcoal_bench_coherence,
// 4 samples): 3.27 % of their pixels with the first covered sample's depth, 2.96 % with the nearest.
#extension GL_GOOGLE_include_directive : require
#include "shared/gbuffer_params.h"

layout(set = 0, binding = kResolveBindingNormalCoverage) uniform sampler2DMS normalCoverage;
layout(set = 0, binding = kResolveBindingIntensityUv) uniform sampler2DMS intensityUv;

layout(constant_id = 0) const int kSamples = 4;

layout(location = kGBufferLocationNormalCoverage) out vec4 outNormalCoverage;
layout(location = kGBufferLocationIntensityUv) out vec4 outIntensityUv;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 normal = vec3(0.0);
    float intensity = 0.0;
    vec2 uv = vec2(0.0);
    float depth = 0.0;
    float covered = 0.0;
    for (int s = 0; s < kSamples; ++s) {
        vec4 nc = texelFetch(normalCoverage, pixel, s);
        if (nc.w > 0.0) { // the mesh's samples: coverage 1; the background's: cleared to 0
            vec4 iuv = texelFetch(intensityUv, pixel, s);
            if (covered == 0.0) uv = iuv.yz;
            depth = covered == 0.0 ? iuv.w : min(depth, iuv.w);
            normal += nc.xyz;
            intensity += iuv.x;
            covered += 1.0;
        }
    }
    if (covered == 0.0) {
        outNormalCoverage = vec4(0.0);
        outIntensityUv = vec4(0.0);
        return;
    }
    float len = length(normal);
    outNormalCoverage = vec4(len > 0.0 ? normal / len : vec3(0.0), covered / float(kSamples));
    outIntensityUv = vec4(intensity / covered, uv, depth);
}
