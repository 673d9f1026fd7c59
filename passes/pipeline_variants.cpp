#include "passes/pipeline_variants.h"

#include "passes/gbuffer_reads.h"
#include "shaders/shared/charcoal_params.h"

#include <algorithm>
#include <array>

namespace charcoal::passes {
namespace {

static_assert(uint32_t(NormalEncoding::SignedXyz) == shader::kNormalSignedXyz &&
              uint32_t(NormalEncoding::UnormXyz) == shader::kNormalUnormXyz &&
              uint32_t(NormalEncoding::SignedOctahedral) == shader::kNormalSignedOctahedral &&
              uint32_t(NormalEncoding::UnormOctahedral) == shader::kNormalUnormOctahedral);
static_assert(uint32_t(GrainModel::Coherent) == shader::kGrainCoherent &&
              uint32_t(GrainModel::Classic) == shader::kGrainClassic);
static_assert(uint32_t(DebugView::None) == shader::kDebugNone &&
              uint32_t(DebugView::Anchor) == shader::kDebugAnchor &&
              uint32_t(DebugView::PaperHeight) == shader::kDebugPaperHeight &&
              uint32_t(DebugView::Lines) == shader::kDebugLines &&
              uint32_t(DebugView::Ground) == shader::kDebugGround);
static_assert(uint32_t(GrainAnchor::Uv) == shader::kAnchorUv &&
              uint32_t(GrainAnchor::Position) == shader::kAnchorPosition);
static_assert(uint32_t(CoverageSource::Channel) == shader::kCoverageChannel &&
              uint32_t(CoverageSource::Depth) == shader::kCoverageDepth &&
              uint32_t(CoverageSource::DepthReversed) == shader::kCoverageDepthReversed);

uint32_t channelRef(ChannelRef ref) {
    return ref.image * shader::kChannelsPerImage + ref.channel;
}

uint32_t optionalChannelRef(bool present, ChannelRef ref) {
    return present ? channelRef(ref) : shader::kNoChannel;
}

VkPipeline compile(const core::Device& device, const core::FullscreenPass& pass,
                   const PipelineVariants& variants, const PipelineKey& key) {
    const GBufferLayout& layout = key.layout;
    // One 32-bit value per constant, at its ID's position.
    std::array<uint32_t, shader::kSpecCount> values{};
    values[shader::kSpecNormalRef] = channelRef(layout.normal);
    values[shader::kSpecNormalEncoding] = uint32_t(layout.normalEncoding);
    values[shader::kSpecHasIntensity] = layout.hasIntensity ? 1u : 0u;
    values[shader::kSpecIntensityRef] = channelRef(layout.intensity);
    values[shader::kSpecUvRef] = channelRef(layout.uv);
    values[shader::kSpecCoverageSource] = uint32_t(layout.coverageSource);
    values[shader::kSpecCoverageRef] = channelRef(layout.coverage);
    values[shader::kSpecOutputEncoding] = variants.outputEncoding;
    values[shader::kSpecGrainModel] = uint32_t(key.grain);
    values[shader::kSpecAnchor] = uint32_t(layout.anchor);
    values[shader::kSpecPositionRef] = channelRef(layout.position);
    values[shader::kSpecDebugView] = uint32_t(key.debugView);
    values[shader::kSpecAbstraction] = key.abstraction ? 1u : 0u;
    values[shader::kSpecOutputLayer] = uint32_t(key.layer);
    values[shader::kSpecViewDepthRef] = optionalChannelRef(layout.hasViewDepth, layout.viewDepth);
    values[shader::kSpecObjectIdRef] = optionalChannelRef(layout.hasObjectId, layout.objectId);
    values[shader::kSpecGroundRef] = optionalChannelRef(layout.hasGround, layout.ground);
    std::array<VkSpecializationMapEntry, shader::kSpecCount> entries{};
    for (uint32_t id = 0; id < shader::kSpecCount; ++id)
        entries[id] = {id, id * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)};
    VkSpecializationInfo specialization{shader::kSpecCount, entries.data(), sizeof(values), values.data()};
    std::span<const uint32_t> spirv =
        variants.fragmentSpirv.empty() ? charcoalFragmentSpirv(key.gbufferStorage) : variants.fragmentSpirv;
    return core::createFullscreenPipeline(device, pass, spirv, variants.outputFormat, &specialization);
}

} // namespace

VkPipeline pipelineFor(const core::Device& device, const core::FullscreenPass& pass,
                       PipelineVariants& variants, const PipelineKey& key) {
    auto find = [&]() -> VkPipeline {
        for (const PipelineVariant& variant : variants.variants)
            if (variant.key == key) return variant.pipeline;
        return VK_NULL_HANDLE;
    };
    {
        std::lock_guard lock(*variants.guard);
        if (VkPipeline kept = find()) return kept;
    }
    VkPipeline pipeline = compile(device, pass, variants, key);
    std::lock_guard lock(*variants.guard);
    // Another thread may have compiled the same key meanwhile: keep one, so each key has one pipeline.
    VkPipeline kept = find();
    if (!kept) {
        try {
            variants.variants.push_back({key, pipeline});
            return pipeline;
        } catch (...) {
            device.vk.vkDestroyPipeline(device.device, pipeline, device.allocator);
            throw;
        }
    }
    device.vk.vkDestroyPipeline(device.device, pipeline, device.allocator);
    return kept;
}

bool hasPipeline(const PipelineVariants& variants, const PipelineKey& key) {
    std::lock_guard lock(*variants.guard);
    return std::any_of(variants.variants.begin(), variants.variants.end(),
                       [&](const PipelineVariant& variant) { return variant.key == key; });
}

std::vector<GBufferLayout> compiledLayouts(const PipelineVariants& variants) {
    std::lock_guard lock(*variants.guard);
    std::vector<GBufferLayout> layouts;
    for (const PipelineVariant& variant : variants.variants)
        if (std::find(layouts.begin(), layouts.end(), variant.key.layout) == layouts.end())
            layouts.push_back(variant.key.layout);
    return layouts;
}

void destroyPipelineVariants(const core::Device& device, PipelineVariants& variants) {
    for (PipelineVariant& variant : variants.variants)
        device.vk.vkDestroyPipeline(device.device, variant.pipeline, device.allocator);
    variants.variants.clear();
}

} // namespace charcoal::passes
