// Texels staged ahead of the frame that draws them: Context::prepare() writes the textures a look needs
// into host-visible buffers of their own, on its thread, so the record() that switches to that look only
// records the copies out of them - no texel written or flushed, no statistic taken, on the render thread.
//
// A staged buffer may be read by the GPU until the frame that recorded its copy has finished. The Context
// cannot see the caller's fences, but it knows the rule the caller keeps (charcoal.h): a slot is recorded
// again only once the GPU has finished its previous recording. So a buffer copied from in slot s at that
// slot's n-th record() is done with once slot s has been recorded again, and only then is it destroyed to
// make room for a newer one.
#pragma once

#include "core/resources.h"
#include "textures/noise_textures.h"
#include "textures/texel_cache.h"

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

namespace charcoal::textures {

// The four textures, in TextureSet's order: random noise, contrast-enhanced noise, paper normals, grain noise.
inline constexpr size_t kTextureCount = 4;

// Writes `texture`'s mip chain into `mapped` at `offset` (advanced past it) and appends one copy region per
// level: what a staging buffer holds of a texture, for vkCmdCopyBufferToImage.
void writeChain(const TextureImage& texture, void* mapped, VkDeviceSize& offset,
                std::vector<VkBufferImageCopy>& regions);

struct StagedTexels {
    uint32_t seed = 0;
    float alpha = 0;     // the contrast-enhanced noise's, when it is staged
    TextureNeeds needs;  // which textures the buffer holds, and the paper's pattern
    core::Buffer buffer; // every staged texture's mip chain, written and flushed once by stage()
    // Per texture, its mip levels' copies out of `buffer`; empty when it is not staged.
    std::array<std::vector<VkBufferImageCopy>, kTextureCount> regions;
    HeightStatistics paperHeight; // of the paper normals' height, as TextureSet keeps it
    // Per slot, that slot's record count at its last copy out of the buffer (0, or past the end: never
    // copied there).
    std::vector<uint64_t> copiedAt;
};

class TexelStaging {
public:
    TexelStaging() = default;
    TexelStaging(const TexelStaging&) = delete;
    TexelStaging& operator=(const TexelStaging&) = delete;

    // Stages `texels` (the textures `needs` names for seed and alpha) unless they already are: creates the
    // buffer, writes and flushes it on the calling thread. Keeps the kKeep most recent, destroying older
    // ones only once no frame in flight may still copy out of them. Thread-safe (any thread, beside
    // record()). Throws core::VulkanError when the buffer cannot be made.
    void stage(const core::Device& device, uint32_t seed, float alpha, TextureNeeds needs,
               const Texels& texels);
    // Whether stage(seed, alpha, needs, ...) would create nothing.
    bool has(uint32_t seed, float alpha, TextureNeeds needs) const;

    // record()'s side, on its thread: a record() into `slot` begins (the slot's previous recording is done
    // with, by the caller's rule), and the staged texels for (seed, alpha, needs) that it will copy out of,
    // or null. The texels stay until that slot is recorded again.
    void beginRecord(uint32_t slot);
    const StagedTexels* copyFrom(uint32_t slot, uint32_t seed, float alpha, TextureNeeds needs);

    // Every staged buffer: when the GPU no longer uses anything the Context recorded.
    void destroy(const core::Device& device);

private:
    static constexpr size_t kKeep = 4; // as TexelCache: an engine switching between prepared looks keeps them
    mutable std::mutex mutex_;
    std::vector<uint64_t> recordsOfSlot_; // per slot, its record() count (grown as slots are seen)
    std::deque<std::unique_ptr<StagedTexels>> staged_; // newest first

    // The staged texels matching (seed, alpha, needs), or null; the caller holds mutex_.
    StagedTexels* find(uint32_t seed, float alpha, TextureNeeds needs) const;
    // Whether some frame in flight may still copy out of `staged`; the caller holds mutex_.
    bool inFlight(const StagedTexels& staged) const;
};

} // namespace charcoal::textures
