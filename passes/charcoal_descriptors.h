// What the charcoal pass's descriptor set holds for a frame (shaders/shared/charcoal_params.h bindings):
// the G-buffer images, depth when coverage comes from it, the noise textures, the baked paper and tone curve,
// and the abstracted tone.
#pragma once

#include "charcoal/charcoal.h"
#include "core/fullscreen_pass.h"
#include "passes/paper_bake.h"
#include "passes/tone_curve.h"
#include "textures/texture_set.h"

#include "shaders/shared/charcoal_params.h"

#include <array>

namespace charcoal::passes {

using CharcoalDescriptors = std::array<VkDescriptorImageInfo, shader::kBindingCount>;

// Depth is sampled in SHADER_READ_ONLY_OPTIMAL like the colour images: unlike the depth-stencil read-only
// layouts it asks nothing of the image but SAMPLED usage.
inline constexpr VkImageLayout kDepthReadLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

// The bindings the pass reads as storage images (FullscreenPassDesc::storageImages): the paper it bakes
// itself, read with imageLoad in GENERAL layout, which lavapipe serves for less than a texelFetch through a
// sampler (2 % of the coherent pass at 1080p, 3 % of the classic: docs/performance.md, "Storage-image
// reads").
inline constexpr uint32_t kCharcoalStorageImages =
    1u << shader::kBindingPaperShade | 1u << shader::kBindingPaperHeight;

// And the G-buffer's colour images, for the pass that reads them as storage images
// (ContextCreateInfo::gbufferStorageFormat: passes/gbuffer_reads.h).
inline constexpr uint32_t kGBufferStorageImages = ((1u << shader::kMaxGBufferImages) - 1u)
                                                  << shader::kBindingGBuffer0;

// The charcoal pass's descriptor set layout, push block and drawing uniforms, shared by the passes that read
// the G-buffer through shaders/gbuffer_decode.glsl (the tone abstraction's rows, the key), so one
// CharcoalDescriptors serves them all. `gbufferStorage`: the charcoal pass's layout that reads the G-buffer
// as storage images (the other passes keep sampling it, in GENERAL layout then).
inline core::FullscreenPassDesc charcoalPassDesc(uint32_t framesInFlight, bool pushDescriptors,
                                                 bool gbufferStorage = false) {
    return {shader::kBindingCount,
            sizeof(shader::CharcoalPushConstants),
            framesInFlight,
            pushDescriptors,
            1,
            kCharcoalStorageImages | (gbufferStorage ? kGBufferStorageImages : 0u)};
}

bool usesDepth(const GBufferLayout& layout);

// `pointSampler` reads the frame-sized sampled images (G-buffer, depth, abstracted tone) texel by
// texel. `abstractTone`: the tone abstraction's output, or null when the frame does not read it; `key`
// the frame's key (passes/tone_key.h), or null when it does not read it or is writing it.
// `gbufferState`: the state the G-buffer's colour images are read in (passes/gbuffer_reads.h), whose
// layout the descriptors name; the same entries serve a storage binding, which ignores the sampler.
CharcoalDescriptors charcoalDescriptors(const GBufferInput& gbuffer, const ImageState& gbufferState,
                                        VkSampler pointSampler, const textures::TextureSet& textures,
                                        const PaperBake& paper, const ToneCurve& toneCurve,
                                        VkImageView abstractTone, VkImageView key);

} // namespace charcoal::passes
