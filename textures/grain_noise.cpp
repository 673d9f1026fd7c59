#include "textures/grain_noise.h"

#include "textures/random.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>
#include <vector>

namespace charcoal::textures {
namespace {

constexpr uint64_t kGrainStream = 0x475241494E4E5A31ull; // "GRAINNZ1"

// Binomial 1-4-6-4-1 twice: the 9-tap kernel of a Gaussian with sigma sqrt(2), weights out of 256.
constexpr int kTaps = 9;
constexpr int64_t kKernel[kTaps] = {1, 8, 28, 56, 70, 56, 28, 8, 1};
constexpr int kKernelShift = 8;
// The sum of the squared weights, out of 256^2: the 1D blur scales the variance by 12870 / 65536, the 2D
// one by its square, so the standard deviation by exactly 12870 / 65536 — undone below.
constexpr int64_t kKernelSquares = 12870;

// One pass of the kernel along rows (step 1) or columns (step size), wrapping: the field tiles.
std::vector<int64_t> blur(const std::vector<int64_t>& in, uint32_t size, bool alongRows) {
    std::vector<int64_t> out(in.size());
    const uint32_t mask = size - 1;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            int64_t sum = 0;
            for (int t = 0; t < kTaps; ++t) {
                const uint32_t sx = alongRows ? (x + uint32_t(t) - kTaps / 2) & mask : x;
                const uint32_t sy = alongRows ? y : (y + uint32_t(t) - kTaps / 2) & mask;
                sum += kKernel[t] * in[size_t(sy) * size + sx];
            }
            // Rounded division by 256, symmetric around zero so the mean stays 0.
            out[size_t(y) * size + x] =
                sum >= 0 ? (sum + 128) >> kKernelShift : -((-sum + 128) >> kKernelShift);
        }
    return out;
}

// One Gaussian random field in Q16 (65536 = one standard deviation), white then blurred and renormalised.
std::vector<int64_t> gaussianField(Pcg32& rng, uint32_t size) {
    std::vector<int64_t> field(size_t(size) * size);
    for (int64_t& value : field) {
        // Irwin-Hall: 12 uniform 16-bit values sum to mean 12 * 32767.5, variance 12 * (65536^2 - 1) / 12.
        int64_t sum = 0;
        for (int i = 0; i < 6; ++i) {
            const uint32_t r = rng.nextU32();
            sum += int64_t(r & 0xFFFF) + int64_t(r >> 16);
        }
        value = sum - 393210; // 12 * 32767.5, to the nearest integer
    }
    field = blur(blur(field, size, true), size, false);
    for (int64_t& value : field) // back to unit variance: times 65536 / 12870, rounded
        value = value >= 0 ? (value * 65536 + kKernelSquares / 2) / kKernelSquares
                           : -((-value * 65536 + kKernelSquares / 2) / kKernelSquares);
    return field;
}

uint8_t encode(int64_t q16) {
    // 128 + 32 * value, rounded, clamped to the byte (+-4 sigma)
    const int64_t steps = q16 >= 0 ? (q16 * kGrainNoiseStepsPerSigma + 32768) >> 16
                                   : -((-q16 * kGrainNoiseStepsPerSigma + 32768) >> 16);
    return uint8_t(std::clamp<int64_t>(kGrainNoiseZero + steps, 0, 255));
}

} // namespace

TextureImage makeGrainNoise(uint32_t seed, uint32_t size) {
    if (size < kMinTextureSize || size > kMaxTextureSize || !std::has_single_bit(size))
        throw std::invalid_argument("makeGrainNoise: size = " + std::to_string(size) +
                                    " is out of range: must be a power of two in [" +
                                    std::to_string(kMinTextureSize) + ", " + std::to_string(kMaxTextureSize) +
                                    "]");
    Pcg32 rng(seed, kGrainStream);
    const std::vector<int64_t> r = gaussianField(rng, size);
    const std::vector<int64_t> g = gaussianField(rng, size);
    TextureImage image;
    image.levels.resize(1);
    MipLevel& level = image.levels[0];
    level.width = level.height = size;
    level.rgba.assign(size_t(size) * size * 4, 0);
    for (size_t i = 0; i < r.size(); ++i) {
        level.rgba[i * 4 + 0] = encode(r[i]);
        level.rgba[i * 4 + 1] = encode(g[i]);
    }
    return image;
}

} // namespace charcoal::textures
