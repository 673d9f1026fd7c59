#include "offline/imagediff/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace charcoal::imagediff {

namespace {

// The error of one sample pair, idiff's rules for non-finite values included.
double sampleError(float a, float b) {
    if (!std::isfinite(a) || !std::isfinite(b)) {
        if (std::isnan(a) == std::isnan(b) && std::isinf(a) == std::isinf(b)) return 0.0;
        return std::numeric_limits<double>::infinity();
    }
    // Subtracted in float, as idiff does: two pixels whose 8-bit values differ by the same steps give
    // errors that differ in the last bit of their rounding, and the worst pixel must be idiff's.
    return std::fabs(double(a - b));
}

} // namespace

const char* verdictName(Verdict verdict) {
    switch (verdict) {
    case Verdict::Pass:
        return "PASS";
    case Verdict::Warn:
        return "WARNING";
    case Verdict::Fail:
        return "FAILURE";
    }
    return "?";
}

NumericStats numericStats(const Image& actual, const Image& golden) {
    NumericStats stats;
    stats.pixels = uint64_t(actual.width) * actual.height;
    stats.channels = actual.channelCount();
    // Sums in batches of rows, as idiff does, so the total does not swamp each pixel's contribution.
    double total = 0, totalSquares = 0, peak = 1.0;
    size_t channels = stats.channels;
    for (uint32_t y = 0; y < actual.height; ++y) {
        double rowTotal = 0, rowSquares = 0;
        for (uint32_t x = 0; x < actual.width; ++x) {
            size_t base = (size_t(y) * actual.width + x) * channels;
            bool nonFinite = false;
            for (size_t c = 0; c < channels; ++c) {
                float a = actual.pixels[base + c], b = golden.pixels[base + c];
                double e = sampleError(a, b);
                if (std::isfinite(e)) {
                    rowTotal += e;
                    rowSquares += e * e;
                    peak = std::max({peak, double(a), double(b)});
                } else {
                    nonFinite = true;
                }
                // '!(e <= worst)' so that the first infinite error wins, as in idiff.
                if (!(e <= stats.worst.error)) {
                    stats.worst.error = e;
                    stats.worst.x = x;
                    stats.worst.y = y;
                    stats.worst.channel = int(c);
                }
            }
            stats.nonFinitePixels += nonFinite;
        }
        total += rowTotal;
        totalSquares += rowSquares;
    }
    double values = double(stats.pixels) * double(channels);
    stats.meanError = total / values;
    stats.rmsError = std::sqrt(totalSquares / values);
    stats.psnr = stats.rmsError == 0 ? std::numeric_limits<double>::infinity()
                                     : 20.0 * std::log10(peak / stats.rmsError);
    size_t base = (size_t(stats.worst.y) * actual.width + stats.worst.x) * channels;
    stats.worst.actual.assign(actual.pixels.begin() + long(base),
                              actual.pixels.begin() + long(base + channels));
    stats.worst.golden.assign(golden.pixels.begin() + long(base),
                              golden.pixels.begin() + long(base + channels));
    return stats;
}

std::vector<float> pixelErrors(const Image& actual, const Image& golden) {
    size_t channels = actual.channelCount();
    std::vector<float> errors(size_t(actual.width) * actual.height);
    for (size_t i = 0; i < errors.size(); ++i) {
        double worst = 0;
        for (size_t c = 0; c < channels; ++c)
            worst = std::max(worst,
                             sampleError(actual.pixels[i * channels + c], golden.pixels[i * channels + c]));
        errors[i] = float(worst);
    }
    return errors;
}

uint64_t countOver(std::span<const float> perPixel, double threshold) {
    uint64_t count = 0;
    for (float e : perPixel)
        count += !(double(e) <= threshold);
    return count;
}

ThresholdCounts countThresholds(std::span<const float> perPixel, const Thresholds& thresholds) {
    return {countOver(perPixel, thresholds.fail), countOver(perPixel, thresholds.warn)};
}

Verdict decide(const ThresholdCounts& counts, uint64_t pixels, uint64_t nonFinitePixels, double meanError,
               const Thresholds& thresholds, double maxError) {
    // A NaN or infinity where the golden has a value is a broken image, not a small difference: no
    // percentage allows it (the mean and RMS, over the finite samples, could not show it).
    if (nonFinitePixels > 0) return Verdict::Fail;
    if (double(counts.overFail) > thresholds.failPercent / 100.0 * double(pixels)) return Verdict::Fail;
    if (thresholds.failMean && !(meanError <= *thresholds.failMean)) return Verdict::Fail;
    if (thresholds.hardFail && !(maxError <= *thresholds.hardFail)) return Verdict::Fail;
    if (double(counts.overWarn) > thresholds.warnPercent / 100.0 * double(pixels)) return Verdict::Warn;
    if (thresholds.hardWarn && !(maxError <= *thresholds.hardWarn)) return Verdict::Warn;
    return Verdict::Pass;
}

} // namespace charcoal::imagediff
