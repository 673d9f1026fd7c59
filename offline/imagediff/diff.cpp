#include "offline/imagediff/diff.h"

#include "offline/imagediff/flip.h"
#include "offline/imagediff/heatmap.h"

namespace charcoal::imagediff {

DiffReport diffImages(const DiffOptions& options) {
    Image actual = loadImage(options.actual, options.channels);
    Image golden = loadImage(options.golden, options.channels);
    checkComparable(actual, options.actual, golden, options.golden);
    std::vector<float> perPixel;
    DiffReport report =
        compareImages(actual, options.actual.string(), golden, options.golden.string(), options, perPixel);
    if (options.heatMap) {
        writeHeatMap(*options.heatMap, perPixel, golden, options.thresholds);
        report.heatMap = options.heatMap->string();
    }
    return report;
}

DiffReport compareImages(const Image& actual, const std::string& actualName, const Image& golden,
                         const std::string& goldenName, const DiffOptions& options,
                         std::vector<float>& perPixel) {
    DiffReport report;
    report.actual = summarize(actualName, actual);
    report.golden = summarize(goldenName, golden);
    report.numeric = numericStats(actual, golden);
    report.metric = options.metric;
    report.thresholds = options.thresholds;

    if (options.metric == Metric::Flip) {
        double ppd = options.pixelsPerDegree > 0 ? options.pixelsPerDegree : defaultPixelsPerDegree();
        // The golden is FLIP's reference, the actual image its test image.
        FlipResult flip = computeFlip(actual, golden, ppd);
        report.flip = FlipSummary{flip.mean, flip.percentile99, flip.max, flip.maxX, flip.maxY, ppd};
        report.thresholdMean = flip.mean;
        perPixel = std::move(flip.errors);
    } else {
        report.thresholdMean = report.numeric.meanError;
        perPixel = pixelErrors(actual, golden);
    }
    report.counts = countThresholds(perPixel, options.thresholds);
    const double maxError = report.flip ? report.flip->max : report.numeric.worst.error;
    report.verdict = decide(report.counts, report.numeric.pixels, report.numeric.nonFinitePixels,
                            report.thresholdMean, options.thresholds, maxError);
    return report;
}

} // namespace charcoal::imagediff
