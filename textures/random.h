// textures/random.h — a tiny deterministic random number generator for the generated textures.
//
// The textures must be bit-identical for a given seed on every platform and compiler, so this uses only
// integer arithmetic (std::*_distribution and std::default_random_engine differ between standard libraries).
#pragma once

#include <cstdint>

namespace charcoal::textures {

// splitmix64 finalizer: scrambles a 64-bit value so that nearby seeds (1, 2, 3...) give unrelated states.
constexpr uint64_t splitMix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// PCG32 (XSH-RR, O'Neill 2014): small state, good statistical quality, fully specified integer algorithm.
class Pcg32 {
public:
    // The seed is scrambled before use and the stream selects one of 2^63 independent sequences, so
    // callers can give each texture its own stream from the same user seed.
    explicit constexpr Pcg32(uint64_t seed, uint64_t stream = 0)
        : state_(0), inc_((splitMix64(stream) << 1) | 1u) {
        nextU32();
        state_ += splitMix64(seed ^ 0xC2B2AE3D27D4EB4Full);
        nextU32();
    }

    // Uniform over all 2^32 values.
    constexpr uint32_t nextU32() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        const auto xorShifted = static_cast<uint32_t>(((old >> 18) ^ old) >> 27);
        const auto rot = static_cast<uint32_t>(old >> 59);
        return (xorShifted >> rot) | (xorShifted << ((32u - rot) & 31u));
    }

    // Uniform in [0, 1) on a 2^-24 grid: a 24-bit integer converts to float exactly and the scale is a
    // power of two, so the result is identical everywhere.
    constexpr float nextFloat() { return static_cast<float>(nextU32() >> 8) * (1.0f / 16777216.0f); }

    // Uniform integer in [0, n) by multiply-shift (Lemire): no division, bias below n / 2^32, which is
    // irrelevant for texture generation.
    constexpr uint32_t nextBelow(uint32_t n) {
        return static_cast<uint32_t>((static_cast<uint64_t>(nextU32()) * n) >> 32);
    }

    // Uniform integer in [lo, hi], inclusive; requires lo <= hi and a span below 2^32 - 1.
    constexpr int32_t nextRange(int32_t lo, int32_t hi) {
        return lo + static_cast<int32_t>(nextBelow(static_cast<uint32_t>(hi - lo) + 1u));
    }

private:
    uint64_t state_;
    uint64_t inc_;
};

} // namespace charcoal::textures
