// Tone abstraction (Params::abstraction, coherent grain): the shading simplified the way an artist draws the
// form, not every ripple of the mesh. Two fullscreen passes before the charcoal pass, recorded into the
// same command buffer every frame it is on: the surface's intensity (decoded from the G-buffer exactly as
// the charcoal pass decodes it, shaders/gbuffer_decode.glsl) blurred edge-aware along the rows
// (shaders/tone_abstraction_rows.frag), then the columns (shaders/tone_abstraction_columns.frag), at a
// third of the output's resolution in each direction (kAbstractionDownsample): the blur is wide (sigma
// 8 px at 1080 lines), so a ninth of the texels carry it, and the charcoal pass upsamples it guided by
// each pixel's own intensity
// (shaders/abstract_tone.glsl), which keeps silhouettes and steps of tone at full resolution.
#pragma once

#include "charcoal/charcoal.h"
#include "core/baked_image.h"
#include "passes/pipeline_variants.h"

#include "shaders/shared/charcoal_params.h"

#include <span>

namespace charcoal::passes {

struct ToneAbstraction {
    // Both R16G16B16A16_SFLOAT at abstractionExtent(maxExtent), and -1 in g where nothing is covered:
    core::BakedImage
        rows; // (row-filtered oversaturated intensity, own saturated intensity, octahedral normal)
    PipelineVariants rowsPipelines; // the rows pass per G-buffer layout, on rows.pass (the charcoal bindings)
    core::BakedImage
        columns; // (abstracted intensity, own saturated intensity, octahedral normal): the upsampling's guide
};

// The abstraction's images' size for an output of `extent`: divided by kAbstractionDownsample, rounded up.
VkExtent2D abstractionExtent(VkExtent2D extent);

// Whether a frame with these Params abstracts its tone: the coherent grain's, with abstraction > 0.
bool abstractsTone(const Params& params);

ToneAbstraction createToneAbstraction(const core::Device& device, VkExtent2D maxExtent,
                                      uint32_t framesInFlight, bool pushDescriptors);
void destroyToneAbstraction(const core::Device& device, ToneAbstraction& abstraction);

// Compiles the rows pass for `layout` now rather than at its first frame.
// Whether prepareToneAbstraction has compiled `layout`'s pipeline.
bool isToneAbstractionPrepared(const ToneAbstraction& abstraction, const GBufferLayout& layout);
void prepareToneAbstraction(const core::Device& device, ToneAbstraction& abstraction,
                            const GBufferLayout& layout);

// Records both passes over `extent`. `gbuffer` holds the charcoal pass's descriptors (only the G-buffer ones
// are read) and the G-buffer images are in the fragment-sampled state; `drawing` and `pc` are the frame's
// drawing uniforms and charcoal push block. The abstracted intensity ends in the fragment-sampled state.
void recordToneAbstraction(const core::Device& device, ToneAbstraction& abstraction, VkCommandBuffer cmd,
                           uint32_t slot, const GBufferLayout& layout, VkExtent2D extent,
                           std::span<const VkDescriptorImageInfo> gbuffer,
                           const VkDescriptorBufferInfo& drawing, const shader::CharcoalPushConstants& pc);

} // namespace charcoal::passes
