// tests/test_textures.cpp — properties of the generated random, contrast-enhanced and paper textures.
#include "textures/noise_textures.h"
#include "textures/random.h"

#include "pearson.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace charcoal::textures;
using charcoal::PaperPattern;
using charcoal::testing::pearson;

namespace {

// Channel c of texel (x, y) of a level, in [0, 1].
double texel(const MipLevel& level, uint32_t x, uint32_t y, uint32_t c) {
    return level.rgba[(size_t(y) * level.width + x) * 4 + c] / 255.0;
}

// Mean of channel 0 over `count` rows starting at `firstRow`.
double meanRows(const MipLevel& level, uint32_t firstRow, uint32_t count) {
    double sum = 0;
    for (uint32_t y = firstRow; y < firstRow + count; ++y)
        for (uint32_t x = 0; x < level.width; ++x)
            sum += texel(level, x, y, 0);
    return sum / (double(count) * level.width);
}

// Mean gray of the top and bottom 10% rows of level 0.
std::pair<double, double> topBottom(const TextureImage& image) {
    const MipLevel& level = image.levels[0];
    const uint32_t rows = level.height / 10;
    return {meanRows(level, 0, rows), meanRows(level, level.height - rows, rows)};
}

// Expects `call` to throw std::invalid_argument whose message contains every one of `needles`.
void expectInvalid(const std::function<void()>& call, const std::vector<std::string>& needles) {
    try {
        call();
        ADD_FAILURE() << "no exception thrown";
    } catch (const std::invalid_argument& error) {
        for (const std::string& needle : needles)
            EXPECT_NE(std::string(error.what()).find(needle), std::string::npos)
                << "message \"" << error.what() << "\" lacks \"" << needle << "\"";
    }
}

// The three generators with default sizes, for tests that apply to all of them.
const std::vector<std::function<TextureImage(uint32_t)>>& generators() {
    static const std::vector<std::function<TextureImage(uint32_t)>> all = {
        [](uint32_t seed) { return makeRandomNoise(seed); },
        [](uint32_t seed) { return makeContrastEnhancedNoise(seed, 1.5f); },
        [](uint32_t seed) { return makePaperNormalMap(seed); },
        [](uint32_t seed) { return makePaperNormalMap(seed, kPaperSize, PaperPattern::Laid); },
    };
    return all;
}

} // namespace

TEST(Textures, RngIsDeterministicAndFloatInUnitInterval) {
    charcoal::textures::Pcg32 a(42, 7), b(42, 7), c(43, 7), d(42, 8);
    bool differsSeed = false, differsStream = false;
    for (int i = 0; i < 1000; ++i) {
        const uint32_t va = a.nextU32();
        EXPECT_EQ(va, b.nextU32());
        differsSeed |= va != c.nextU32();
        differsStream |= va != d.nextU32();
        const float f = a.nextFloat();
        EXPECT_GE(f, 0.0f);
        EXPECT_LT(f, 1.0f);
        b.nextFloat();
    }
    EXPECT_TRUE(differsSeed);
    EXPECT_TRUE(differsStream);
}

TEST(Textures, SameSeedSameBytesDifferentSeedDifferentBytes) {
    for (const auto& generate : generators()) {
        const TextureImage first = generate(1), again = generate(1), other = generate(2);
        ASSERT_EQ(first.levels.size(), again.levels.size());
        for (size_t k = 0; k < first.levels.size(); ++k)
            EXPECT_EQ(first.levels[k].rgba, again.levels[k].rgba);
        EXPECT_NE(first.levels[0].rgba, other.levels[0].rgba);
    }
    // The contrast exponent changes the texture too.
    EXPECT_NE(makeContrastEnhancedNoise(1, 1.5f).levels[0].rgba,
              makeContrastEnhancedNoise(1, 1.6f).levels[0].rgba);
}

TEST(Textures, TexturesOfOneSeedAreUncorrelated) {
    // Each texture has its own random stream: seed 1's random noise must not resemble seed 1's paper.
    const MipLevel noise = makeRandomNoise(1, 64).levels[0];
    const MipLevel paper = makePaperNormalMap(1, 64).levels[0];
    std::vector<double> a, b;
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x)
            a.push_back(texel(noise, x, y, 3)), b.push_back(texel(paper, x, y, 3));
    EXPECT_LT(std::abs(pearson(a, b)), 0.1);
}

TEST(Textures, MipChainHalvesToOneByOneAndBoxFilters) {
    for (const auto& generate : generators()) {
        const TextureImage image = generate(3);
        const uint32_t size = image.levels[0].width;
        ASSERT_EQ(image.levels.size(), size_t(std::countr_zero(size)) + 1);
        for (size_t k = 0; k < image.levels.size(); ++k) {
            const MipLevel& level = image.levels[k];
            EXPECT_EQ(level.width, size >> k);
            EXPECT_EQ(level.height, size >> k);
            ASSERT_EQ(level.rgba.size(), size_t(level.width) * level.height * 4);
            if (k == 0) continue;
            const MipLevel& parent = image.levels[k - 1];
            // Sample texels spread over the level, including the last row and column.
            for (uint32_t i = 0; i < 16; ++i) {
                const uint32_t x = (i * 37) % level.width, y = (i * 53 + level.height - 1) % level.height;
                for (uint32_t c = 0; c < 4; ++c) {
                    auto at = [&](uint32_t px, uint32_t py) {
                        return uint32_t(parent.rgba[(size_t(py) * parent.width + px) * 4 + c]);
                    };
                    const uint32_t sum = at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) +
                                         at(2 * x + 1, 2 * y + 1);
                    EXPECT_EQ(level.rgba[(size_t(y) * level.width + x) * 4 + c], (sum + 2) / 4);
                }
            }
        }
    }
}

TEST(Textures, MipChainOfNonSquareImage) {
    TextureImage image;
    image.levels.push_back({8, 2, std::vector<uint8_t>(8 * 2 * 4, 0)});
    for (size_t i = 0; i < image.levels[0].rgba.size(); ++i)
        image.levels[0].rgba[i] = uint8_t(i * 7);
    buildMipChain(image);
    ASSERT_EQ(image.levels.size(), 4u); // 8x2, 4x1, 2x1, 1x1
    EXPECT_EQ(image.levels[1].width, 4u);
    EXPECT_EQ(image.levels[1].height, 1u);
    EXPECT_EQ(image.levels[3].width, 1u);
    EXPECT_EQ(image.levels[3].height, 1u);
    // 2x1 filtering of a 1-high level averages the two horizontal neighbours.
    const auto& l1 = image.levels[1].rgba;
    const auto& l2 = image.levels[2].rgba;
    EXPECT_EQ(l2[0], (2u * l1[0] + 2u * l1[4] + 2) / 4);
}

TEST(Textures, RandomNoiseChannelsUniformAndIndependent) {
    const MipLevel level = makeRandomNoise(5).levels[0];
    std::vector<std::vector<double>> channels(4);
    for (uint32_t y = 0; y < level.height; ++y)
        for (uint32_t x = 0; x < level.width; ++x)
            for (uint32_t c = 0; c < 4; ++c)
                channels[c].push_back(texel(level, x, y, c));
    for (uint32_t c = 0; c < 4; ++c) {
        double mean = 0;
        for (double v : channels[c])
            mean += v;
        EXPECT_NEAR(mean / double(channels[c].size()), 0.5, 0.02) << "channel " << c;
        for (uint32_t d = c + 1; d < 4; ++d)
            EXPECT_LT(std::abs(pearson(channels[c], channels[d])), 0.05) << "channels " << c << ", " << d;
    }
    // Neighbouring texels (right and below, wrapped) are uncorrelated in every channel.
    for (uint32_t c = 0; c < 4; ++c) {
        std::vector<double> here, right, below;
        for (uint32_t y = 0; y < level.height; ++y) {
            for (uint32_t x = 0; x < level.width; ++x) {
                here.push_back(texel(level, x, y, c));
                right.push_back(texel(level, (x + 1) % level.width, y, c));
                below.push_back(texel(level, x, (y + 1) % level.height, c));
            }
        }
        EXPECT_LT(std::abs(pearson(here, right)), 0.05) << "channel " << c;
        EXPECT_LT(std::abs(pearson(here, below)), 0.05) << "channel " << c;
    }
    // Bytes cover the whole range (not e.g. 7-bit values).
    uint8_t lo = 255, hi = 0;
    for (uint8_t v : level.rgba)
        lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(hi, 255);
}

TEST(Textures, ContrastNoiseIsPolarizedByAlpha) {
    for (uint32_t seed : {1u, 2u}) {
        // alpha < 1: spots crowd at the bottom, the top is nearly white (article Fig 2.10.4, left).
        const auto [top05, bottom05] = topBottom(makeContrastEnhancedNoise(seed, 0.5f));
        EXPECT_GT(top05, 0.9);
        EXPECT_GT(top05, bottom05 + 0.3);
        // alpha > 1: the reverse, increasingly so.
        const auto [top15, bottom15] = topBottom(makeContrastEnhancedNoise(seed, 1.5f));
        EXPECT_GT(bottom15, top15 + 0.2);
        const auto [top45, bottom45] = topBottom(makeContrastEnhancedNoise(seed, 4.5f));
        EXPECT_LT(top45, 0.5);
        EXPECT_GT(bottom45, 0.85);
        EXPECT_LT(top45, top15);
        EXPECT_GT(bottom45, bottom15);
    }
}

TEST(Textures, ContrastNoiseIsGraySpotsOnWhite) {
    const MipLevel level = makeContrastEnhancedNoise(4, 1.0f).levels[0];
    size_t white = 0, dark = 0;
    for (size_t i = 0; i < level.rgba.size(); i += 4) {
        EXPECT_EQ(level.rgba[i], level.rgba[i + 1]);
        EXPECT_EQ(level.rgba[i], level.rgba[i + 2]);
        EXPECT_EQ(level.rgba[i + 3], 255);
        white += level.rgba[i] >= 230;
        dark += level.rgba[i] < 64;
    }
    // A white background with distinct dark spots, not a uniform gray.
    const size_t texels = level.rgba.size() / 4;
    EXPECT_GT(white, texels / 4);
    EXPECT_GT(dark, texels / 20);
}

TEST(Textures, ContrastNoiseTilesInU) {
    // The wrapped column pair (last, first) differs no more than ordinary neighbouring columns.
    const MipLevel level = makeContrastEnhancedNoise(6, 1.0f).levels[0];
    auto columnDifference = [&](uint32_t a, uint32_t b) {
        double sum = 0;
        for (uint32_t y = 0; y < level.height; ++y)
            sum += std::abs(texel(level, a, y, 0) - texel(level, b, y, 0));
        return sum / level.height;
    };
    double typical = 0;
    for (uint32_t x = 0; x + 1 < level.width; ++x)
        typical += columnDifference(x, x + 1);
    typical /= level.width - 1;
    EXPECT_LT(columnDifference(level.width - 1, 0), typical * 1.3);
    EXPECT_GT(columnDifference(level.width - 1, 0), typical * 0.7); // spots do straddle the seam
}

TEST(Textures, PaperTilesInBothDirections) {
    for (PaperPattern pattern : {PaperPattern::Wove, PaperPattern::Laid}) {
        const MipLevel level = makePaperNormalMap(7, kPaperSize, pattern).levels[0];
        const uint32_t n = level.width;
        // Mean absolute difference of RGBA between texel pairs (x, y) and (x + dx, y + dy), wrapped, over all
        // texels whose first coordinate is `at` along the stepped axis (or all texels when at < 0).
        auto difference = [&](int32_t at, bool horizontal) {
            double sum = 0;
            size_t count = 0;
            for (uint32_t a = 0; a < n; ++a) {
                for (uint32_t b = 0; b < n; ++b) {
                    if (at >= 0 && b != uint32_t(at)) continue;
                    const uint32_t x = horizontal ? b : a, y = horizontal ? a : b;
                    const uint32_t x1 = horizontal ? (x + 1) % n : x, y1 = horizontal ? y : (y + 1) % n;
                    for (uint32_t c = 0; c < 4; ++c)
                        sum += std::abs(texel(level, x, y, c) - texel(level, x1, y1, c));
                    ++count;
                }
            }
            return sum / double(count);
        };
        const double typicalX = difference(-1, true), typicalY = difference(-1, false);
        EXPECT_LT(difference(int32_t(n - 1), true), typicalX * 1.3);
        EXPECT_LT(difference(int32_t(n - 1), false), typicalY * 1.3);
    }
}

// The laid page is the same seed's wove page with the mould's lines raised on it: its height correlates
// with the wove one's, and its row means (across the ribs) repeat every kLaidPeriod rows, rib against
// groove half a period apart, which the wove page's do not.
TEST(Textures, LaidPaperIsTheWovePageWithRibsEveryLaidPeriodRows) {
    const MipLevel wove = makePaperNormalMap(3).levels[0];
    const MipLevel laid = makePaperNormalMap(3, kPaperSize, PaperPattern::Laid).levels[0];
    const uint32_t n = wove.width;
    auto rowMeans = [&](const MipLevel& level) {
        std::vector<double> means(n, 0.0);
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x)
                means[y] += texel(level, x, y, 3) / n;
        return means;
    };
    // Autocorrelation of the row means at a lag, wrapped (the page tiles).
    auto autocorrelation = [&](const std::vector<double>& m, uint32_t lag) {
        double mean = 0;
        for (double v : m)
            mean += v / n;
        double num = 0, den = 0;
        for (uint32_t y = 0; y < n; ++y)
            num += (m[y] - mean) * (m[(y + lag) % n] - mean), den += (m[y] - mean) * (m[y] - mean);
        return num / den;
    };
    const std::vector<double> woveRows = rowMeans(wove), laidRows = rowMeans(laid);
    std::printf("row means' autocorrelation at %u and %u rows: laid %.2f, %.2f; wove %.2f, %.2f\n",
                kLaidPeriod, kLaidPeriod / 2, autocorrelation(laidRows, kLaidPeriod),
                autocorrelation(laidRows, kLaidPeriod / 2), autocorrelation(woveRows, kLaidPeriod),
                autocorrelation(woveRows, kLaidPeriod / 2));
    EXPECT_GT(autocorrelation(laidRows, kLaidPeriod), 0.6);
    EXPECT_LT(autocorrelation(laidRows, kLaidPeriod / 2), -0.3); // half a period: rib against groove
    // The wove page's rows vary with its coarse octaves only: smooth, no alternation between rows 4 apart.
    EXPECT_GT(autocorrelation(woveRows, kLaidPeriod / 2), 0.0);

    std::vector<double> woveHeights, laidHeights;
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x)
            woveHeights.push_back(texel(wove, x, y, 3)), laidHeights.push_back(texel(laid, x, y, 3));
    const double r = pearson(woveHeights, laidHeights);
    EXPECT_GT(r, 0.5) << "the same fibres and tooth under the ribs";
}

TEST(Textures, PaperNormalsAreUnitAndMostlyFlat) {
    const MipLevel level = makePaperNormalMap(8).levels[0];
    double sumX = 0, sumY = 0, sumZ = 0;
    const size_t texels = size_t(level.width) * level.height;
    for (uint32_t y = 0; y < level.height; ++y) {
        for (uint32_t x = 0; x < level.width; ++x) {
            const double nx = texel(level, x, y, 0) * 2 - 1, ny = texel(level, x, y, 1) * 2 - 1;
            const double nz = texel(level, x, y, 2) * 2 - 1;
            // 8-bit encoding moves each component by at most 1/255: length within ~1 %.
            EXPECT_NEAR(std::sqrt(nx * nx + ny * ny + nz * nz), 1.0, 0.012);
            EXPECT_GT(nz, 0.0);
            sumX += nx, sumY += ny, sumZ += nz;
        }
    }
    EXPECT_GT(sumZ / double(texels), 0.9);
    EXPECT_LT(sumZ / double(texels), 0.995); // but not flat: the grain must be visible
    EXPECT_NEAR(sumX / double(texels), 0.0, 0.02);
    EXPECT_NEAR(sumY / double(texels), 0.0, 0.02);
}

TEST(Textures, PaperNormalsFollowTheHeightWithYUp) {
    // n = (-dh/dx, -dh/dy_up, 1): nx anti-correlates with h(x+1) - h(x-1), and since rows go down, ny
    // correlates with h(row below) - h(row above).
    const MipLevel level = makePaperNormalMap(9, 128).levels[0];
    const uint32_t n = level.width;
    std::vector<double> nx, ny, gx, gyDown;
    for (uint32_t y = 0; y < n; ++y) {
        for (uint32_t x = 0; x < n; ++x) {
            nx.push_back(texel(level, x, y, 0));
            ny.push_back(texel(level, x, y, 1));
            gx.push_back(texel(level, (x + 1) % n, y, 3) - texel(level, (x + n - 1) % n, y, 3));
            gyDown.push_back(texel(level, x, (y + 1) % n, 3) - texel(level, x, (y + n - 1) % n, 3));
        }
    }
    EXPECT_LT(pearson(nx, gx), -0.5);
    EXPECT_GT(pearson(ny, gyDown), 0.5);
    // The height channel uses its full range.
    uint8_t lo = 255, hi = 0;
    for (size_t i = 3; i < level.rgba.size(); i += 4)
        lo = std::min(lo, level.rgba[i]), hi = std::max(hi, level.rgba[i]);
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(hi, 255);
}

TEST(Textures, SmallAndLargeSizesWork) {
    for (uint32_t size : {4u, 8u, 1024u}) {
        EXPECT_EQ(makeRandomNoise(1, size).levels[0].width, size);
        EXPECT_EQ(makeContrastEnhancedNoise(1, 4.5f, size).levels[0].width, size);
        EXPECT_EQ(makePaperNormalMap(1, size).levels.back().width, 1u);
    }
    // The extreme exponents are accepted.
    EXPECT_NO_THROW(makeContrastEnhancedNoise(1, kMinAlpha, 16));
    EXPECT_NO_THROW(makeContrastEnhancedNoise(1, kMaxAlpha, 16));
}

TEST(Textures, BadArgumentsThrowNamingTheArgument) {
    for (uint32_t size : {0u, 2u, 100u, 8192u}) {
        const std::string value = "size = " + std::to_string(size);
        expectInvalid([&] { makeRandomNoise(1, size); },
                      {"makeRandomNoise", value, "power of two", "[4, 4096]"});
        expectInvalid([&] { makeContrastEnhancedNoise(1, 1.5f, size); },
                      {"makeContrastEnhancedNoise", value});
        expectInvalid([&] { makePaperNormalMap(1, size); }, {"makePaperNormalMap", value, "[4, 4096]"});
    }
    expectInvalid([] { makeContrastEnhancedNoise(1, 9.0f); }, {"alpha = 9", "[0.1, 8]"});
    expectInvalid([] { makeContrastEnhancedNoise(1, 0.05f); }, {"alpha = 0.05", "[0.1, 8]"});
    expectInvalid([] { makeContrastEnhancedNoise(1, -1.0f); }, {"alpha = -1"});
    expectInvalid([] { makeContrastEnhancedNoise(1, std::nanf("")); }, {"alpha = ", "nan", "[0.1, 8]"});

    TextureImage empty;
    expectInvalid([&] { buildMipChain(empty); }, {"buildMipChain"});
    TextureImage odd;
    odd.levels.push_back({6, 4, std::vector<uint8_t>(6 * 4 * 4, 0)});
    expectInvalid([&] { buildMipChain(odd); }, {"buildMipChain", "6x4", "power"});
    TextureImage shortData;
    shortData.levels.push_back({4, 4, std::vector<uint8_t>(10, 0)});
    expectInvalid([&] { buildMipChain(shortData); }, {"buildMipChain", "10 bytes"});
}
