#include "textures/texel_cache.h"

#include "textures/grain_noise.h"

#include <algorithm>

namespace charcoal::textures {
namespace {

template <typename Entries, typename Match> auto find(Entries& entries, Match match) {
    auto it = std::find_if(entries.begin(), entries.end(), match);
    return it == entries.end() ? nullptr : &*it;
}

template <typename Entry> void keepRecent(std::deque<Entry>& entries, Entry entry, size_t keep) {
    entries.push_front(std::move(entry));
    if (entries.size() > keep) entries.pop_back();
}

bool complete(const Texels& texels, TextureNeeds needs) {
    return texels.paperNormals && (!needs.classicGrain || (texels.randomNoise && texels.contrastNoise)) &&
           (!needs.coherentGrain || texels.grainNoise);
}

template <typename Make> void generateIfMissing(std::shared_ptr<const TextureImage>& texture, Make make) {
    if (!texture) texture = std::make_shared<const TextureImage>(make());
}

} // namespace

Texels TexelCache::lookup(uint32_t seed, float alpha, TextureNeeds needs) const {
    Texels texels;
    if (const BySeed* hit = find(bySeed_, [&](const BySeed& e) { return e.seed == seed; })) {
        if (needs.classicGrain) texels.randomNoise = hit->randomNoise;
        if (needs.coherentGrain) texels.grainNoise = hit->grainNoise;
    }
    if (const ByPaper* hit =
            find(byPaper_, [&](const ByPaper& e) { return e.seed == seed && e.pattern == needs.paper; }))
        texels.paperNormals = hit->paperNormals;
    if (needs.classicGrain)
        if (const ByAlpha* hit =
                find(byAlpha_, [&](const ByAlpha& e) { return e.seed == seed && e.alpha == alpha; }))
            texels.contrastNoise = hit->contrastNoise;
    return texels;
}

bool TexelCache::has(uint32_t seed, float alpha, TextureNeeds needs) const {
    std::lock_guard lock(mutex_);
    return complete(lookup(seed, alpha, needs), needs);
}

Texels TexelCache::get(uint32_t seed, float alpha, TextureNeeds needs) {
    Texels texels;
    {
        std::lock_guard lock(mutex_);
        texels = lookup(seed, alpha, needs);
    }
    if (complete(texels, needs)) return texels;
    // Generated outside the lock, so a prepare() on a loading thread never stalls a record().
    const bool contrastMissing = needs.classicGrain && !texels.contrastNoise;
    const bool paperMissing = !texels.paperNormals;
    generateIfMissing(texels.paperNormals, [&] { return makePaperNormalMap(seed, kPaperSize, needs.paper); });
    if (needs.classicGrain) {
        generateIfMissing(texels.randomNoise, [&] { return makeRandomNoise(seed); });
        generateIfMissing(texels.contrastNoise, [&] { return makeContrastEnhancedNoise(seed, alpha); });
    }
    if (needs.coherentGrain) generateIfMissing(texels.grainNoise, [&] { return makeGrainNoise(seed); });

    std::lock_guard lock(mutex_);
    // Another thread may have added the seed meanwhile: fill in what its entry lacks (the same bytes).
    if (BySeed* hit = find(bySeed_, [&](const BySeed& e) { return e.seed == seed; })) {
        if (!hit->randomNoise) hit->randomNoise = texels.randomNoise;
        if (!hit->grainNoise) hit->grainNoise = texels.grainNoise;
    } else {
        keepRecent(bySeed_, BySeed{seed, texels.randomNoise, texels.grainNoise}, kKeep);
    }
    if (paperMissing &&
        !find(byPaper_, [&](const ByPaper& e) { return e.seed == seed && e.pattern == needs.paper; }))
        keepRecent(byPaper_, ByPaper{seed, needs.paper, texels.paperNormals}, kKeep);
    if (contrastMissing) keepRecent(byAlpha_, ByAlpha{seed, alpha, texels.contrastNoise}, kKeep);
    return texels;
}

} // namespace charcoal::textures
