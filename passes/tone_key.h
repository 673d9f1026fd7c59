// The automatic key (Params::key = KeyMode::Auto; docs/drawing.md, "The key"): the frame's white and black
// points, the light fitted to its lit side (for the form shadows) and the subject standing on bare paper (for
// the shadow set under it: Params::groundShadow), baked on the GPU into a 4x1 image every
// frame the drawing keys itself (shaders/tone_key.frag), before the tone abstraction and the charcoal pass
// read it. It reads the G-buffer through the charcoal
// pass's own bindings and decode, as the abstraction's first pass does, so any G-buffer layout keys the
// same way; its pipeline is specialized per layout.
#pragma once

#include "charcoal/charcoal.h"
#include "core/baked_image.h"
#include "passes/pipeline_variants.h"

#include "shaders/shared/charcoal_params.h"

#include <span>

namespace charcoal::passes {

struct ToneKey {
    // R32G32B32A32_SFLOAT, kKeyExtent: (black point, white point, 0, 0), then the key light (xyz) and its
    // confidence (w), then the subject standing on bare paper, two texels (tone_key.frag, standing).
    core::BakedImage bake;
    PipelineVariants pipelines; // per G-buffer layout, on bake.pass (the charcoal bindings)
};

// Whether a frame with these Params reads the frame's key: the coherent drawing's, with KeyMode::Auto.
bool keysFromFrame(const Params& params);

ToneKey createToneKey(const core::Device& device, uint32_t framesInFlight, bool pushDescriptors);
void destroyToneKey(const core::Device& device, ToneKey& key);

// Compiles the pipeline for `layout` now rather than at its first frame.
void prepareToneKey(const core::Device& device, ToneKey& key, const GBufferLayout& layout);
// Whether prepareToneKey has compiled `layout`'s pipeline.
bool isToneKeyPrepared(const ToneKey& key, const GBufferLayout& layout);

// Records the bake. `gbuffer` holds the charcoal pass's descriptors with a stand-in at kBindingKey (the
// image being written cannot be read), `drawing` its uniform buffer; the G-buffer images are in the
// fragment-sampled state. The key ends in the fragment-sampled state.
void recordToneKey(const core::Device& device, ToneKey& key, VkCommandBuffer cmd, uint32_t slot,
                   const GBufferLayout& layout, std::span<const VkDescriptorImageInfo> gbuffer,
                   const VkDescriptorBufferInfo& drawing, const shader::CharcoalPushConstants& pc);

} // namespace charcoal::passes
