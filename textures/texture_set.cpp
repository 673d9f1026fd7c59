#include "textures/texture_set.h"

#include "core/barriers.h"
#include "core/samplers.h"
#include "core/vk_check.h"
#include "textures/grain_noise.h"
#include "textures/noise_textures.h"
#include "textures/staged_texels.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <span>

namespace charcoal::textures {

namespace {

constexpr VkFormat kTextureFormat = VK_FORMAT_R8G8B8A8_UNORM;

uint32_t mipCount(uint32_t size) {
    uint32_t levels = 1;
    while (size > 1)
        size >>= 1, ++levels;
    return levels;
}

VkDeviceSize chainBytes(uint32_t size) {
    VkDeviceSize bytes = 0;
    for (uint32_t s = size; s >= 1; s >>= 1)
        bytes += VkDeviceSize(s) * s * 4;
    return bytes;
}

core::Image createTexture(const core::Device& device, uint32_t size, bool mipmapped = true) {
    core::ImageDesc desc;
    desc.extent = {size, size};
    desc.format = kTextureFormat;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.mipLevels = mipmapped ? mipCount(size) : 1;
    return core::createImage(device, desc);
}

} // namespace

TextureSet createTextureSet(const core::Device& device, uint32_t framesInFlight) {
    TextureSet set;
    try {
        set.randomNoise = createTexture(device, textures::kRandomNoiseSize);
        set.contrastNoise = createTexture(device, textures::kContrastNoiseSize);
        set.paperNormals = createTexture(device, textures::kPaperSize);
        set.grainNoise = createTexture(device, textures::kGrainNoiseSize, false);
        set.repeatSampler = core::createSampler(device, {});
        // The coherent grain picks its octave so the noise is never minified: bilinear, no mips.
        core::SamplerDesc grain;
        grain.maxLod = 0.0f;
        set.grainSampler = core::createSampler(device, grain);
        core::SamplerDesc curve = grain;
        curve.addressU = curve.addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        set.curveSampler = core::createSampler(device, curve);
        // v is the enhanced intensity plus a small offset, so fully lit pixels look past the end of the
        // texture: there the page is blank (a white border), rather than the last row of spots repeated
        // (clamp) or the dense other end (wrap). Bright areas stay clean, as the article's figures show.
        core::SamplerDesc contrast;
        contrast.addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
        set.contrastSampler = core::createSampler(device, contrast);
        VkDeviceSize bytes = chainBytes(textures::kRandomNoiseSize) +
                             chainBytes(textures::kContrastNoiseSize) + chainBytes(textures::kPaperSize) +
                             VkDeviceSize(textures::kGrainNoiseSize) * textures::kGrainNoiseSize * 4;
        for (uint32_t i = 0; i < framesInFlight; ++i)
            set.staging.push_back(
                core::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryUse::Upload));
    } catch (...) {
        destroyTextureSet(device, set);
        throw;
    }
    return set;
}

void destroyTextureSet(const core::Device& device, TextureSet& set) {
    for (core::Buffer& buffer : set.staging)
        core::destroyBuffer(device, buffer);
    core::destroyImage(device, set.randomNoise);
    core::destroyImage(device, set.contrastNoise);
    core::destroyImage(device, set.paperNormals);
    core::destroyImage(device, set.grainNoise);
    if (set.grainSampler) device.vk.vkDestroySampler(device.device, set.grainSampler, device.allocator);
    if (set.curveSampler) device.vk.vkDestroySampler(device.device, set.curveSampler, device.allocator);
    if (set.repeatSampler) device.vk.vkDestroySampler(device.device, set.repeatSampler, device.allocator);
    if (set.contrastSampler) device.vk.vkDestroySampler(device.device, set.contrastSampler, device.allocator);
    set = {};
}

void forgetContents(TextureSet& set) {
    set.randomHeld = set.contrastHeld = set.paperHeld = set.grainHeld = {};
    set.initialised = false;
}

void updateTextures(const core::Device& device, TextureSet& set, VkCommandBuffer cmd, uint32_t slot,
                    TexelCache& cache, TexelStaging& staging, uint32_t seed, float alpha,
                    TextureNeeds needs) {
    staging.beginRecord(slot);
    struct Texture {
        const core::Image& image;
        TextureSet::Contents& held;
        bool needed;
        bool byAlpha;
        bool byPattern;
    };
    const std::array<Texture, 4> all{{
        {set.randomNoise, set.randomHeld, needs.classicGrain, false, false},
        {set.contrastNoise, set.contrastHeld, needs.classicGrain, true, false},
        {set.paperNormals, set.paperHeld, true, false, true},
        {set.grainNoise, set.grainHeld, needs.coherentGrain, false, false},
    }};
    auto stale = [&](const Texture& t) {
        return t.needed && (t.held.seed != seed || (t.byAlpha && t.held.alpha != alpha) ||
                            (t.byPattern && t.held.pattern != needs.paper));
    };
    if (set.initialised && std::none_of(all.begin(), all.end(), stale)) return;

    // Earlier frames may still be sampling these images: the barrier orders their reads before our writes.
    // The first update also moves the images it does not fill out of the undefined layout, straight to the
    // sampled one: the descriptors name all four, and the pipeline's grain never reads the other's.
    std::vector<VkImageMemoryBarrier2> toCopy, toSampled, unfilled;
    std::vector<size_t> uploads;
    const ImageState previous =
        set.initialised ? imageStates::fragmentShaderSampled : core::kRewrittenAfterSampling;
    for (size_t i = 0; i < all.size(); ++i) {
        const VkImage image = all[i].image.image;
        if (stale(all[i])) {
            uploads.push_back(i);
            toCopy.push_back(core::imageBarrier(image, previous, imageStates::copyDestination));
            toSampled.push_back(
                core::imageBarrier(image, imageStates::copyDestination, imageStates::fragmentShaderSampled));
        } else if (!set.initialised) {
            unfilled.push_back(
                core::imageBarrier(image, core::kRewrittenAfterSampling, imageStates::fragmentShaderSampled));
        }
    }
    core::pipelineBarrier(device, cmd, toCopy);
    // Each texture from the texels prepare() staged (Context::prepare: the copy alone), or else written
    // into the slot's staging buffer here.
    const StagedTexels* staged = uploads.empty() ? nullptr : staging.copyFrom(slot, seed, alpha, needs);
    const bool paperStale = stale(all[2]);
    Texels texels;
    const core::Buffer& slotStaging = set.staging[slot];
    VkDeviceSize offset = 0;
    bool wroteSlotStaging = false;
    for (size_t i : uploads) {
        const std::vector<VkBufferImageCopy>* regions = staged ? &staged->regions[i] : nullptr;
        VkBuffer from = staged ? staged->buffer.buffer : VK_NULL_HANDLE;
        std::vector<VkBufferImageCopy> written;
        if (!regions || regions->empty()) {
            if (!texels.paperNormals) texels = cache.get(seed, alpha, needs);
            const std::array<const TextureImage*, kTextureCount> source{
                texels.randomNoise.get(), texels.contrastNoise.get(), texels.paperNormals.get(),
                texels.grainNoise.get()};
            writeChain(*source[i], slotStaging.mapped, offset, written);
            regions = &written, from = slotStaging.buffer, wroteSlotStaging = true;
        }
        device.vk.vkCmdCopyBufferToImage(cmd, from, all[i].image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                         uint32_t(regions->size()), regions->data());
    }
    if (wroteSlotStaging) core::flushBuffer(device, slotStaging);
    toSampled.insert(toSampled.end(), unfilled.begin(), unfilled.end());
    core::pipelineBarrier(device, cmd, toSampled);
    if (paperStale)
        set.paperHeight = staged && !staged->regions[2].empty() ? staged->paperHeight
                                                                : paperHeightStatistics(*texels.paperNormals);
    for (size_t i : uploads) {
        all[i].held.seed = seed;
        if (all[i].byAlpha) all[i].held.alpha = alpha;
        if (all[i].byPattern) all[i].held.pattern = needs.paper;
    }
    set.initialised = true;
}

} // namespace charcoal::textures
