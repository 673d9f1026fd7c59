// offline/imagediff/report.h — what `charcoal diff` found, as one readable block or as JSON (for CI tooling).
#pragma once

#include "offline/imagediff/metrics.h"

#include <optional>
#include <string>

namespace charcoal::imagediff {

enum class Metric { Numeric, Flip };

struct ImageSummary {
    std::string path, format;
    uint32_t width = 0, height = 0;
    std::vector<std::string> channels;
};
ImageSummary summarize(const std::string& path, const Image& image);

struct FlipSummary {
    double mean = 0, percentile99 = 0, max = 0;
    uint32_t maxX = 0, maxY = 0;
    double pixelsPerDegree = 0;
};

// The Vulkan driver that renders on this machine, so a failing golden can be traced to a driver change.
struct DriverSummary {
    std::string device;     // "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driverName; // "llvmpipe"
    std::string driverInfo; // "Mesa 22.3.6 (LLVM 15.0.6)"
    std::string vulkan;     // "1.3.230"
};

struct DiffReport {
    ImageSummary actual, golden;
    NumericStats numeric;
    std::optional<FlipSummary> flip; // computed with --metric flip
    Metric metric = Metric::Numeric; // which per-pixel error the thresholds were applied to
    Thresholds thresholds;
    ThresholdCounts counts;
    double thresholdMean = 0; // the mean that --fail-mean was compared with (numeric or FLIP)
    Verdict verdict = Verdict::Pass;
    std::optional<std::string> heatMap;
    std::optional<DriverSummary> driver; // empty: no Vulkan driver here
    std::string noDriverReason;
};

std::string formatText(const DiffReport& report);
std::string formatJson(const DiffReport& report);
// When no comparison could be made: {"verdict": "ERROR", "exit_code": N, "error": "...", "driver": ...}.
std::string formatJsonError(int exitCode, const std::string& message,
                            const std::optional<DriverSummary>& driver);

} // namespace charcoal::imagediff
