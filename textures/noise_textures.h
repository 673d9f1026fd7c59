// textures/noise_textures.h — CPU generation of the three static textures of the charcoal pass.
//
// Following Nuebel's description of Majumder & Gopi (NPAR 2002):
//   (a) the random-noise texture: an independent random value in each channel of each texel, sampled with
//       the surface UV to get per-pixel random numbers (repeat addressing in u and v);
//   (b) the contrast-enhanced noise texture: black spots on white whose y coordinates went through the
//       contrast operator y = x^alpha, so one end is dense and dark and the other nearly white
//       (repeat addressing in u, clamp-to-edge in v — v is the enhanced intensity);
//   (c) the paper texture: a tileable normal map of paper grain for the screen-space bump (repeat in u, v).
// All of them are bit-identical for the same arguments on every platform: the generation uses integer
// arithmetic only. Each texture draws from its own random stream, so the same seed gives unrelated images.
#pragma once

#include "charcoal/params.h"

#include <cstdint>
#include <vector>

namespace charcoal::textures {

// One mip level: RGBA8, tightly packed rows, row 0 is the top (v = 0).
struct MipLevel {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// levels[0] is the full size, then each level halves down to 1x1 (a full mip chain).
struct TextureImage {
    std::vector<MipLevel> levels;
};

constexpr uint32_t kRandomNoiseSize = 256;
constexpr uint32_t kContrastNoiseSize = 256;
constexpr uint32_t kPaperSize = 512;

// Valid arguments of the generators; anything else throws std::invalid_argument naming the argument, its
// value and this range. Sizes must also be powers of two.
constexpr uint32_t kMinTextureSize = 4;
constexpr uint32_t kMaxTextureSize = 4096;
constexpr float kMinAlpha = 0.1f;
constexpr float kMaxAlpha = 8.0f;

// (a) Random RGBA noise: an independent uniform random byte in each of the 4 channels of each texel.
// Tileable trivially (no structure). size: power of two in [4, 4096].
TextureImage makeRandomNoise(uint32_t seed, uint32_t size = kRandomNoiseSize);

// (b) Contrast-enhanced grayscale noise (gray in RGB, A = 255): about size*size/2 soft black spots on white,
// each spot's normalized y coordinate (0 = top row) mapped by y = x^alpha. alpha > 1 crowds the spots at the
// top (dark top, white bottom); alpha < 1 crowds them at the bottom (white top). Tileable in u (spots wrap
// in x); not in v (spots are clipped at the top and bottom rows; sample with clamp-to-edge in v).
// alpha in [0.1, 8]; size: power of two in [4, 4096].
TextureImage makeContrastEnhancedNoise(uint32_t seed, float alpha, uint32_t size = kContrastNoiseSize);

// (c) Tileable paper: RGB = unit normal encoded as n * 0.5 + 0.5 (x right, y up, z out of the page),
// A = height in [0, 255]. The height is multi-octave tileable value noise plus short thin fibres; the normal
// comes from wrapped central differences, and is mostly flat (mean normal close to (0, 0, 1)) so a page lit
// from near the viewer is near-white with visible grain. size: power of two in [4, 4096]. A laid page
// (PaperPattern::Laid) adds the ribs of a laid mould across it, slightly wavy, every kLaidPeriod texels,
// and its chain lines down it every kChainPeriod texels (both whole divisors of the tile, so it tiles); a
// wove page is the same seed's texels without them, bit for bit as before the pattern existed.
inline constexpr uint32_t kLaidPeriod = 8;
inline constexpr uint32_t kChainPeriod = 128;
TextureImage makePaperNormalMap(uint32_t seed, uint32_t size = kPaperSize,
                                PaperPattern pattern = PaperPattern::Wove);

// The mean and standard deviation of the height (alpha, in [0, 1]) of a paper map's full-resolution level,
// and the standard deviation of its fine height: the height less its level 3 (its mean over 8x8 texels),
// the tooth without the page's slow undulation (shaders/paper_bake.frag).
struct HeightStatistics {
    float mean = 0.5f;
    float deviation = 0.1f;
    float fineDeviation = 0.05f;
};
HeightStatistics paperHeightStatistics(const TextureImage& paper);

// Fills levels[1..] from levels[0] by 2x2 box filtering with rounding ((a + b + c + d + 2) / 4), down to
// 1x1; a side that already reached 1 stays 1 and the filter becomes 2x1. Replaces any existing levels[1..].
// levels[0] must exist with power-of-two width and height and width * height * 4 bytes, else throws
// std::invalid_argument.
void buildMipChain(TextureImage& image);

} // namespace charcoal::textures
