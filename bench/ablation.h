// The charcoal pass rebuilt from the library's own parts (textures, baked paper, descriptors, push
// constants, pipeline variants), with one stage at a time replaced by a cheap stand-in
// (CHARCOAL_BENCH_WITHOUT_* in shaders/charcoal.frag): what each stage costs, measured, not guessed.
#pragma once

#include "charcoal/charcoal.h"
#include "core/fullscreen_pass.h"
#include "offline/device/headless_device.h"
#include "passes/drawing_uniforms.h"
#include "passes/paper_bake.h"
#include "passes/pipeline_variants.h"
#include "passes/tone_abstraction.h"
#include "passes/tone_curve.h"
#include "passes/tone_key.h"
#include "textures/staged_texels.h"
#include "textures/texel_cache.h"
#include "textures/texture_set.h"

#include <span>
#include <vector>

namespace charcoal::bench {

struct AblationVariant {
    const char* name; // the row of the table
    GrainModel grain;
    std::span<const uint32_t> spirv;
    bool abstraction = false; // the tone abstraction's two passes run first (coherent, at its default)
    // A part of the pass timed alone (its own cost, not a difference): the abstraction's passes.
    enum class Alone { No, AbstractionRows, AbstractionPasses } alone = Alone::No;
};

// For each grain model, the whole pass first, then the pass without each of its stages.
std::span<const AblationVariant> ablationVariants();

class AblatedPass {
public:
    AblatedPass(offline::HeadlessDevice& device, VkExtent2D maxExtent);
    ~AblatedPass();
    AblatedPass(const AblatedPass&) = delete;
    AblatedPass& operator=(const AblatedPass&) = delete;

    // Records `variant` of the pass over the frame, with the barriers of the library mode.
    void record(VkCommandBuffer cmd, const FrameInfo& frame, size_t variant);

private:
    offline::HeadlessDevice& device_;
    VkSampler pointSampler_ = VK_NULL_HANDLE;
    core::FullscreenPass pass_;
    std::vector<passes::PipelineVariants> pipelines_; // one per ablation variant
    textures::TextureSet textures_;
    textures::TexelCache texels_;
    textures::TexelStaging staging_; // empty: the ablation never prepares
    passes::PaperBake paper_;
    passes::ToneCurve toneCurve_;
    passes::ToneAbstraction abstraction_;
    passes::ToneKey toneKey_;
    passes::DrawingBuffer drawing_;
};

} // namespace charcoal::bench
