#include "passes/tone_abstraction.h"

#include "passes/charcoal_descriptors.h"

#include "shaders/shared/abstraction_params.h"
#include "shaders/tone_abstraction_columns.frag.h"
#include "shaders/tone_abstraction_rows.frag.h"

namespace charcoal::passes {
namespace {

using shader::AbstractionPushConstants;
static_assert(sizeof(AbstractionPushConstants) == 32);

// (intensity, own intensity, octahedral normal): the normal carries the form's edge-stop to the columns
// pass and the upsampling.
constexpr VkFormat kRowsFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kToneFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

// The rows pass reads only the G-buffer, whatever the frame's grain model or debug view: one pipeline per
// layout.
PipelineKey rowsKey(const GBufferLayout& layout) {
    return {layout, GrainModel::Coherent, DebugView::None, false};
}

} // namespace

VkExtent2D abstractionExtent(VkExtent2D extent) {
    constexpr uint32_t s = shader::kAbstractionDownsample;
    return {(extent.width + s - 1) / s, (extent.height + s - 1) / s};
}

bool abstractsTone(const Params& params) {
    return params.grain == GrainModel::Coherent && params.abstraction > 0.0f;
}

ToneAbstraction createToneAbstraction(const core::Device& device, VkExtent2D maxExtent,
                                      uint32_t framesInFlight, bool pushDescriptors) {
    ToneAbstraction a;
    const VkExtent2D size = abstractionExtent(maxExtent);
    try {
        a.rows = core::createBakedImage(device, size, {&kRowsFormat, 1}, {},
                                        charcoalPassDesc(framesInFlight, pushDescriptors));
        a.rowsPipelines.fragmentSpirv = tone_abstraction_rows_frag_spirv;
        a.rowsPipelines.outputFormat = kRowsFormat;
        a.columns =
            core::createBakedImage(device, size, {&kToneFormat, 1}, tone_abstraction_columns_frag_spirv,
                                   {shader::kAbstractionBindingCount, sizeof(AbstractionPushConstants),
                                    framesInFlight, pushDescriptors});
    } catch (...) {
        destroyToneAbstraction(device, a);
        throw;
    }
    return a;
}

void destroyToneAbstraction(const core::Device& device, ToneAbstraction& a) {
    destroyPipelineVariants(device, a.rowsPipelines);
    core::destroyBakedImage(device, a.rows);
    core::destroyBakedImage(device, a.columns);
}

void prepareToneAbstraction(const core::Device& device, ToneAbstraction& a, const GBufferLayout& layout) {
    pipelineFor(device, a.rows.pass, a.rowsPipelines, rowsKey(layout));
}

bool isToneAbstractionPrepared(const ToneAbstraction& a, const GBufferLayout& layout) {
    return hasPipeline(a.rowsPipelines, rowsKey(layout));
}

void recordToneAbstraction(const core::Device& device, ToneAbstraction& a, VkCommandBuffer cmd, uint32_t slot,
                           const GBufferLayout& layout, VkExtent2D extent,
                           std::span<const VkDescriptorImageInfo> gbuffer,
                           const VkDescriptorBufferInfo& drawing, const shader::CharcoalPushConstants& pc) {
    VkPipeline rowsPipeline = pipelineFor(device, a.rows.pass, a.rowsPipelines, rowsKey(layout));
    const VkExtent2D half = abstractionExtent(extent);
    core::recordBake(device, a.rows, cmd, half, gbuffer, &pc, slot, rowsPipeline, {&drawing, 1});
    AbstractionPushConstants columnsPc{pc.abstraction, glm::uvec4(0u, half.width, half.height, 0u)};
    const VkDescriptorImageInfo rows{gbuffer[shader::kBindingGBuffer0].sampler, a.rows.views[0],
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    core::recordBake(device, a.columns, cmd, half, {&rows, 1}, &columnsPc, slot);
}

} // namespace charcoal::passes
