// textures/grain_noise.h — the noise the coherent grain is cut from (docs/grain.md).
//
// Two independent Gaussian random fields, in R and G: band-limited white noise (a Gaussian blur of about
// 1.4 texels), so that bilinear filtering at one texel per pixel or coarser neither aliases nor changes the
// distribution; each value is N(0, 1) stored as 128 + 32 * value (a quarter-sigma per 8 steps, +-4 sigma).
// The coherent grain samples it at two octaves picked by the screen footprint and thresholds it by tone.
// Integer arithmetic only (an Irwin-Hall sum of uniforms for the Gaussian, a binomial blur, an exact
// variance normalisation), so the bytes are the same on every platform. Tileable; one mip level.
#pragma once

#include "shaders/shared/charcoal_params.h"
#include "textures/noise_textures.h"

namespace charcoal::textures {

// The shader's constants (shaders/shared/charcoal_params.h): the one definition of the size and encoding.
constexpr uint32_t kGrainNoiseSize = shader::kGrainNoiseSize;
// Encoding of the fields: value = (byte - kGrainNoiseZero) / kGrainNoiseStepsPerSigma.
constexpr int kGrainNoiseZero = int(shader::kGrainNoiseZero);
constexpr int kGrainNoiseStepsPerSigma = int(shader::kGrainNoiseStepsPerSigma);
static_assert((kGrainNoiseSize & (kGrainNoiseSize - 1)) == 0, "the shader wraps the field with a mask");

// R, G: the two fields; B, A: 0. size: power of two in [4, 4096].
TextureImage makeGrainNoise(uint32_t seed, uint32_t size = kGrainNoiseSize);

} // namespace charcoal::textures
