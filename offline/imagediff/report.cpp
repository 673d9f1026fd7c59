#include "offline/imagediff/report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace charcoal::imagediff {

namespace {

// idiff prints with {:g}: six significant digits.
std::string number(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string percent(uint64_t count, uint64_t total) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g%%", total ? 100.0 * double(count) / double(total) : 0.0);
    return text;
}

std::string values(const std::vector<float>& v) {
    std::string text;
    for (float x : v)
        text += (text.empty() ? "" : ", ") + number(x);
    return text;
}

std::string describe(const ImageSummary& image) {
    std::string channels;
    for (const std::string& c : image.channels)
        channels += (channels.empty() ? "" : ",") + c;
    return image.path + "  (" + image.format + ", " + std::to_string(image.width) + "x" +
           std::to_string(image.height) + ", " + channels + ")";
}

std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out += escaped;
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

// JSON has no inf or nan: those become null (PSNR of identical images, a NaN against a number).
std::string jsonNumber(double value) {
    if (!std::isfinite(value)) return "null";
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

std::string jsonArray(const std::vector<float>& v) {
    std::string text;
    for (float x : v)
        text += (text.empty() ? "" : ", ") + jsonNumber(x);
    return "[" + text + "]";
}

std::string jsonImage(const ImageSummary& image) {
    std::string channels;
    for (const std::string& c : image.channels)
        channels += (channels.empty() ? "" : ", ") + jsonString(c);
    return "{\"path\": " + jsonString(image.path) + ", \"format\": " + jsonString(image.format) +
           ", \"width\": " + std::to_string(image.width) + ", \"height\": " + std::to_string(image.height) +
           ", \"channels\": [" + channels + "]}";
}

std::string jsonDriver(const std::optional<DriverSummary>& driver) {
    if (!driver) return "null";
    return "{\"device\": " + jsonString(driver->device) + ", \"name\": " + jsonString(driver->driverName) +
           ", \"version\": " + jsonString(driver->driverInfo) +
           ", \"vulkan\": " + jsonString(driver->vulkan) + "}";
}

const char* metricName(Metric metric) {
    return metric == Metric::Flip ? "flip" : "numeric";
}

} // namespace

ImageSummary summarize(const std::string& path, const Image& image) {
    return {path, image.format, image.width, image.height, image.channels};
}

std::string formatText(const DiffReport& r) {
    const NumericStats& n = r.numeric;
    const std::vector<std::string>& channels = r.golden.channels;
    std::ostringstream out;
    out << "charcoal diff: " << verdictName(r.verdict) << "\n";
    out << "  actual          " << describe(r.actual) << "\n";
    out << "  golden          " << describe(r.golden) << "\n";
    const char* finiteOnly = n.nonFinitePixels > 0 ? " (over the finite samples)" : "";
    out << "  mean error      " << number(n.meanError) << finiteOnly << "\n";
    out << "  RMS error       " << number(n.rmsError) << finiteOnly << "\n";
    out << "  peak SNR        " << number(n.psnr) << " dB" << finiteOnly << "\n";
    if (n.nonFinitePixels > 0)
        out << "  non-finite      " << n.nonFinitePixels << " pixels ("
            << percent(n.nonFinitePixels, n.pixels)
            << ") with a NaN or infinity in one image only: a failure, whatever the thresholds\n";
    out << "  max error       " << number(n.worst.error);
    if (n.worst.error != 0)
        out << " at (" << n.worst.x << ", " << n.worst.y << ") channel " << channels[size_t(n.worst.channel)]
            << ": actual " << values(n.worst.actual) << " vs golden " << values(n.worst.golden);
    out << "\n";
    if (r.flip)
        out << "  FLIP            mean " << number(r.flip->mean) << ", 99th percentile "
            << number(r.flip->percentile99) << ", max " << number(r.flip->max) << " at (" << r.flip->maxX
            << ", " << r.flip->maxY << "); " << number(r.flip->pixelsPerDegree) << " pixels per degree\n";
    const char* per = r.metric == Metric::Flip ? "FLIP" : "error";
    out << "  over fail       " << r.counts.overFail << " pixels (" << percent(r.counts.overFail, n.pixels)
        << ") with " << per << " > " << number(r.thresholds.fail) << "; allowed "
        << number(r.thresholds.failPercent) << "%\n";
    out << "  over warn       " << r.counts.overWarn << " pixels (" << percent(r.counts.overWarn, n.pixels)
        << ") with " << per << " > " << number(r.thresholds.warn) << "; allowed "
        << number(r.thresholds.warnPercent) << "%\n";
    if (r.thresholds.failMean)
        out << "  mean " << per << (r.metric == Metric::Flip ? "      " : "     ") << number(r.thresholdMean)
            << "; fails above " << number(*r.thresholds.failMean) << "\n";
    const double maxError = r.flip ? r.flip->max : n.worst.error;
    if (r.thresholds.hardFail)
        out << "  hard fail       max " << per << " " << number(maxError) << "; fails above "
            << number(*r.thresholds.hardFail) << "\n";
    if (r.thresholds.hardWarn)
        out << "  hard warn       max " << per << " " << number(maxError) << "; warns above "
            << number(*r.thresholds.hardWarn) << "\n";
    if (r.heatMap) out << "  heat map        " << *r.heatMap << "\n";
    if (r.driver)
        out << "  driver          " << r.driver->driverName << " " << r.driver->driverInfo << " on "
            << r.driver->device << ", Vulkan " << r.driver->vulkan << "\n";
    else
        out << "  driver          none (" << r.noDriverReason << ")\n";
    return out.str();
}

std::string formatJson(const DiffReport& r) {
    const NumericStats& n = r.numeric;
    const Thresholds& t = r.thresholds;
    double pixels = double(n.pixels);
    std::ostringstream out;
    out << "{\n";
    out << "  \"verdict\": " << jsonString(verdictName(r.verdict)) << ",\n";
    out << "  \"exit_code\": " << int(r.verdict) << ",\n";
    out << "  \"actual\": " << jsonImage(r.actual) << ",\n";
    out << "  \"golden\": " << jsonImage(r.golden) << ",\n";
    out << "  \"metric\": " << jsonString(metricName(r.metric)) << ",\n";
    out << "  \"pixels\": " << n.pixels << ",\n";
    out << "  \"mean_error\": " << jsonNumber(n.meanError) << ",\n";
    out << "  \"rms_error\": " << jsonNumber(n.rmsError) << ",\n";
    out << "  \"psnr\": " << jsonNumber(n.psnr) << ",\n";
    out << "  \"max_error\": " << jsonNumber(n.worst.error) << ",\n";
    out << "  \"non_finite_pixels\": " << n.nonFinitePixels << ",\n";
    out << "  \"worst_pixel\": {\"x\": " << n.worst.x << ", \"y\": " << n.worst.y
        << ", \"channel\": " << jsonString(r.golden.channels[size_t(n.worst.channel)])
        << ", \"actual\": " << jsonArray(n.worst.actual) << ", \"golden\": " << jsonArray(n.worst.golden)
        << "},\n";
    out << "  \"thresholds\": {\"fail\": " << jsonNumber(t.fail)
        << ", \"fail_percent\": " << jsonNumber(t.failPercent) << ", \"warn\": " << jsonNumber(t.warn)
        << ", \"warn_percent\": " << jsonNumber(t.warnPercent)
        << ", \"fail_mean\": " << (t.failMean ? jsonNumber(*t.failMean) : "null")
        << ", \"hard_fail\": " << (t.hardFail ? jsonNumber(*t.hardFail) : "null")
        << ", \"hard_warn\": " << (t.hardWarn ? jsonNumber(*t.hardWarn) : "null") << "},\n";
    out << "  \"pixels_over_fail\": " << r.counts.overFail << ",\n";
    out << "  \"fraction_over_fail\": " << jsonNumber(double(r.counts.overFail) / pixels) << ",\n";
    out << "  \"pixels_over_warn\": " << r.counts.overWarn << ",\n";
    out << "  \"fraction_over_warn\": " << jsonNumber(double(r.counts.overWarn) / pixels) << ",\n";
    out << "  \"threshold_mean\": " << jsonNumber(r.thresholdMean) << ",\n";
    if (r.flip)
        out << "  \"flip\": {\"mean\": " << jsonNumber(r.flip->mean)
            << ", \"p99\": " << jsonNumber(r.flip->percentile99) << ", \"max\": " << jsonNumber(r.flip->max)
            << ", \"max_x\": " << r.flip->maxX << ", \"max_y\": " << r.flip->maxY
            << ", \"pixels_per_degree\": " << jsonNumber(r.flip->pixelsPerDegree) << "},\n";
    else
        out << "  \"flip\": null,\n";
    out << "  \"heat_map\": " << (r.heatMap ? jsonString(*r.heatMap) : "null") << ",\n";
    out << "  \"driver\": " << jsonDriver(r.driver) << "\n";
    out << "}\n";
    return out.str();
}

std::string formatJsonError(int exitCode, const std::string& message,
                            const std::optional<DriverSummary>& driver) {
    return "{\n  \"verdict\": \"ERROR\",\n  \"exit_code\": " + std::to_string(exitCode) +
           ",\n  \"error\": " + jsonString(message) + ",\n  \"driver\": " + jsonDriver(driver) + "\n}\n";
}

} // namespace charcoal::imagediff
