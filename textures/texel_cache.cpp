#include "textures/texel_cache.h"

#include "textures/grain_noise.h"

#include <algorithm>

namespace charcoal::textures {
namespace {

template <typename Entry, typename Match> const Entry* find(const std::deque<Entry>& entries, Match match) {
    auto it = std::find_if(entries.begin(), entries.end(), match);
    return it == entries.end() ? nullptr : &*it;
}

template <typename Entry> void keepRecent(std::deque<Entry>& entries, Entry entry, size_t keep) {
    entries.push_front(std::move(entry));
    if (entries.size() > keep) entries.pop_back();
}

} // namespace

bool TexelCache::has(uint32_t seed, float alpha) const {
    std::lock_guard lock(mutex_);
    return find(bySeed_, [&](const BySeed& e) { return e.seed == seed; }) &&
           find(byAlpha_, [&](const ByAlpha& e) { return e.seed == seed && e.alpha == alpha; });
}

Texels TexelCache::get(uint32_t seed, float alpha) {
    Texels texels;
    {
        std::lock_guard lock(mutex_);
        if (const BySeed* hit = find(bySeed_, [&](const BySeed& e) { return e.seed == seed; }))
            texels.randomNoise = hit->randomNoise, texels.paperNormals = hit->paperNormals,
            texels.grainNoise = hit->grainNoise;
        if (const ByAlpha* hit =
                find(byAlpha_, [&](const ByAlpha& e) { return e.seed == seed && e.alpha == alpha; }))
            texels.contrastNoise = hit->contrastNoise;
    }
    // Generated outside the lock, so a prepare() on a loading thread never stalls a record().
    if (!texels.randomNoise) {
        texels.randomNoise = std::make_shared<const TextureImage>(makeRandomNoise(seed));
        texels.paperNormals = std::make_shared<const TextureImage>(makePaperNormalMap(seed));
        texels.grainNoise = std::make_shared<const TextureImage>(makeGrainNoise(seed));
        std::lock_guard lock(mutex_);
        keepRecent(bySeed_, BySeed{seed, texels.randomNoise, texels.paperNormals, texels.grainNoise}, kKeep);
    }
    if (!texels.contrastNoise) {
        texels.contrastNoise = std::make_shared<const TextureImage>(makeContrastEnhancedNoise(seed, alpha));
        std::lock_guard lock(mutex_);
        keepRecent(byAlpha_, ByAlpha{seed, alpha, texels.contrastNoise}, kKeep);
    }
    return texels;
}

} // namespace charcoal::textures
