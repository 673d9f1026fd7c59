// The raster G-buffer pass's push constants and attachment locations, shared by GLSL and C++ (see
// offline/raster/raster_pass.cpp). The attachment encodings are the G-buffer contract of docs/gbuffer.md.
#ifndef CHARCOAL_SHADERS_SHARED_GBUFFER_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_GBUFFER_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

CHARCOAL_SHARED_CONST kGBufferLocationNormalCoverage = 0; // RGBA16F: xyz world normal (unit), w coverage
CHARCOAL_SHARED_CONST kGBufferLocationIntensityUv = 1;    // RGBA16F: x Lambert intensity, yz surface UV, w 0

// The multisample resolve's bindings (shaders/gbuffer_resolve.frag).
CHARCOAL_SHARED_CONST kResolveBindingNormalCoverage = 0;
CHARCOAL_SHARED_CONST kResolveBindingIntensityUv = 1;
CHARCOAL_SHARED_CONST kResolveBindingCount = 2;

CHARCOAL_SHARED_CONST kVertexLocationPosition = 0;
CHARCOAL_SHARED_CONST kVertexLocationNormal = 1;
CHARCOAL_SHARED_CONST kVertexLocationUv = 2;

struct GBufferPushConstants {
    mat4 viewProjection; // world to clip (Vulkan: y down, depth 0..1)
    vec4 light;          // xyz: unit direction towards the light, world space; w: unused
};

CHARCOAL_SHARED_END
#endif
