// charcoal diff's numbers on constructed pairs whose answers are known exactly.
#include "cli_runner.h"
#include "image_test_helpers.h"

#include "charcoal/error.h"
#include "error_message.h"
#include "offline/imagediff/diff.h"
#include "offline/imagediff/heatmap.h"
#include "offline/imagediff/metrics.h"
#include "offline/io/png.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace charcoal::testing {
namespace {

using imagediff::Image;
using imagediff::Verdict;

constexpr uint32_t kWidth = 8, kHeight = 6;

Image pattern() {
    return makeImage(kWidth, kHeight, {"R", "G", "B", "A"}, [](uint32_t x, uint32_t y, size_t c) {
        return c == 3 ? 1.0f : float(patternPixel(x, y)[c] % 200) / 255.0f; // headroom for offsets
    });
}

Verdict verdictOf(const Image& actual, const Image& golden, const imagediff::Thresholds& thresholds) {
    imagediff::NumericStats stats = imagediff::numericStats(actual, golden);
    std::vector<float> errors = imagediff::pixelErrors(actual, golden);
    return imagediff::decide(imagediff::countThresholds(errors, thresholds), stats.pixels,
                             stats.nonFinitePixels, stats.meanError, thresholds);
}

TEST(ImageDiff, IdenticalImagesHaveZeroErrorAndInfinitePsnr) {
    Image a = pattern();
    imagediff::NumericStats stats = imagediff::numericStats(a, a);
    EXPECT_EQ(stats.meanError, 0.0);
    EXPECT_EQ(stats.rmsError, 0.0);
    EXPECT_EQ(stats.worst.error, 0.0);
    EXPECT_TRUE(std::isinf(stats.psnr));
    EXPECT_EQ(imagediff::countOver(imagediff::pixelErrors(a, a), 0.0), 0u);
    EXPECT_EQ(verdictOf(a, a, {}), Verdict::Pass);
}

TEST(ImageDiff, OnePixelChangedGivesExactMaxFractionAndPosition) {
    Image golden = pattern(), actual = pattern();
    const uint32_t x = 5, y = 3;
    const float delta = 40.0f / 255.0f;
    actual.pixels[(y * kWidth + x) * 4 + 1] += delta;
    imagediff::NumericStats stats = imagediff::numericStats(actual, golden);
    EXPECT_NEAR(stats.worst.error, delta, 1e-7);
    EXPECT_EQ(stats.worst.x, x);
    EXPECT_EQ(stats.worst.y, y);
    EXPECT_EQ(stats.worst.channel, 1);
    EXPECT_FLOAT_EQ(stats.worst.actual[1], golden.at(x, y, 1) + delta);
    EXPECT_FLOAT_EQ(stats.worst.golden[1], golden.at(x, y, 1));
    double values = kWidth * kHeight * 4.0;
    EXPECT_NEAR(stats.meanError, delta / values, 1e-8);
    EXPECT_NEAR(stats.rmsError, delta / std::sqrt(values), 1e-8);
    EXPECT_EQ(imagediff::countOver(imagediff::pixelErrors(actual, golden), 1e-6), 1u);

    // One pixel of 48 is 2.083 %: idiff fails only when *more* than P percent are over.
    imagediff::Thresholds allowOne;
    allowOne.failPercent = 100.0 / 48.0 + 1e-9;
    EXPECT_EQ(verdictOf(actual, golden, {}), Verdict::Fail);
    EXPECT_EQ(verdictOf(actual, golden, allowOne), Verdict::Warn); // still over the default --warn
    allowOne.warnPercent = allowOne.failPercent;
    EXPECT_EQ(verdictOf(actual, golden, allowOne), Verdict::Pass);
    imagediff::Thresholds justUnder = allowOne;
    justUnder.failPercent = 2.0;
    EXPECT_EQ(verdictOf(actual, golden, justUnder), Verdict::Fail);
    imagediff::Thresholds looseFail;
    looseFail.fail = delta + 1e-4; // the pixel is under --fail but over --warn
    EXPECT_EQ(verdictOf(actual, golden, looseFail), Verdict::Warn);
}

TEST(ImageDiff, ConstantOffsetGivesExactMeanRmseAndPsnr) {
    Image golden = pattern(), actual = pattern();
    const double offset = 10.0 / 255.0;
    for (size_t i = 0; i < actual.pixels.size(); ++i)
        if (i % 4 != 3) actual.pixels[i] = float(actual.pixels[i] + offset);
    imagediff::NumericStats stats = imagediff::numericStats(actual, golden);
    // Three of four channels are off by `offset`, alpha is equal.
    EXPECT_NEAR(stats.meanError, offset * 0.75, 1e-7);
    double rmse = offset * std::sqrt(0.75);
    EXPECT_NEAR(stats.rmsError, rmse, 1e-7);
    EXPECT_NEAR(stats.psnr, 20.0 * std::log10(1.0 / rmse), 1e-4); // peak 1: every value is <= 1
    EXPECT_NEAR(stats.worst.error, offset, 1e-7);
    imagediff::Thresholds meanGate;
    meanGate.fail = 1.0;
    meanGate.warnPercent = 100;
    meanGate.failMean = offset * 0.75 + 1e-4;
    EXPECT_EQ(verdictOf(actual, golden, meanGate), Verdict::Pass);
    meanGate.failMean = offset * 0.75 - 1e-4;
    EXPECT_EQ(verdictOf(actual, golden, meanGate), Verdict::Fail);
}

TEST(ImageDiff, NonFiniteValuesFollowIdiff) {
    Image a = makeImage(2, 1, {"Y"}, [](uint32_t x, uint32_t, size_t) {
        return x == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.5f;
    });
    EXPECT_EQ(imagediff::numericStats(a, a).worst.error, 0.0); // NaN matches NaN
    Image b = makeImage(2, 1, {"Y"}, [](uint32_t, uint32_t, size_t) { return 0.5f; });
    imagediff::NumericStats stats = imagediff::numericStats(a, b);
    EXPECT_TRUE(std::isinf(stats.worst.error));
    EXPECT_EQ(stats.worst.x, 0u);
    EXPECT_EQ(stats.nonFinitePixels, 1u);
    EXPECT_EQ(imagediff::numericStats(a, a).nonFinitePixels, 0u);
}

// A NaN where the golden has a value fails whatever the thresholds allow: an all-NaN image against a real
// one once passed with every pixel allowed to fail, its mean error 0 over no finite sample.
TEST(ImageDiff, ANonFinitePixelFailsWhateverTheThresholdsAllow) {
    Image nan = makeImage(4, 4, {"R", "G", "B"},
                          [](uint32_t, uint32_t, size_t) { return std::numeric_limits<float>::quiet_NaN(); });
    Image real = makeImage(4, 4, {"R", "G", "B"}, [](uint32_t, uint32_t, size_t) { return 0.5f; });
    imagediff::Thresholds everything;
    everything.failPercent = 100;
    everything.warnPercent = 100;
    everything.failMean = 0.001;
    EXPECT_EQ(verdictOf(nan, real, everything), Verdict::Fail);
    EXPECT_EQ(verdictOf(real, nan, everything), Verdict::Fail);
    EXPECT_EQ(imagediff::numericStats(nan, real).nonFinitePixels, 16u);
    EXPECT_EQ(verdictOf(nan, nan, imagediff::Thresholds{}), Verdict::Pass); // NaN matches NaN
}

class ImageFiles : public ::testing::Test {
protected:
    TempDir dir;
};

TEST_F(ImageFiles, PngSamplesAreScaledToUnitRangeWithAlphaAssociated) {
    writeRgba8(dir / "a.png", 2, 1, [](uint32_t x, uint32_t) {
        return x == 0 ? Pixel8{200, 100, 50, 128} : Pixel8{10, 20, 30, 0};
    });
    Image image = imagediff::loadImage(dir / "a.png");
    EXPECT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(image.format, "8-bit PNG");
    // floor(200 * 128 / 255) = 100: OpenImageIO's integer association.
    EXPECT_FLOAT_EQ(image.at(0, 0, 0), 100.0f / 255.0f);
    EXPECT_FLOAT_EQ(image.at(0, 0, 3), 128.0f / 255.0f);
    // Colour under zero alpha is no difference at all.
    writeRgba8(dir / "b.png", 2, 1, [](uint32_t x, uint32_t) {
        return x == 0 ? Pixel8{200, 100, 50, 128} : Pixel8{250, 240, 230, 0};
    });
    EXPECT_EQ(imagediff::numericStats(image, imagediff::loadImage(dir / "b.png")).worst.error, 0.0);
}

TEST_F(ImageFiles, SixteenBitPngResolvesOneStepIn65535) {
    io::ImageRgba16 a{1, 1, {1000, 2000, 3000, 65535}}, b{1, 1, {1001, 2000, 3000, 65535}};
    io::writePng16(dir / "a.png", a);
    io::writePng16(dir / "b.png", b);
    Image ia = imagediff::loadImage(dir / "a.png"), ib = imagediff::loadImage(dir / "b.png");
    EXPECT_EQ(ia.format, "16-bit PNG");
    EXPECT_NEAR(imagediff::numericStats(ia, ib).worst.error, 1.0 / 65535.0, 1e-9);
}

TEST_F(ImageFiles, ExrChannelsAreChosenByName) {
    std::vector<std::string> names{"ViewLayer.Combined.B", "ViewLayer.Combined.G", "ViewLayer.Combined.R",
                                   "Z"};
    writeExr(dir / "layers.exr", 4, 2, names, false,
             [](uint32_t x, uint32_t, size_t c) { return float(x * 10 + c); });
    Image all = imagediff::loadImage(dir / "layers.exr"); // no R, G, B: every channel, in file order
    EXPECT_EQ(all.channels, names);
    EXPECT_EQ(all.format, "float EXR");
    Image rgb = imagediff::loadImage(dir / "layers.exr", {"ViewLayer.Combined.R", "ViewLayer.Combined.G"});
    EXPECT_EQ(rgb.channelCount(), 2u);
    EXPECT_EQ(rgb.at(3, 1, 0), 32.0f); // x 3, file channel 2
    std::string message = errorOf([&] { imagediff::loadImage(dir / "layers.exr", {"R"}); });
    EXPECT_NE(message.find("no channel 'R'"), std::string::npos) << message;
    EXPECT_NE(message.find("ViewLayer.Combined.R"), std::string::npos) << message;
}

TEST_F(ImageFiles, HalfExrIsReadAsLinear) {
    writeExr(dir / "h.exr", 2, 2, {"A", "B", "G", "R"}, true,
             [](uint32_t, uint32_t, size_t) { return 0.25f; });
    Image image = imagediff::loadImage(dir / "h.exr");
    EXPECT_EQ(image.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(image.encoding, imagediff::Encoding::Linear);
    EXPECT_EQ(image.format, "half EXR");
    EXPECT_EQ(image.at(1, 1, 2), 0.25f);
}

TEST_F(ImageFiles, SizeMismatchNamesBothImagesAndSizes) {
    writeRgba8(dir / "wide.png", 8, 6, patternPixel);
    writeRgba8(dir / "tall.png", 6, 8, patternPixel);
    imagediff::DiffOptions options{dir / "wide.png", dir / "tall.png"};
    try {
        imagediff::diffImages(options);
        FAIL() << "expected ImagesNotComparable";
    } catch (const imagediff::ImagesNotComparable& e) {
        std::string message = e.what();
        for (const char* part : {"wide.png' is 8x6", "tall.png' is 6x8", "size mismatch"})
            EXPECT_NE(message.find(part), std::string::npos) << message;
    }
}

TEST_F(ImageFiles, ChannelMismatchNamesBothImagesAndChannels) {
    writeRgba8(dir / "rgba.png", 4, 4, patternPixel);
    writeRgb8(dir / "rgb.png", 4, 4, patternPixel);
    writeGray8(dir / "gray.png", 4, 4, [](uint32_t x, uint32_t) { return uint8_t(x); });
    EXPECT_EQ(imagediff::loadImage(dir / "gray.png").channels, std::vector<std::string>{"Y"});
    try {
        imagediff::diffImages({dir / "rgb.png", dir / "rgba.png"});
        FAIL() << "expected ImagesNotComparable";
    } catch (const imagediff::ImagesNotComparable& e) {
        std::string message = e.what();
        for (const char* part : {"rgb.png' is R,G,B,", "rgba.png' is R,G,B,A", "channel mismatch"})
            EXPECT_NE(message.find(part), std::string::npos) << message;
    }
    // Comparing the common channels works: the RGB file is the RGBA one without its (opaque) alpha.
    imagediff::DiffOptions common{dir / "rgb.png", dir / "rgba.png", {"R", "G", "B"}};
    EXPECT_EQ(imagediff::diffImages(common).verdict, Verdict::Pass);
}

TEST_F(ImageFiles, PngAgainstExrIsAnEncodingMismatch) {
    writeRgba8(dir / "a.png", 2, 2, patternPixel);
    writeExr(dir / "a.exr", 2, 2, {"A", "B", "G", "R"}, true,
             [](uint32_t, uint32_t, size_t) { return 0.5f; });
    EXPECT_THROW(imagediff::diffImages({dir / "a.png", dir / "a.exr"}), imagediff::ImagesNotComparable);
}

TEST_F(ImageFiles, CorruptMissingAndForeignFilesAreNamedErrors) {
    writeRgba8(dir / "good.png", 16, 16, patternPixel);
    std::string bytes = readFile(dir / "good.png");
    writeFile(dir / "truncated.png", bytes.substr(0, bytes.size() / 2));
    writeFile(dir / "text.png", "this is not an image");
    std::string truncated = errorOf([&] { imagediff::loadImage(dir / "truncated.png"); });
    EXPECT_NE(truncated.find("truncated.png"), std::string::npos) << truncated;
    std::string text = errorOf([&] { imagediff::loadImage(dir / "text.png"); });
    EXPECT_NE(text.find("neither a PNG nor an OpenEXR"), std::string::npos) << text;
    std::string missing = errorOf([&] { imagediff::loadImage(dir / "missing.png"); });
    EXPECT_NE(missing.find("missing.png"), std::string::npos) << missing;
    writeFile(dir / "truncated.exr", "\x76\x2f\x31\x01garbage");
    std::string exr = errorOf([&] { imagediff::loadImage(dir / "truncated.exr"); });
    EXPECT_NE(exr.find("truncated.exr"), std::string::npos) << exr;
}

TEST(HeatMap, ColoursFollowTheLegend) {
    imagediff::Thresholds t;
    t.warn = 0.01;
    t.fail = 0.1;
    using Rgb = std::array<uint8_t, 3>;
    EXPECT_EQ(imagediff::heatColor(0.0f, t, 1.0f), (Rgb{64, 64, 64}));     // equal: a quarter of the golden
    EXPECT_EQ(imagediff::heatColor(0.005f, t, 1.0f), (Rgb{60, 110, 255})); // under --warn: blue
    EXPECT_EQ(imagediff::heatColor(0.05f, t, 1.0f), (Rgb{255, 200, 0}));   // over --warn: yellow
    Rgb justOver = imagediff::heatColor(0.11f, t, 1.0f), quarter = imagediff::heatColor(0.25f, t, 1.0f);
    EXPECT_EQ(justOver[1], 0);
    EXPECT_GT(justOver[0], 200); // red, darker than at 0.25
    EXPECT_EQ(quarter, (Rgb{255, 0, 0}));
    EXPECT_EQ(imagediff::heatColor(1.0f, t, 1.0f), (Rgb{255, 255, 255}));
    EXPECT_EQ(imagediff::heatColor(std::numeric_limits<float>::quiet_NaN(), t, 1.0f), (Rgb{255, 255, 255}));
}

TEST_F(ImageFiles, HeatMapMarksTheChangedPixelOnly) {
    writeRgba8(dir / "golden.png", 4, 3, [](uint32_t, uint32_t) { return Pixel8{255, 255, 255, 255}; });
    writeRgba8(dir / "actual.png", 4, 3, [](uint32_t x, uint32_t y) {
        return x == 2 && y == 1 ? Pixel8{0, 255, 255, 255} : Pixel8{255, 255, 255, 255};
    });
    imagediff::DiffOptions options{dir / "actual.png", dir / "golden.png"};
    options.heatMap = dir / "diff.png";
    imagediff::DiffReport report = imagediff::diffImages(options);
    EXPECT_EQ(report.counts.overFail, 1u);
    io::ImageRgba8 heat = io::readPng(dir / "diff.png");
    for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            const uint8_t* p = &heat.pixels[(y * 4 + x) * 4];
            if (x == 2 && y == 1)
                EXPECT_EQ((std::array<uint8_t, 3>{p[0], p[1], p[2]}),
                          (std::array<uint8_t, 3>{255, 255, 255}));
            else
                EXPECT_EQ((std::array<uint8_t, 3>{p[0], p[1], p[2]}), (std::array<uint8_t, 3>{64, 64, 64}));
        }
}

} // namespace
} // namespace charcoal::testing
