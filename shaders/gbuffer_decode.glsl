// The G-buffer as the contract describes it (docs/gbuffer.md), decoded per pixel: the one reading of it,
// shared by the charcoal pass (charcoal.frag) and the tone abstraction's first pass (tone_abstraction_rows.frag).
// The includer declares the push block `pc` (CharcoalPushConstants), the drawing's block
// (drawing_uniforms.glsl) and `kClassicTone` (the article's intensity, unkeyed) before including this file.

// The colour images are read texel by texel: through samplers, or, built with CHARCOAL_GBUFFER_FORMAT (the
// pipelines for G-buffers whose images allow it: passes/gbuffer_reads.h), as storage images of that format
// (every image of the G-buffer has it) with imageLoad in GENERAL layout, which a CPU rasterizer serves for
// less (docs/performance.md, "Storage-image reads").
#ifdef CHARCOAL_GBUFFER_FORMAT
layout(set = 0, binding = kBindingGBuffer0 + 0, CHARCOAL_GBUFFER_FORMAT) uniform readonly image2D gbuffer0;
layout(set = 0, binding = kBindingGBuffer0 + 1, CHARCOAL_GBUFFER_FORMAT) uniform readonly image2D gbuffer1;
layout(set = 0, binding = kBindingGBuffer0 + 2, CHARCOAL_GBUFFER_FORMAT) uniform readonly image2D gbuffer2;
layout(set = 0, binding = kBindingGBuffer0 + 3, CHARCOAL_GBUFFER_FORMAT) uniform readonly image2D gbuffer3;
#define CHARCOAL_GBUFFER_TEXEL(image, pixel) imageLoad(image, pixel)
#else
layout(set = 0, binding = kBindingGBuffer0 + 0) uniform sampler2D gbuffer0;
layout(set = 0, binding = kBindingGBuffer0 + 1) uniform sampler2D gbuffer1;
layout(set = 0, binding = kBindingGBuffer0 + 2) uniform sampler2D gbuffer2;
layout(set = 0, binding = kBindingGBuffer0 + 3) uniform sampler2D gbuffer3;
#define CHARCOAL_GBUFFER_TEXEL(image, pixel) texelFetch(image, pixel, 0)
#endif
layout(set = 0, binding = kBindingDepth) uniform sampler2D gbufferDepth;
layout(set = 0, binding = kBindingKey) uniform sampler2D keyImage; // the frame's key (tone_key.frag)

// The G-buffer layout (ContextCreateInfo / GBufferLayout): every branch on it below is decided when the
// pipeline is specialized.
layout(constant_id = kSpecNormalRef) const uint kNormalRef = 0u;
layout(constant_id = kSpecNormalEncoding) const uint kNormalEncoding = kNormalSignedXyz;
layout(constant_id = kSpecHasIntensity) const uint kHasIntensity = 1u;
layout(constant_id = kSpecIntensityRef) const uint kIntensityRef = 4u;
layout(constant_id = kSpecUvRef) const uint kUvRef = 5u;
layout(constant_id = kSpecCoverageSource) const uint kCoverageSource = kCoverageChannel;
layout(constant_id = kSpecCoverageRef) const uint kCoverageRef = 3u;
layout(constant_id = kSpecAnchor) const uint kAnchor = kAnchorUv;
layout(constant_id = kSpecPositionRef) const uint kPositionRef = 8u;
layout(constant_id = kSpecViewDepthRef) const uint kViewDepthRef = kNoChannel;
layout(constant_id = kSpecObjectIdRef) const uint kObjectIdRef = kNoChannel;
layout(constant_id = kSpecGroundRef) const uint kGroundRef = kNoChannel;
const bool kHasViewDepth = kViewDepthRef != kNoChannel;
const bool kHasObjectId = kObjectIdRef != kNoChannel;
const bool kHasGround = kGroundRef != kNoChannel;

// The G-buffer images are separate bindings (not an array) so no descriptor-indexing feature is needed;
// the image index is a specialization constant, so only one case survives compilation.
// `pixel` counts from the rendered rectangle's corner; FrameInfo::inputOffset places it in the G-buffer.
ivec2 gbufferTexel(ivec2 pixel) {
    return pixel + ivec2(pc.frame.x & 0xffffu, pc.frame.x >> 16u);
}

vec4 fetchImage(uint image, ivec2 rectPixel) {
    ivec2 pixel = gbufferTexel(rectPixel);
    switch (image) {
    case 0u: return CHARCOAL_GBUFFER_TEXEL(gbuffer0, pixel);
    case 1u: return CHARCOAL_GBUFFER_TEXEL(gbuffer1, pixel);
    case 2u: return CHARCOAL_GBUFFER_TEXEL(gbuffer2, pixel);
    default: return CHARCOAL_GBUFFER_TEXEL(gbuffer3, pixel);
    }
}

// `count` consecutive channels from a reference (image * 4 + first channel), in x, y, z.
vec3 fetchChannels(uint reference, uint count, ivec2 pixel) {
    vec4 texel = fetchImage(reference / kChannelsPerImage, pixel);
    uint first = reference % kChannelsPerImage;
    return vec3(texel[first], count > 1u ? texel[first + 1u] : 0.0, count > 2u ? texel[first + 2u] : 0.0);
}

vec3 decodeOctahedral(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return n;
}

vec3 decodeNormal(ivec2 pixel) {
    const bool octahedral = kNormalEncoding == kNormalSignedOctahedral || kNormalEncoding == kNormalUnormOctahedral;
    vec3 stored = fetchChannels(kNormalRef, octahedral ? 2u : 3u, pixel);
    if (kNormalEncoding == kNormalUnormXyz || kNormalEncoding == kNormalUnormOctahedral) stored = stored * 2.0 - 1.0;
    vec3 n = octahedral ? decodeOctahedral(stored.xy) : stored;
    // A zero normal (a cleared background texel) lights to 0 instead of becoming NaN.
    float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}

// Whether the pixel's 2x2 quad straddles a silhouette (its coverage differs across it): there the quad's
// derivatives of anything on the surface mix two surfaces. Call in the quad's uniform control flow.
bool quadCrossesSilhouette(float coverage) {
    return dFdxFine(coverage) != 0.0 || dFdyFine(coverage) != 0.0;
}

float decodeCoverage(ivec2 pixel) {
    if (kCoverageSource == kCoverageChannel) return clamp(fetchChannels(kCoverageRef, 1u, pixel).x, 0.0, 1.0);
    float depth = texelFetch(gbufferDepth, gbufferTexel(pixel), 0).r;
    return (kCoverageSource == kCoverageDepthReversed ? depth > 0.0 : depth < 1.0) ? 1.0 : 0.0;
}

// The view depth (the distance along the view axis, any unit, > 0 on a surface), the object ID (equal over
// one object, different between two) and the ground mask (1: ground, 0: subject), where the layout has them.
float decodeViewDepth(ivec2 pixel) {
    return kHasViewDepth ? fetchChannels(kViewDepthRef, 1u, pixel).x : 0.0;
}
float decodeObjectId(ivec2 pixel) {
    return kHasObjectId ? fetchChannels(kObjectIdRef, 1u, pixel).x : 0.0;
}
float decodeGround(ivec2 pixel) {
    return kHasGround ? clamp(fetchChannels(kGroundRef, 1u, pixel).x, 0.0, 1.0) : 0.0;
}

#include "key.glsl"

// The surface's intensity before the contrast enhancement: ambient plus Lambert (the G-buffer's, or the
// normal's under Params::light), oversaturated to whiten the lit side (the closure effect). Unsaturated
// here: the tone abstraction averages it so, and a highlight oversaturated past 1 stays bare paper when
// blurred with a little less bright neighbours.
// A light medium (Params::medium, white chalk on toned paper; pc.inkColor.a = 1) is laid where the light
// falls: the shadow's darkness 1 - (ambient + Lambert) is what it sees as light, oversaturated the same
// way, so closure leaves the shadows as bare paper as it leaves a dark medium's highlights.
// The intensity as the G-buffer has it: its own channel, else Lambert from the normal and the light.
float storedIntensity(ivec2 pixel) {
    return kHasIntensity != 0u ? fetchChannels(kIntensityRef, 1u, pixel).x
                               : clamp(dot(decodeNormal(pixel), pc.lightAmbient.xyz), 0.0, 1.0);
}

float oversaturatedIntensity(ivec2 pixel) {
    float lambert = keyedIntensity(storedIntensity(pixel), kClassicTone);
    if (!kClassicTone) lambert = formShadowHeld(lambert, decodeNormal(pixel));
    float light = pc.lightAmbient.w + lambert;
    return (pc.inkColor.a != 0.0 ? 1.0 - light : light) * pc.tone.x;
}

// The same, saturated: the intensity I the pass draws.
float litIntensity(ivec2 pixel) {
    return clamp(oversaturatedIntensity(pixel), 0.0, 1.0);
}
