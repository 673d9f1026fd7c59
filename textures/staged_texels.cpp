#include "textures/staged_texels.h"

#include <algorithm>
#include <cstring>

namespace charcoal::textures {

void writeChain(const TextureImage& texture, void* mapped, VkDeviceSize& offset,
                std::vector<VkBufferImageCopy>& regions) {
    for (uint32_t level = 0; level < texture.levels.size(); ++level) {
        const MipLevel& mip = texture.levels[level];
        std::memcpy(static_cast<uint8_t*>(mapped) + offset, mip.rgba.data(), mip.rgba.size());
        VkBufferImageCopy region{};
        region.bufferOffset = offset;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        region.imageExtent = {mip.width, mip.height, 1};
        regions.push_back(region);
        offset += mip.rgba.size();
    }
}

namespace {

bool matches(const StagedTexels& s, uint32_t seed, float alpha, TextureNeeds needs) {
    return s.seed == seed && s.needs.paper == needs.paper &&
           (!needs.coherentGrain || s.needs.coherentGrain) &&
           (!needs.classicGrain || (s.needs.classicGrain && s.alpha == alpha));
}

} // namespace

StagedTexels* TexelStaging::find(uint32_t seed, float alpha, TextureNeeds needs) const {
    auto it = std::find_if(staged_.begin(), staged_.end(), [&](const std::unique_ptr<StagedTexels>& s) {
        return matches(*s, seed, alpha, needs);
    });
    return it == staged_.end() ? nullptr : it->get();
}

bool TexelStaging::inFlight(const StagedTexels& staged) const {
    for (size_t slot = 0; slot < staged.copiedAt.size(); ++slot)
        if (staged.copiedAt[slot] != 0 && recordsOfSlot_[slot] <= staged.copiedAt[slot]) return true;
    return false;
}

bool TexelStaging::has(uint32_t seed, float alpha, TextureNeeds needs) const {
    std::lock_guard lock(mutex_);
    return find(seed, alpha, needs) != nullptr;
}

void TexelStaging::stage(const core::Device& device, uint32_t seed, float alpha, TextureNeeds needs,
                         const Texels& texels) {
    if (has(seed, alpha, needs)) return;
    // Made and written outside the lock, so a record() on the render thread never waits for it.
    auto staged = std::make_unique<StagedTexels>();
    staged->seed = seed;
    staged->alpha = alpha;
    staged->needs = needs;
    const std::array<const TextureImage*, kTextureCount> source{
        needs.classicGrain ? texels.randomNoise.get() : nullptr,
        needs.classicGrain ? texels.contrastNoise.get() : nullptr, texels.paperNormals.get(),
        needs.coherentGrain ? texels.grainNoise.get() : nullptr};
    staged->paperHeight = paperHeightStatistics(*texels.paperNormals);
    VkDeviceSize bytes = 0;
    for (const TextureImage* texture : source)
        if (texture)
            for (const MipLevel& mip : texture->levels)
                bytes += mip.rgba.size();
    staged->buffer =
        core::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryUse::Upload);
    VkDeviceSize offset = 0;
    for (size_t i = 0; i < kTextureCount; ++i)
        if (source[i]) writeChain(*source[i], staged->buffer.mapped, offset, staged->regions[i]);
    core::flushBuffer(device, staged->buffer);

    std::vector<std::unique_ptr<StagedTexels>> evicted;
    {
        std::lock_guard lock(mutex_);
        if (find(seed, alpha, needs)) { // another thread staged the same meanwhile
            evicted.push_back(std::move(staged));
        } else {
            staged_.push_front(std::move(staged));
            // The oldest beyond kKeep go, unless a frame in flight may still copy out of them (they go with
            // a later stage(), or with the Context).
            for (size_t i = staged_.size(); i-- > kKeep;)
                if (!inFlight(*staged_[i])) {
                    evicted.push_back(std::move(staged_[i]));
                    staged_.erase(staged_.begin() + ptrdiff_t(i));
                }
        }
    }
    for (std::unique_ptr<StagedTexels>& s : evicted)
        core::destroyBuffer(device, s->buffer);
}

void TexelStaging::beginRecord(uint32_t slot) {
    std::lock_guard lock(mutex_);
    if (slot >= recordsOfSlot_.size()) recordsOfSlot_.resize(slot + 1, 0);
    ++recordsOfSlot_[slot];
}

const StagedTexels* TexelStaging::copyFrom(uint32_t slot, uint32_t seed, float alpha, TextureNeeds needs) {
    std::lock_guard lock(mutex_);
    StagedTexels* staged = find(seed, alpha, needs);
    if (!staged) return nullptr;
    if (slot >= staged->copiedAt.size()) staged->copiedAt.resize(slot + 1, 0);
    staged->copiedAt[slot] = recordsOfSlot_[slot]; // beginRecord(slot) came first: at least 1
    return staged;
}

void TexelStaging::destroy(const core::Device& device) {
    std::lock_guard lock(mutex_);
    for (std::unique_ptr<StagedTexels>& s : staged_)
        core::destroyBuffer(device, s->buffer);
    staged_.clear();
}

} // namespace charcoal::textures
