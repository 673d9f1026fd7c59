// offline/imagediff/diff.h — one comparison from files to verdict: what `charcoal diff` and the tests run.
#pragma once

#include "offline/imagediff/report.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::imagediff {

struct DiffOptions {
    std::filesystem::path actual, golden;
    std::vector<std::string> channels; // empty: R, G, B, A where present (offline/imagediff/image.h)
    Metric metric = Metric::Numeric;   // the per-pixel error the thresholds apply to
    double pixelsPerDegree = 0;        // FLIP's observer; 0: its default (67.02)
    Thresholds thresholds;
    std::optional<std::filesystem::path> heatMap; // write the heat map here (PNG)
};

// Loads both images, checks they are comparable, computes the numeric statistics (always) and FLIP
// (with Metric::Flip), applies the thresholds and writes the heat map. The driver fields are left empty.
// Throws ImagesNotComparable on a size, channel or encoding mismatch, charcoal::Error when a file cannot
// be read or the heat map cannot be written.
DiffReport diffImages(const DiffOptions& options);
// diffImages of two images already loaded and checked comparable (the Python module's arrays), named in the
// report by `actualName` and `goldenName`; options' paths and heat map are not used. Each pixel's error
// (numeric or FLIP, the one the thresholds were applied to) goes to `perPixel`, for heatMap.
DiffReport compareImages(const Image& actual, const std::string& actualName, const Image& golden,
                         const std::string& goldenName, const DiffOptions& options,
                         std::vector<float>& perPixel);

} // namespace charcoal::imagediff
