// LDR-FLIP against cases that can be worked out by hand. The FLIP authors publish one reference figure
// (mean 0.159691 for their images/reference.png against images/test.png), but those images are not
// available offline, so these tests check the definition instead: uniform images (where the filters
// change nothing and the feature term is zero, so FLIP is the remapped Hunt-HyAB colour distance,
// recomputed here in double precision), the extremes of the scale, symmetry and the filters' support.
#include "image_test_helpers.h"

#include "offline/imagediff/flip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace charcoal::testing {
namespace {

using imagediff::computeFlip;
using imagediff::FlipResult;
using imagediff::Image;

struct Lab {
    double l, a, b;
};

double decodeSrgb(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

struct Rgb {
    double r, g, b;
};

// The reference's matrices: linear sRGB -> XYZ as exact rationals, XYZ -> linear sRGB to 10 digits.
Rgb toXyz(Rgb c) {
    return {(10135552.0 * c.r + 8788810.0 * c.g + 4435075.0 * c.b) / 24577794.0,
            (2613072.0 * c.r + 8788810.0 * c.g + 887015.0 * c.b) / 12288897.0,
            (1425312.0 * c.r + 8788810.0 * c.g + 70074185.0 * c.b) / 73733382.0};
}

Rgb toLinearRgb(Rgb c) {
    return {3.241003275 * c.r - 1.537398934 * c.g - 0.498615861 * c.b,
            -0.969224334 * c.r + 1.875930071 * c.g + 0.041554224 * c.b,
            0.055639423 * c.r - 0.204011202 * c.g + 1.057148933 * c.b};
}

// Linear sRGB -> XYZ (D65) -> CIELab -> Hunt adjustment, in double, from the FLIP paper's definitions.
Lab huntLab(double r, double g, double b) {
    Rgb xyz = toXyz({r, g, b});
    auto f = [](double t) {
        const double d = 6.0 / 29.0;
        return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
    };
    double fx = f(xyz.r / 0.950428545), fy = f(xyz.g), fz = f(xyz.b / 1.088900371);
    double l = 116 * fy - 16;
    return {l, 0.01 * l * 500 * (fx - fy), 0.01 * l * 200 * (fy - fz)};
}

// FLIP compares colours after the CSF filters, which it applies in YCxCz: a uniform colour comes back
// through XYZ -> linear RGB (clamped), whose matrix is not quite the inverse of the forward one.
Lab huntLabAfterFilters(Rgb linear) {
    Rgb back = toLinearRgb(toXyz(linear));
    auto clamp = [](double v) { return std::min(std::max(v, 0.0), 1.0); };
    return huntLab(clamp(back.r), clamp(back.g), clamp(back.b));
}

double hyab(Lab p, Lab q) {
    return std::fabs(p.l - q.l) + std::hypot(p.a - q.a, p.b - q.b);
}

// FLIP of two uniform sRGB colours: no edges or points, so it is the remapped colour difference.
double uniformFlip(std::array<double, 3> srgb1, std::array<double, 3> srgb2) {
    Lab p = huntLabAfterFilters({decodeSrgb(srgb1[0]), decodeSrgb(srgb1[1]), decodeSrgb(srgb1[2])});
    Lab q = huntLabAfterFilters({decodeSrgb(srgb2[0]), decodeSrgb(srgb2[1]), decodeSrgb(srgb2[2])});
    double cmax = std::pow(hyab(huntLab(0, 1, 0), huntLab(0, 0, 1)), 0.7); // green against blue
    double pc = 0.4 * cmax, e = std::pow(hyab(p, q), 0.7);
    return e < pc ? e * 0.95 / pc : 0.95 + (e - pc) / (cmax - pc) * 0.05;
}

Image grey(uint32_t size, float value) {
    return uniformRgb(size, size, value, value, value);
}

// On a uniform image the edge and point responses are zero only up to float rounding (~1e-8), and the
// feature term's square root lifts that to ~1e-4 in the exponent: FLIP then differs from the exact colour
// term by up to ~4e-5, in the reference implementation as here. Hence the tolerance.
constexpr double kUniformTolerance = 1e-4;

void expectUniform(const FlipResult& result, double expected, double tolerance) {
    for (float e : result.errors)
        ASSERT_NEAR(e, expected, tolerance);
    EXPECT_NEAR(result.mean, expected, tolerance);
    EXPECT_NEAR(result.percentile99, expected, tolerance);
}

TEST(Flip, DefaultObserverIs67PixelsPerDegree) {
    EXPECT_NEAR(imagediff::defaultPixelsPerDegree(), 3840.0 * M_PI / 180.0, 1e-9);
    EXPECT_NEAR(imagediff::defaultPixelsPerDegree(), 67.0206, 1e-4);
}

TEST(Flip, IdenticalImagesAreZeroEverywhere) {
    Image a = makeImage(40, 30, {"R", "G", "B"}, [](uint32_t x, uint32_t y, size_t c) {
        return float(patternPixel(x, y)[c]) / 255.0f;
    });
    FlipResult result = computeFlip(a, a);
    expectUniform(result, 0.0, 0.0);
    EXPECT_EQ(result.max, 0.0);
}

TEST(Flip, GreenAgainstBlueIsOneTheTopOfTheScale) {
    // FLIP's scale is set by the largest colour difference, pure green against pure blue.
    expectUniform(computeFlip(uniformRgb(24, 24, 0, 1, 0), uniformRgb(24, 24, 0, 0, 1)), 1.0,
                  kUniformTolerance);
}

TEST(Flip, BlackAgainstWhiteIsTheRemappedLightnessDifference) {
    // HyAB(black, white) = 100, 100^0.7 = 25.1 lies above 0.4 cmax (cmax = 203.3^0.7 = 41.3), so it maps
    // into FLIP's top 5 %: 0.95 + (25.12 - 16.51) / (41.27 - 16.51) * 0.05 = 0.9674, not 1.
    double expected = uniformFlip({0, 0, 0}, {1, 1, 1});
    EXPECT_NEAR(expected, 0.9674, 1e-4);
    expectUniform(computeFlip(grey(24, 0.0f), grey(24, 1.0f)), expected, kUniformTolerance);
}

TEST(Flip, SmallUniformDifferencesUseTheLinearPartOfTheRemapping) {
    for (auto [a, b] : {std::pair{0.5f, 0.52f}, std::pair{0.2f, 0.25f}, std::pair{0.9f, 0.7f}}) {
        double expected = uniformFlip({a, a, a}, {b, b, b});
        ASSERT_LT(expected, 0.95);
        expectUniform(computeFlip(grey(24, a), grey(24, b)), expected, kUniformTolerance);
    }
    double reddish = uniformFlip({0.8, 0.3, 0.2}, {0.7, 0.35, 0.2});
    expectUniform(computeFlip(uniformRgb(24, 24, 0.8f, 0.3f, 0.2f), uniformRgb(24, 24, 0.7f, 0.35f, 0.2f)),
                  reddish, kUniformTolerance);
}

TEST(Flip, IsSymmetricAndWithinZeroToOne) {
    Image a = makeImage(48, 32, {"R", "G", "B"}, [](uint32_t x, uint32_t y, size_t c) {
        return float(patternPixel(x, y)[c]) / 255.0f;
    });
    Image b = makeImage(48, 32, {"R", "G", "B"}, [](uint32_t x, uint32_t y, size_t c) {
        return float(patternPixel(x + 1, y)[c]) / 255.0f;
    });
    FlipResult ab = computeFlip(a, b), ba = computeFlip(b, a);
    for (size_t i = 0; i < ab.errors.size(); ++i) {
        ASSERT_NEAR(ab.errors[i], ba.errors[i], 1e-5);
        ASSERT_GE(ab.errors[i], 0.0f);
        ASSERT_LE(ab.errors[i], 1.0f);
    }
    EXPECT_GT(ab.mean, 0.1); // a shifted noise pattern is a large perceptual difference
}

TEST(Flip, OnePixelChangeReachesNoFurtherThanTheFilters) {
    // At 67 pixels per degree the CSF filters have radius ceil(3 sqrt(0.04 / (2 pi^2)) 67) = 10 and the
    // feature filters ceil(3 * 0.5 * 0.082 * 67) = 9: a pixel's change cannot be seen 11 pixels away.
    const uint32_t size = 64, cx = 30, cy = 33;
    Image golden = grey(size, 0.5f), actual = grey(size, 0.5f);
    for (size_t c = 0; c < 3; ++c)
        actual.pixels[(cy * size + cx) * 3 + c] = 1.0f;
    FlipResult result = computeFlip(actual, golden);
    size_t inside = 0, changed = 0;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            float e = result.errors[y * size + x];
            bool near = std::max(std::abs(int(x) - int(cx)), std::abs(int(y) - int(cy))) <= 10;
            if (!near) {
                ASSERT_EQ(e, 0.0f) << "at " << x << ", " << y;
            }
            inside += near;
            changed += e > 0;
        }
    EXPECT_GT(changed, 0u);
    EXPECT_LE(changed, inside);
    EXPECT_EQ(result.maxX, cx);
    EXPECT_EQ(result.maxY, cy);
    EXPECT_GT(result.max, 0.2); // a white dot on grey is plain to see

    // Nearest rank: the smallest value that 99 % of the pixels do not exceed.
    std::vector<float> sorted = result.errors;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(result.percentile99, sorted[size_t(std::ceil(0.99 * double(sorted.size()))) - 1]);
    EXPECT_GT(result.percentile99, 0.0);
}

TEST(Flip, EdgesRaiseTheErrorAboveTheColourDifference) {
    // A step that moved by two pixels: the colour term alone is blurred away by the CSF, the edge
    // detector sees the displacement.
    auto step = [](uint32_t at) {
        return makeImage(64, 16, {"R", "G", "B"},
                         [at](uint32_t x, uint32_t, size_t) { return x < at ? 0.2f : 0.8f; });
    };
    FlipResult result = computeFlip(step(34), step(32));
    EXPECT_GT(result.max, 0.3);
    EXPECT_GE(result.maxX, 28u);
    EXPECT_LE(result.maxX, 37u);
    EXPECT_EQ(result.errors[8 * 64 + 5], 0.0f); // far from the edge nothing differs
}

TEST(Flip, LinearImagesAreClampedToTheDisplayRange) {
    auto linear = [](float v) {
        return makeImage(
            8, 8, {"R", "G", "B"}, [v](uint32_t, uint32_t, size_t) { return v; },
            imagediff::Encoding::Linear);
    };
    EXPECT_EQ(computeFlip(linear(2.0f), linear(1.0f)).max, 0.0);
    // Linear 0.2140 is sRGB 0.5: the same colours as encoded images give the same FLIP.
    double expected = uniformFlip({0.5, 0.5, 0.5}, {1, 1, 1});
    expectUniform(computeFlip(linear(float(decodeSrgb(0.5))), linear(1.0f)), expected, kUniformTolerance);
}

TEST(Flip, GreyImagesUseTheirOneChannel) {
    Image a = makeImage(16, 16, {"Y"}, [](uint32_t, uint32_t, size_t) { return 0.3f; });
    Image b = makeImage(16, 16, {"Y"}, [](uint32_t, uint32_t, size_t) { return 0.4f; });
    expectUniform(computeFlip(a, b), uniformFlip({0.3, 0.3, 0.3}, {0.4, 0.4, 0.4}), kUniformTolerance);
}

} // namespace
} // namespace charcoal::testing
