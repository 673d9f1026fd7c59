#include "passes/charcoal_descriptors.h"

namespace charcoal::passes {

bool usesDepth(const GBufferLayout& layout) {
    return layout.coverageSource != CoverageSource::Channel;
}

CharcoalDescriptors charcoalDescriptors(const GBufferInput& g, const ImageState& gbufferState,
                                        VkSampler pointSampler, const textures::TextureSet& textures,
                                        const PaperBake& paper, const ToneCurve& toneCurve,
                                        VkImageView abstractTone, VkImageView key) {
    constexpr VkImageLayout kRead = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    CharcoalDescriptors images{};
    // Unused G-buffer bindings repeat image 0: every binding must hold a valid view, and the shader only
    // reads the ones its specialization names.
    for (uint32_t i = 0; i < shader::kMaxGBufferImages; ++i)
        images[shader::kBindingGBuffer0 + i] = {pointSampler, g.images[i < g.imageCount ? i : 0].view,
                                                gbufferState.layout};
    images[shader::kBindingDepth] = usesDepth(g)
                                        ? VkDescriptorImageInfo{pointSampler, g.depth.view, kDepthReadLayout}
                                        : images[shader::kBindingGBuffer0];
    images[shader::kBindingRandomNoise] = {textures.repeatSampler, textures.randomNoise.view, kRead};
    images[shader::kBindingContrastNoise] = {textures.contrastSampler, textures.contrastNoise.view, kRead};
    // The baked paper is read as storage images (kCharcoalStorageImages).
    constexpr VkImageLayout kStorageRead = imageStates::fragmentShaderStorageRead.layout;
    images[shader::kBindingPaperShade] = {VK_NULL_HANDLE, paper.bake.views[0], kStorageRead};
    images[shader::kBindingPaperHeight] = {VK_NULL_HANDLE, paper.bake.views[1], kStorageRead};
    images[shader::kBindingGrainNoise] = {textures.grainSampler, textures.grainNoise.view, kRead};
    // The strip's texels are found by coordinate: the grain sampler filters, and clamps nothing it needs.
    images[shader::kBindingToneCurve] = {textures.curveSampler, toneCurve.bake.views[0], kRead};
    // Without abstraction the binding is not read; the paper normals, always made and sampled, stand in.
    images[shader::kBindingAbstractTone] = {pointSampler,
                                            abstractTone ? abstractTone : textures.paperNormals.view, kRead};
    images[shader::kBindingKey] = {pointSampler, key ? key : textures.paperNormals.view, kRead};
    return images;
}

} // namespace charcoal::passes
