// textures/grain_noise.h — the noise the coherent grain is cut from (docs/grain.md).
//
// Two independent Gaussian random fields, in R and G: band-limited white noise (a Gaussian blur of about
// 1.4 texels), so that bilinear filtering at one texel per pixel or coarser neither aliases nor changes the
// distribution; each value is N(0, 1) stored as 128 + 32 * value (a quarter-sigma per 8 steps, +-4 sigma).
// The coherent grain samples it at two octaves picked by the screen footprint and thresholds it by tone.
// Integer arithmetic only (an Irwin-Hall sum of uniforms for the Gaussian, a binomial blur, an exact
// variance normalisation), so the bytes are the same on every platform. Tileable; one mip level.
#pragma once

#include "textures/noise_textures.h"

namespace charcoal::textures {

constexpr uint32_t kGrainNoiseSize = 256;
// Encoding of the fields: value = (byte - kGrainNoiseZero) / kGrainNoiseStepsPerSigma.
constexpr int kGrainNoiseZero = 128;
constexpr int kGrainNoiseStepsPerSigma = 32;

// R, G: the two fields; B, A: 0. size: power of two in [4, 4096].
TextureImage makeGrainNoise(uint32_t seed, uint32_t size = kGrainNoiseSize);

} // namespace charcoal::textures
