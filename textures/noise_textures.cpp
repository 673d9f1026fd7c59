// textures/noise_textures.cpp — generation of the random, contrast-enhanced and paper textures.
//
// Everything below is integer or fixed-point arithmetic (fastIsqrt corrects a hardware estimate to the exact
// integer root). Floating-point code is reproducible in principle, but compilers may contract a * b + c into
// an FMA on some targets (GCC does by default on AArch64) and libm's pow/exp/sqrt are not correctly rounded
// everywhere; integers give the same bytes on any platform.
#include "textures/noise_textures.h"

#include "textures/random.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace charcoal::textures {
namespace {

// Per-texture stream constants: mixed into the user seed so that the three textures of one seed are
// unrelated sequences, not the same numbers reinterpreted.
constexpr uint64_t kRandomNoiseStream = 0x52414E444F4D4E5Aull;   // "RANDOMNZ"
constexpr uint64_t kContrastNoiseStream = 0x434F4E5452415354ull; // "CONTRAST"
constexpr uint64_t kPaperStream = 0x5041504552475231ull;         // "PAPERGR1"
constexpr uint64_t kLaidStream = 0x4C4149444D4F4C44ull;          // "LAIDMOLD"

// Fixed-point conventions: Q16 = 1/65536 units for weights and tones, 1/256 texel for sub-texel positions.
constexpr int64_t kOne16 = 65536;
constexpr int32_t kSubTexel = 256;

// Throws unless size is a power of two in [kMinTextureSize, kMaxTextureSize]; names the caller so the
// message says which texture was misconfigured.
void requireSize(const char* function, uint32_t size) {
    if (size < kMinTextureSize || size > kMaxTextureSize || !std::has_single_bit(size)) {
        std::ostringstream message;
        message << function << ": size = " << size << " is out of range: must be a power of two in ["
                << kMinTextureSize << ", " << kMaxTextureSize << "]";
        throw std::invalid_argument(message.str());
    }
}

// A texture of the given size whose level 0 is filled by the caller and whose mips are built afterwards.
TextureImage makeLevel0(uint32_t size) {
    TextureImage image;
    image.levels.resize(1);
    image.levels[0].width = size;
    image.levels[0].height = size;
    image.levels[0].rgba.assign(static_cast<size_t>(size) * size * 4, 0);
    return image;
}

// Integer square root, floor(sqrt(x)), by the classic bit-by-bit method; constexpr so it can build tables.
constexpr uint64_t isqrt(uint64_t x) {
    uint64_t result = 0;
    uint64_t bit = uint64_t{1} << 62;
    while (bit > x)
        bit >>= 2;
    while (bit != 0) {
        if (x >= result + bit) {
            x -= result + bit;
            result = (result >> 1) + bit;
        } else {
            result >>= 1;
        }
        bit >>= 2;
    }
    return result;
}

// The same floor(sqrt(x)) for the per-texel work, from the hardware square root: a double holds x to within
// a few units for x < 2^62 and IEEE sqrt is correctly rounded, so the estimate is off by at most one and
// the two corrections make it exact. The result is the integer square root whatever the platform's sqrt
// does in its last bit, hence still bit-identical everywhere, and ~10x faster than the bit loop.
uint64_t fastIsqrt(uint64_t x) {
    uint64_t r = static_cast<uint64_t>(std::sqrt(static_cast<double>(x)));
    while (r > 0 && r * r > x)
        --r;
    while ((r + 1) * (r + 1) <= x)
        ++r;
    return r;
}

// Fractional bits of the fixed-point logarithms used by fixedPow.
constexpr int kLogBits = 20;

// kExp2Table[j] = 2^(-2^-j) in Q32 for j in [1, kLogBits], each the square root of the previous one
// (starting from 2^-1); computed at compile time with integers so no libm is involved.
constexpr std::array<uint64_t, kLogBits + 1> kExp2Table = [] {
    std::array<uint64_t, kLogBits + 1> table{};
    table[0] = uint64_t{1} << 31;
    for (size_t j = 1; j <= kLogBits; ++j)
        table[j] = isqrt(table[j - 1] << 32);
    return table;
}();

// x^alpha for x = v / 2^32 (v > 0) and alpha in Q16, returned in Q32, as 2^(-alpha * -log2(x)). The
// binary logarithm uses the repeated-squaring digit recurrence and the exponential multiplies one table
// factor per fractional bit: about 20 bits of precision, plenty for placing spots, and reproducible.
uint64_t fixedPow(uint32_t v, uint64_t alphaQ16) {
    const int exponent = 31 - std::countl_zero(v);      // floor(log2(v))
    uint64_t mantissa = uint64_t{v} << (31 - exponent); // in [1, 2) as Q31
    uint64_t fraction = 0;
    for (int i = 0; i < kLogBits; ++i) {
        mantissa = (mantissa * mantissa) >> 31;
        fraction <<= 1;
        if (mantissa >= (uint64_t{1} << 32)) {
            mantissa >>= 1;
            fraction |= 1;
        }
    }
    const uint64_t negLog = (uint64_t(32 - exponent) << kLogBits) - fraction; // -log2(x) in Q20, > 0
    const uint64_t scaled = (negLog * alphaQ16) >> 16;                        // -alpha * log2(x) in Q20
    const uint64_t whole = scaled >> kLogBits;
    if (whole >= 32) return 0;
    uint64_t result = uint64_t{1} << 32;
    for (size_t j = 1; j <= kLogBits; ++j) {
        if (scaled & (uint64_t{1} << (kLogBits - j))) result = (result * kExp2Table[j]) >> 32;
    }
    return result >> whole;
}

// Hermite smoothstep 3t^2 - 2t^3 on Q16: makes value noise C1 across lattice cells so the normals derived
// from it have no creases along the cell edges.
int64_t smoothQ16(int64_t t) {
    return (((t * t) >> 16) * (3 * kOne16 - 2 * t)) >> 16;
}

// One axis of tileable value noise: for each texel coordinate, the lattice cell, the next cell (wrapped,
// hence the noise tiles over the texture) and the smoothstep weight, precomputed once per octave so the
// per-texel work is only the bilinear blend.
struct NoiseAxis {
    std::vector<uint32_t> cell, next;
    std::vector<int64_t> weight;
};

NoiseAxis makeNoiseAxis(uint32_t size, uint32_t period) {
    const uint32_t cells = size / period;
    NoiseAxis axis;
    for (uint32_t i = 0; i < size; ++i) {
        axis.cell.push_back(i / period);
        axis.next.push_back((i / period + 1) % cells);
        axis.weight.push_back(smoothQ16(int64_t(i % period) * kOne16 / period));
    }
    return axis;
}

// Adds `amount` at sub-texel position (px, py) (1/256 texel, texel centres at +128) spread bilinearly over
// the four nearest texels, wrapping in both directions: anti-aliased deposition for the paper fibres.
void depositBilinear(std::vector<int32_t>& field, uint32_t size, int32_t px, int32_t py, int32_t amount) {
    const int32_t sx = px - kSubTexel / 2, sy = py - kSubTexel / 2;
    const int32_t ix = sx >> 8, iy = sy >> 8; // floor division (arithmetic shift is defined in C++20)
    const int64_t fx = sx & 255, fy = sy & 255;
    const uint32_t mask = size - 1;
    const uint32_t x0 = uint32_t(ix) & mask, x1 = uint32_t(ix + 1) & mask;
    const uint32_t y0 = uint32_t(iy) & mask, y1 = uint32_t(iy + 1) & mask;
    field[y0 * size + x0] += int32_t((amount * (256 - fx) * (256 - fy)) >> 16);
    field[y0 * size + x1] += int32_t((amount * fx * (256 - fy)) >> 16);
    field[y1 * size + x0] += int32_t((amount * (256 - fx) * fy) >> 16);
    field[y1 * size + x1] += int32_t((amount * fx * fy) >> 16);
}

// Encodes one component n / len of a unit vector (|n| <= len, len > 0) as round(255 * (n / len + 1) / 2).
uint8_t encodeUnit(int64_t n, int64_t len) {
    return static_cast<uint8_t>(std::min<int64_t>(255, (255 * (n + len) + len) / (2 * len)));
}

} // namespace

TextureImage makeRandomNoise(uint32_t seed, uint32_t size) {
    requireSize("makeRandomNoise", size);
    TextureImage image = makeLevel0(size);
    Pcg32 rng(seed, kRandomNoiseStream);
    // One 32-bit draw per texel supplies the four channels: PCG's output bits are equally good, so the
    // bytes are independent and uniform, and it is four times faster than a draw per channel.
    std::vector<uint8_t>& rgba = image.levels[0].rgba;
    for (size_t i = 0; i < rgba.size(); i += 4) {
        const uint32_t r = rng.nextU32();
        rgba[i + 0] = uint8_t(r);
        rgba[i + 1] = uint8_t(r >> 8);
        rgba[i + 2] = uint8_t(r >> 16);
        rgba[i + 3] = uint8_t(r >> 24);
    }
    buildMipChain(image);
    return image;
}

TextureImage makeContrastEnhancedNoise(uint32_t seed, float alpha, uint32_t size) {
    requireSize("makeContrastEnhancedNoise", size);
    if (!(alpha >= kMinAlpha && alpha <= kMaxAlpha)) { // also rejects NaN
        std::ostringstream message;
        message << "makeContrastEnhancedNoise: alpha = " << alpha << " is out of range [" << kMinAlpha << ", "
                << kMaxAlpha << "]";
        throw std::invalid_argument(message.str());
    }
    // alpha * 2^16 is exact in float and lround is exact, so the fixed-point exponent is portable.
    const uint64_t alphaQ16 = static_cast<uint64_t>(std::lround(alpha * 65536.0f));

    // Tone per texel in Q16, 1 = white; spots multiply it down so overlapping spots darken gradually and
    // the tone never goes negative (the article's "black spots on a white background").
    std::vector<uint32_t> tone(static_cast<size_t>(size) * size, uint32_t(kOne16));
    Pcg32 rng(seed, kContrastNoiseStream);
    const uint32_t mask = size - 1;
    const int32_t extent = int32_t(size) * kSubTexel;
    // Half a spot per texel: with spots of ~1 texel radius this leaves the uniform-density texture
    // (alpha = 1) a light gray (~0.65), the crowded end dark and the sparse end nearly white.
    const size_t spotCount = static_cast<size_t>(size) * size / 2;
    for (size_t s = 0; s < spotCount; ++s) {
        const int32_t cx = int32_t(rng.nextBelow(uint32_t(extent)));
        // The contrast operator OP on the spot's normalized y coordinate: y = x^alpha with x uniform in
        // (0, 1) (| 1 keeps it off 0), so the spots crowd towards y = 0 (the top) for alpha > 1 and towards
        // y = 1 for alpha < 1.
        const uint64_t y = fixedPow(rng.nextU32() | 1u, alphaQ16);
        const int32_t cy = int32_t((y * uint64_t(extent)) >> 32);
        // Radius 0.5 to 1.5 texels and peak darkness 50 to 95 %: varied, charcoal-like grains.
        const int32_t radius = rng.nextRange(kSubTexel / 2, kSubTexel * 3 / 2);
        const int64_t darkness = rng.nextRange(int32_t(kOne16 / 2), int32_t(kOne16 * 95 / 100));
        const int64_t radius2 = int64_t(radius) * radius;
        // Texels whose centres (i * 256 + 128) may lie within the radius.
        const int32_t x0 = (cx - radius - kSubTexel / 2) >> 8, x1 = ((cx + radius - kSubTexel / 2) >> 8) + 1;
        const int32_t y0 = std::max(0, (cy - radius - kSubTexel / 2) >> 8);
        const int32_t y1 = std::min(int32_t(size) - 1, ((cy + radius - kSubTexel / 2) >> 8) + 1);
        for (int32_t ty = y0; ty <= y1; ++ty) { // clipped, not wrapped, in v: the sampler clamps v
            const int64_t dy = int64_t(ty) * kSubTexel + kSubTexel / 2 - cy;
            for (int32_t tx = x0; tx <= x1; ++tx) {
                const int64_t dx = int64_t(tx) * kSubTexel + kSubTexel / 2 - cx;
                const int64_t d2 = dx * dx + dy * dy;
                if (d2 >= radius2) continue;
                // Soft edge (1 - d^2/r^2)^2: full darkness at the centre falling smoothly to 0 at the rim.
                const int64_t inside = kOne16 - d2 * kOne16 / radius2;
                const int64_t weight = (inside * inside) >> 16;
                const int64_t factor = kOne16 - ((darkness * weight) >> 16);
                uint32_t& t = tone[size_t(ty) * size + (uint32_t(tx) & mask)]; // wraps in u: tileable
                t = uint32_t((t * factor + kOne16 / 2) >> 16);
            }
        }
    }

    TextureImage image = makeLevel0(size);
    std::vector<uint8_t>& rgba = image.levels[0].rgba;
    for (size_t i = 0; i < tone.size(); ++i) {
        const auto gray = uint8_t((int64_t(tone[i]) * 255 + kOne16 / 2) >> 16);
        rgba[i * 4 + 0] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = gray;
        rgba[i * 4 + 3] = 255;
    }
    buildMipChain(image);
    return image;
}

namespace {

// The ribs and chain lines of a laid mould, raised on `height` (Q16 units times the weights below): a rib is
// a smoothstepped triangle wave across the rows, its rows bent by up to half a texel by value noise along
// them (a hand-made mould is not ruled), and a chain line a ridge three texels wide (1/2, 1, 1/2) down the
// page. Periods larger than the tile are clamped to it, so a small tile still tiles.
void addLaidLines(std::vector<int32_t>& height, uint32_t size, uint32_t seed) {
    Pcg32 rng(seed, kLaidStream);
    constexpr int64_t kRibWeight = 5, kChainWeight = 3;
    const uint32_t ribPeriod = std::min(kLaidPeriod, size), chainPeriod = std::min(kChainPeriod, size);
    const uint32_t wavePeriod = std::min(64u, size);
    std::vector<uint16_t> wave(size / wavePeriod);
    for (uint16_t& value : wave)
        value = uint16_t(rng.nextU32() >> 16);
    const NoiseAxis waveAxis = makeNoiseAxis(size, wavePeriod);
    const int64_t period = int64_t(ribPeriod) * kOne16;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const int64_t a = wave[waveAxis.cell[x]], b = wave[waveAxis.next[x]];
            const int64_t bend = a + (((b - a) * waveAxis.weight[x]) >> 16) - kOne16 / 2; // +-half a texel
            const int64_t row = int64_t(y) * kOne16 + bend;
            const int64_t phase = ((row % period) + period) % period * kOne16 / period;
            const int64_t triangle = phase < kOne16 / 2 ? 2 * phase : 2 * (kOne16 - phase);
            int64_t raised = smoothQ16(triangle) * kRibWeight;
            // Chain lines midway between multiples of the period, so none lies on the tile's seam.
            const int64_t along = (x + chainPeriod / 2) % chainPeriod;
            const int64_t fromChain = std::min<int64_t>(along, chainPeriod - along);
            if (fromChain < 2) raised += smoothQ16(kOne16 - fromChain * kOne16 / 2) * kChainWeight;
            height[size_t(y) * size + x] += int32_t(raised);
        }
}

} // namespace

TextureImage makePaperNormalMap(uint32_t seed, uint32_t size, PaperPattern pattern) {
    requireSize("makePaperNormalMap", size);
    Pcg32 rng(seed, kPaperStream);
    const size_t texels = static_cast<size_t>(size) * size;
    std::vector<int32_t> height(texels, 0);

    // Value-noise octaves by period in texels with integer weights. Periods are in texels, not fractions of
    // the tile, so the grain has the same scale at any size. The fine octaves carry most of the weight:
    // paper "tooth" is a fine texture, and the coarse ones only add a faint cloudiness.
    struct Octave {
        uint32_t period;
        int32_t weight;
    };
    constexpr Octave kOctaves[] = {{64, 2}, {32, 2}, {16, 3}, {8, 4}, {4, 6}, {2, 4}};
    for (const Octave& octave : kOctaves) {
        const uint32_t period = std::min(octave.period, size);
        const uint32_t cells = size / period;
        std::vector<uint16_t> lattice(static_cast<size_t>(cells) * cells);
        for (uint16_t& value : lattice)
            value = uint16_t(rng.nextU32() >> 16);
        const NoiseAxis axis = makeNoiseAxis(size, period);
        for (uint32_t y = 0; y < size; ++y) {
            const uint16_t* row0 = &lattice[size_t(axis.cell[y]) * cells];
            const uint16_t* row1 = &lattice[size_t(axis.next[y]) * cells];
            const int64_t ty = axis.weight[y];
            for (uint32_t x = 0; x < size; ++x) {
                // Smoothstep-weighted bilinear interpolation of the four surrounding lattice values.
                const uint32_t c0 = axis.cell[x], c1 = axis.next[x];
                const int64_t tx = axis.weight[x];
                const int64_t top = row0[c0] + (((int64_t(row0[c1]) - row0[c0]) * tx) >> 16);
                const int64_t bottom = row1[c0] + (((int64_t(row1[c1]) - row1[c0]) * tx) >> 16);
                const int64_t value = top + (((bottom - top) * ty) >> 16);
                height[size_t(y) * size + x] += int32_t(value * octave.weight);
            }
        }
    }

    // From a stream of their own: a laid page is the same seed's wove page with the mould's lines on it.
    if (pattern == PaperPattern::Laid)
        addLaidLines(height, size, seed);
    else if (pattern != PaperPattern::Wove)
        throw std::invalid_argument("makePaperNormalMap: pattern " + std::to_string(uint32_t(pattern)) +
                                    " is neither wove (0) nor laid (1)");

    // Fibres: short thin raised segments in random directions, one per 64 texels, deposited as
    // anti-aliased lines (bilinear splats every half texel) that wrap around the tile edges.
    const size_t fibreCount = texels / 64;
    const int32_t extent = int32_t(size) * kSubTexel;
    for (size_t f = 0; f < fibreCount; ++f) {
        int32_t px = int32_t(rng.nextBelow(uint32_t(extent)));
        int32_t py = int32_t(rng.nextBelow(uint32_t(extent)));
        // Isotropic direction without trigonometry: rejection-sample an integer vector in an annulus, then
        // scale it to half a texel.
        int64_t dx = 0, dy = 0, length2 = 0;
        do {
            dx = rng.nextRange(-256, 256);
            dy = rng.nextRange(-256, 256);
            length2 = dx * dx + dy * dy;
        } while (length2 < 64 * 64 || length2 > 256 * 256);
        const auto length = int64_t(fastIsqrt(uint64_t(length2)));
        const auto stepX = int32_t(dx * (kSubTexel / 2) / length),
                   stepY = int32_t(dy * (kSubTexel / 2) / length);
        const int32_t steps = rng.nextRange(6, 32); // 3 to 16 texels long
        const int32_t amount = rng.nextRange(int32_t(kOne16 / 2), int32_t(kOne16 * 3 / 2));
        for (int32_t i = 0; i < steps; ++i) {
            depositBilinear(height, size, px, py, amount);
            // Keep the position inside [0, extent) so the splat's wrapping arithmetic never overflows.
            px = (px + stepX + extent) % extent;
            py = (py + stepY + extent) % extent;
        }
    }

    TextureImage image = makeLevel0(size);
    std::vector<uint8_t>& rgba = image.levels[0].rgba;
    const auto [minIt, maxIt] = std::minmax_element(height.begin(), height.end());
    const int64_t hMin = *minIt, hRange = std::max<int64_t>(1, int64_t(*maxIt) - *minIt);
    // Height units per texel of relief: sets how steep the grain is. Fixed (not relative to the min/max of
    // this particular field) so every seed and size has the same statistical roughness.
    constexpr int64_t kUnitsPerTexel = 5 * kOne16;
    const uint32_t mask = size - 1;
    for (uint32_t y = 0; y < size; ++y) {
        const uint32_t up = (y - 1) & mask, down = (y + 1) & mask;
        for (uint32_t x = 0; x < size; ++x) {
            const uint32_t left = (x - 1) & mask, right = (x + 1) & mask;
            // Wrapped central differences (so the normals tile too). Rows go down the image while the
            // normal's y goes up, hence dh/dy_up = h(row above) - h(row below).
            const int64_t gx = int64_t(height[size_t(y) * size + right]) - height[size_t(y) * size + left];
            const int64_t gy = int64_t(height[size_t(up) * size + x]) - height[size_t(down) * size + x];
            // n = (-dh/dx, -dh/dy, 1) scaled by 2 * kUnitsPerTexel to stay in integers.
            const int64_t nx = -gx, ny = -gy, nz = 2 * kUnitsPerTexel;
            const auto len = int64_t(fastIsqrt(uint64_t(nx * nx + ny * ny + nz * nz)));
            const size_t i = (size_t(y) * size + x) * 4;
            rgba[i + 0] = encodeUnit(nx, len);
            rgba[i + 1] = encodeUnit(ny, len);
            rgba[i + 2] = encodeUnit(nz, len);
            rgba[i + 3] = uint8_t(((height[i / 4] - hMin) * 255 + hRange / 2) / hRange);
        }
    }
    buildMipChain(image);
    return image;
}

HeightStatistics paperHeightStatistics(const TextureImage& paper) {
    // Integer sums: the same statistics on every platform, whatever the order of the float maths.
    const std::vector<uint8_t>& rgba = paper.levels.at(0).rgba;
    uint64_t sum = 0, squares = 0;
    const uint64_t count = rgba.size() / 4;
    for (size_t i = 3; i < rgba.size(); i += 4)
        sum += rgba[i], squares += uint64_t(rgba[i]) * rgba[i];
    const double mean = double(sum) / double(count);
    const double variance = double(squares) / double(count) - mean * mean;
    // The fine height against level 3, texel by texel (the block of 8x8 a level-3 texel averages).
    const MipLevel& base = paper.levels.at(0);
    const MipLevel& coarse = paper.levels.at(std::min<size_t>(3, paper.levels.size() - 1));
    const uint32_t shift = paper.levels.size() > 3 ? 3 : uint32_t(paper.levels.size() - 1);
    int64_t fineSum = 0;
    uint64_t fineSquares = 0;
    for (uint32_t y = 0; y < base.height; ++y)
        for (uint32_t x = 0; x < base.width; ++x) {
            const int64_t h = base.rgba[(size_t(y) * base.width + x) * 4 + 3];
            const uint32_t cx = std::min(x >> shift, coarse.width - 1),
                           cy = std::min(y >> shift, coarse.height - 1);
            const int64_t d = h - int64_t(coarse.rgba[(size_t(cy) * coarse.width + cx) * 4 + 3]);
            fineSum += d, fineSquares += uint64_t(d * d);
        }
    const double fineMean = double(fineSum) / double(count);
    const double fineVariance = double(fineSquares) / double(count) - fineMean * fineMean;
    return {float(mean / 255.0), float(std::sqrt(std::max(variance, 1.0)) / 255.0),
            float(std::sqrt(std::max(fineVariance, 1.0)) / 255.0)};
}

void buildMipChain(TextureImage& image) {
    if (image.levels.empty()) throw std::invalid_argument("buildMipChain: image has no level 0");
    const MipLevel& base = image.levels[0];
    if (base.width == 0 || base.height == 0 || !std::has_single_bit(base.width) ||
        !std::has_single_bit(base.height) || base.rgba.size() != size_t(base.width) * base.height * 4) {
        std::ostringstream message;
        message << "buildMipChain: level 0 is " << base.width << "x" << base.height << " with "
                << base.rgba.size() << " bytes: width and height must be powers of two and the data "
                << "width * height * 4 bytes";
        throw std::invalid_argument(message.str());
    }
    image.levels.resize(1);
    while (image.levels.back().width > 1 || image.levels.back().height > 1) {
        const MipLevel& src = image.levels.back();
        MipLevel dst;
        dst.width = std::max(1u, src.width / 2);
        dst.height = std::max(1u, src.height / 2);
        dst.rgba.resize(size_t(dst.width) * dst.height * 4);
        // A side of 1 averages the same texel twice, which keeps a single rounded 2x2 formula.
        const uint32_t stepX = src.width > 1 ? 1 : 0, stepY = src.height > 1 ? 1 : 0;
        for (uint32_t y = 0; y < dst.height; ++y) {
            const size_t row0 = size_t(y * 2) * src.width, row1 = size_t(y * 2 + stepY) * src.width;
            for (uint32_t x = 0; x < dst.width; ++x) {
                const size_t c0 = size_t(x) * 2, c1 = c0 + stepX;
                for (uint32_t c = 0; c < 4; ++c) {
                    const uint32_t sum = src.rgba[(row0 + c0) * 4 + c] + src.rgba[(row0 + c1) * 4 + c] +
                                         src.rgba[(row1 + c0) * 4 + c] + src.rgba[(row1 + c1) * 4 + c];
                    dst.rgba[(size_t(y) * dst.width + x) * 4 + c] = uint8_t((sum + 2) / 4);
                }
            }
        }
        image.levels.push_back(std::move(dst));
    }
}

} // namespace charcoal::textures
