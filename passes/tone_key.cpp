#include "passes/tone_key.h"

#include "passes/charcoal_descriptors.h"

#include "shaders/shared/key_params.h"
#include "shaders/tone_key.frag.h"

namespace charcoal::passes {
namespace {

constexpr VkFormat kKeyFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkExtent2D kKeyExtent{4, 1}; // a texel for each of tone_key.frag's answers
// tone_key.frag keeps a stop's bins in one vec4.
static_assert(shader::kKeyBinsPerStop == 4 && shader::kKeyBins % shader::kKeyBinsPerStop == 0);

// The key reads only the G-buffer: one pipeline per layout, whatever the frame's look.
PipelineKey keyPipelineKey(const GBufferLayout& layout) {
    return {layout, GrainModel::Coherent, DebugView::None, false};
}

} // namespace

bool keysFromFrame(const Params& params) {
    return params.grain == GrainModel::Coherent && params.key == KeyMode::Auto;
}

ToneKey createToneKey(const core::Device& device, uint32_t framesInFlight, bool pushDescriptors) {
    ToneKey key;
    try {
        key.bake = core::createBakedImage(device, kKeyExtent, {&kKeyFormat, 1}, {},
                                          charcoalPassDesc(framesInFlight, pushDescriptors));
        key.pipelines.fragmentSpirv = tone_key_frag_spirv;
        key.pipelines.outputFormat = kKeyFormat;
    } catch (...) {
        destroyToneKey(device, key);
        throw;
    }
    return key;
}

void destroyToneKey(const core::Device& device, ToneKey& key) {
    destroyPipelineVariants(device, key.pipelines);
    core::destroyBakedImage(device, key.bake);
}

void prepareToneKey(const core::Device& device, ToneKey& key, const GBufferLayout& layout) {
    pipelineFor(device, key.bake.pass, key.pipelines, keyPipelineKey(layout));
}

bool isToneKeyPrepared(const ToneKey& key, const GBufferLayout& layout) {
    return hasPipeline(key.pipelines, keyPipelineKey(layout));
}

void recordToneKey(const core::Device& device, ToneKey& key, VkCommandBuffer cmd, uint32_t slot,
                   const GBufferLayout& layout, std::span<const VkDescriptorImageInfo> gbuffer,
                   const VkDescriptorBufferInfo& drawing, const shader::CharcoalPushConstants& pc) {
    VkPipeline pipeline = pipelineFor(device, key.bake.pass, key.pipelines, keyPipelineKey(layout));
    core::recordBake(device, key.bake, cmd, kKeyExtent, gbuffer, &pc, slot, pipeline, {&drawing, 1});
}

} // namespace charcoal::passes
