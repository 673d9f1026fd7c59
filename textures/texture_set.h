// The pass's four generated textures on the GPU, kept current for the seed, alpha and paper pattern each
// frame asks for.
//
// Generation happens on the CPU (bit-exact on every machine, textures/texel_cache.h); record() copies the
// texels into the frame slot's staging buffer and records the upload into the caller's command buffer, so
// nothing is submitted behind the caller's back.
#pragma once

#include "core/resources.h"
#include "textures/staged_texels.h"
#include "textures/texel_cache.h"

#include <optional>
#include <vector>

namespace charcoal::textures {

struct TextureSet {
    core::Image randomNoise;   // RGBA8 UNORM, repeat
    core::Image contrastNoise; // RGBA8 UNORM (gray), repeat in u, white border past the ends of v
    core::Image paperNormals;  // RGBA8 UNORM (normal * 0.5 + 0.5, height), repeat
    core::Image grainNoise;    // RGBA8 UNORM, two Gaussian fields (textures/grain_noise.h), one level, repeat
    VkSampler repeatSampler = VK_NULL_HANDLE;
    VkSampler contrastSampler = VK_NULL_HANDLE;
    VkSampler grainSampler = VK_NULL_HANDLE; // bilinear, repeat, level 0
    VkSampler curveSampler = VK_NULL_HANDLE; // bilinear, clamp to edge, level 0: lookup tables
    std::vector<core::Buffer> staging;      // one per frame in flight, each large enough for all the textures
    textures::HeightStatistics paperHeight; // of paperNormals' alpha, as uploaded
    // What an image holds now: the seed (alpha, pattern) of its texels; empty before its first upload (a grain's
    // textures wait for a frame that draws that grain).
    struct Contents {
        std::optional<uint32_t> seed;
        std::optional<float> alpha;          // the contrast-enhanced noise's only
        std::optional<PaperPattern> pattern; // the paper's only
    };
    Contents randomHeld, contrastHeld, paperHeld, grainHeld;
    // Whether the images have left the undefined layout: the descriptors name all four whatever the grain,
    // so the first update clears the ones it does not fill.
    bool initialised = false;
};

TextureSet createTextureSet(const core::Device& device, uint32_t framesInFlight);
void destroyTextureSet(const core::Device& device, TextureSet& set);

// Forgets what the images hold, so the next update uploads (and leaves the undefined layout) as the first
// did: for recordings that were never submitted (Context::discardRecorded).
void forgetContents(TextureSet& set);

// Records the upload of whichever textures `needs` names that are stale for (seed, alpha, needs.paper):
// the copy out of the buffer `staging` holds for them when prepare() staged them, else through the
// staging buffer of `slot`, their texels from `cache` (which generates them when not prepared); records
// nothing when all are current. Every call counts as a record() into `slot` for `staging`. The images end
// in the fragment-sampled state; one not needed yet is cleared on the first call, so every descriptor names
// a defined image.
void updateTextures(const core::Device& device, TextureSet& set, VkCommandBuffer cmd, uint32_t slot,
                    TexelCache& cache, TexelStaging& staging, uint32_t seed, float alpha,
                    TextureNeeds needs = {});

} // namespace charcoal::textures
