// The generated textures' texels on the CPU, by what they depend on: the random noise and the grain noise by
// the seed, the paper by seed and pattern, the contrast-enhanced noise by seed and alpha. Generation takes ~20 ms of CPU;
// Context::prepare() fills this cache from any thread so that record() only copies texels into its staging
// buffer.
#pragma once

#include "textures/noise_textures.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>

namespace charcoal::textures {

struct Texels {
    // Null when not asked for (TextureNeeds).
    std::shared_ptr<const TextureImage> randomNoise, paperNormals, grainNoise, contrastNoise;
};

// Which textures a frame samples. A frame draws with one grain model, and generating the other's textures
// is a third of the CPU time of a cold start (docs/performance.md): the classic grain reads the random and
// the contrast-enhanced noise, the coherent grain the Gaussian field; the paper (its bake) reads the paper
// normals whatever the grain.
struct TextureNeeds {
    bool classicGrain = true;
    bool coherentGrain = true;
    PaperPattern paper = PaperPattern::Wove; // which page the paper normals are (Params::paperPattern)
};

class TexelCache {
public:
    // The texels `needs` names for (seed, alpha), generated on the calling thread when not cached.
    // Thread-safe: two threads asking for the same missing key may both generate it (the same bytes);
    // nothing blocks for longer than a lookup.
    Texels get(uint32_t seed, float alpha, TextureNeeds needs = {});
    // Whether get(seed, alpha, needs) would generate nothing.
    bool has(uint32_t seed, float alpha, TextureNeeds needs = {}) const;

private:
    struct BySeed { // a grain's textures stay null until a get() needs them
        uint32_t seed;
        std::shared_ptr<const TextureImage> randomNoise, grainNoise;
    };
    struct ByPaper {
        uint32_t seed;
        PaperPattern pattern;
        std::shared_ptr<const TextureImage> paperNormals;
    };
    struct ByAlpha {
        uint32_t seed;
        float alpha;
        std::shared_ptr<const TextureImage> contrastNoise;
    };
    // The few most recent keys: an engine alternating between two looks keeps both, memory stays bounded.
    static constexpr size_t kKeep = 4;
    mutable std::mutex mutex_;
    std::deque<BySeed> bySeed_;
    std::deque<ByPaper> byPaper_;
    std::deque<ByAlpha> byAlpha_;

    // What the cache holds of `needs` for (seed, alpha); the caller holds mutex_.
    Texels lookup(uint32_t seed, float alpha, TextureNeeds needs) const;
};

} // namespace charcoal::textures
