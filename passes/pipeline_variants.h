// The charcoal pass's pipelines, one per G-buffer layout and grain model: they and the output encoding are
// the shader's specialization constants (shaders/shared/charcoal_params.h), so nothing per pixel branches on
// them. The Context compiles the layouts it was told of at creation and any other on first use.
#pragma once

#include "charcoal/charcoal.h"
#include "core/fullscreen_pass.h"

#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace charcoal::passes {

// What a pipeline is specialized for: everything the shader branches on that does not change per pixel.
struct PipelineKey {
    GBufferLayout layout;
    GrainModel grain = GrainModel::Coherent;
    DebugView debugView = DebugView::None;
    bool abstraction = false; // the intensity is the tone abstraction's
    OutputLayer layer = OutputLayer::Drawing;
    // The G-buffer read as storage images of this format (passes/gbuffer_reads.h): the shader built with
    // CHARCOAL_GBUFFER_FORMAT, on the pass whose layout types those bindings so. UNDEFINED: sampled.
    VkFormat gbufferStorage = VK_FORMAT_UNDEFINED;
    friend bool operator==(const PipelineKey&, const PipelineKey&) = default;
};

struct PipelineVariant {
    PipelineKey key;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

struct PipelineVariants {
    // Empty: shaders/charcoal.frag (built with CHARCOAL_GBUFFER_FORMAT for a key's gbufferStorage). The
    // benchmark's ablations and the tone abstraction's first pass, which reads the G-buffer as the charcoal
    // pass does, name their own, and sample the G-buffer.
    std::span<const uint32_t> fragmentSpirv;
    // kOutput* of shaders/shared/output_encoding.h: display-referred, linear (SRGB, float, scRGB) or PQ (HDR10).
    uint32_t outputEncoding = 0;
    VkFormat outputFormat = VK_FORMAT_UNDEFINED;
    std::vector<PipelineVariant> variants; // under *guard
    std::unique_ptr<std::mutex> guard = std::make_unique<std::mutex>();
};

// The pipeline for `key`, compiled and kept when it is not there yet. Thread-safe (Context::prepare compiles
// on a loading thread while record() draws): the compile runs outside the lock, so a record() that finds
// its pipeline never waits for another thread's compile.
VkPipeline pipelineFor(const core::Device& device, const core::FullscreenPass& pass,
                       PipelineVariants& variants, const PipelineKey& key);
// The G-buffer layouts that have a pipeline, each once, in the order they were first compiled.
// Whether `key`'s pipeline is compiled (pipelineFor would return it without compiling).
bool hasPipeline(const PipelineVariants& variants, const PipelineKey& key);

std::vector<GBufferLayout> compiledLayouts(const PipelineVariants& variants);
void destroyPipelineVariants(const core::Device& device, PipelineVariants& variants);

} // namespace charcoal::passes
