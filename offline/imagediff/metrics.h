// offline/imagediff/metrics.h — numeric differences between two images and the pass/warn/fail verdict.
//
// Definitions follow OpenImageIO's idiff (ImageBufAlgo::compare) so the figures agree with it:
//   error of a sample  e = |actual - golden| per channel, values as loaded (offline/imagediff/image.h)
//   mean               sum(e) / (pixels * channels)
//   RMSE               sqrt(sum(e^2) / (pixels * channels))
//   PSNR               20 log10(peak / RMSE), peak = max(1, largest sample of either image); inf if equal
//   max                the largest e, with its pixel, channel and both pixels' values
//   over T             the number of pixels with e > T in any channel
// NaN matches NaN and Inf matches Inf; any other non-finite mismatch is an infinite error.
// Verdict, as idiff: fail when more than failPercent % of the pixels are over `fail` (or, with failMean
// set, when the mean error exceeds it); else warn when more than warnPercent % are over `warn`; else pass.
#pragma once

#include "offline/imagediff/image.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace charcoal::imagediff {

struct Thresholds {
    double fail = 1e-6;             // per-pixel error above which a pixel fails (idiff -fail)
    double failPercent = 0;         // percentage of failing pixels allowed (idiff -failpercent)
    double warn = 1e-6;             // per-pixel error above which a pixel warns (idiff -warn)
    double warnPercent = 0;         // percentage of warning pixels allowed (idiff -warnpercent)
    std::optional<double> failMean; // fail when the mean error exceeds this
    std::optional<double> hardFail; // fail when any one pixel's error exceeds this (idiff -hardfail)
    std::optional<double> hardWarn; // warn when any one pixel's error exceeds this (idiff -hardwarn)
};

enum class Verdict { Pass = 0, Warn = 1, Fail = 2 };
const char* verdictName(Verdict verdict); // "PASS", "WARNING", "FAILURE" (idiff's words)

struct WorstPixel {
    double error = 0;
    uint32_t x = 0, y = 0;
    int channel = 0;                   // index into the images' channels
    std::vector<float> actual, golden; // every channel of that pixel
};

struct NumericStats {
    uint64_t pixels = 0;
    size_t channels = 0;
    // Over the finite samples; a NaN or infinity in one image where the other has none (not the same
    // NaN or the same infinity) makes its pixel non-finite, which fails whatever the thresholds allow.
    double meanError = 0, rmsError = 0, psnr = 0;
    uint64_t nonFinitePixels = 0;
    WorstPixel worst;
};

// Per-channel statistics of two comparable images (checkComparable first).
NumericStats numericStats(const Image& actual, const Image& golden);

// Largest per-channel error of every pixel: what thresholds and the heat map look at.
std::vector<float> pixelErrors(const Image& actual, const Image& golden);

// Pixels whose value is over `threshold` (NaN counts as over).
uint64_t countOver(std::span<const float> perPixel, double threshold);

struct ThresholdCounts {
    uint64_t overFail = 0, overWarn = 0;
};
ThresholdCounts countThresholds(std::span<const float> perPixel, const Thresholds& thresholds);

// `maxError`: the largest per-pixel error, for the hard limits.
// Fail for any non-finite pixel (NumericStats::nonFinitePixels), then the thresholds in idiff's order.
Verdict decide(const ThresholdCounts& counts, uint64_t pixels, uint64_t nonFinitePixels, double meanError,
               const Thresholds& thresholds, double maxError = 0);

} // namespace charcoal::imagediff
