#include "offline/imagediff/heatmap.h"

#include "charcoal/error.h"
#include "offline/io/atomic_file.h"
#include "offline/io/file_names.h"
#include "offline/io/png.h"

#include <algorithm>
#include <cmath>

namespace charcoal::imagediff {

namespace {

uint8_t byte(double v) {
    return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

// The golden's brightness, only to show where things are; the encoding does not matter for that.
float luminance(const Image& image, size_t pixel) {
    const float* p = &image.pixels[pixel * image.channelCount()];
    int r = image.channelIndex("R"), g = image.channelIndex("G"), b = image.channelIndex("B");
    float value = 0;
    if (r >= 0 && g >= 0 && b >= 0)
        value = 0.2126f * p[r] + 0.7152f * p[g] + 0.0722f * p[b];
    else
        value = p[std::max(image.channelIndex("Y"), 0)];
    return std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 0.0f;
}

} // namespace

std::array<uint8_t, 3> heatColor(float error, const Thresholds& thresholds, float context) {
    double e = error;
    if (!(e <= thresholds.fail)) {
        // Dark red just over the threshold, pure red at 0.25, white at 1: sqrt spreads the small errors
        // that matter most for goldens over most of the ramp.
        double t = std::isfinite(e) ? std::sqrt(std::clamp(e, 0.0, 1.0)) : 1.0;
        if (t < 0.5) return {byte(0.5 + t), 0, 0};
        double w = (t - 0.5) * 2.0;
        return {255, byte(w), byte(w)};
    }
    if (e > thresholds.warn) return {255, 200, 0};
    if (e > 0) return {60, 110, 255};
    uint8_t grey = byte(0.25 * context);
    return {grey, grey, grey};
}

std::vector<uint8_t> heatMap(std::span<const float> errors, const Image& golden,
                             const Thresholds& thresholds) {
    std::vector<uint8_t> rgba(errors.size() * 4);
    for (size_t i = 0; i < errors.size(); ++i) {
        std::array<uint8_t, 3> c = heatColor(errors[i], thresholds, luminance(golden, i));
        rgba[i * 4 + 0] = c[0];
        rgba[i * 4 + 1] = c[1];
        rgba[i * 4 + 2] = c[2];
        rgba[i * 4 + 3] = 255;
    }
    return rgba;
}

void writeHeatMap(const std::filesystem::path& path, std::span<const float> errors, const Image& golden,
                  const Thresholds& thresholds) {
    if (io::lowercaseExtension(path) != ".png")
        throw Error("--diff '" + path.string() +
                    "': the heat map is written as PNG, so the name must end in .png");
    io::checkOutputWritable(path);
    io::ImageRgba8 image{golden.width, golden.height, heatMap(errors, golden, thresholds)};
    io::writeAtomically(path, [&](const std::filesystem::path& temp) { io::writePng(temp, image); });
}

} // namespace charcoal::imagediff
