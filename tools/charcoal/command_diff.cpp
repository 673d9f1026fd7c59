// charcoal diff ACTUAL GOLDEN: compares two images for CI, with idiff's thresholds and exit codes.
#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"
#include "offline/imagediff/diff.h"
#include "offline/io/atomic_file.h"
#include "offline/io/file_names.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

namespace charcoal::tools {

namespace {

// diff's own exit codes: a verdict is not an error, and errors must never read as a verdict.
enum DiffExit : int {
    kDiffPass = 0,
    kDiffWarn = 1,
    kDiffFail = 2,
    kDiffNotComparable = 3, // size, channel or encoding mismatch
    kDiffFileError = 4,     // an input cannot be read, or the heat map cannot be written
};
static_assert(int(imagediff::Verdict::Pass) == kDiffPass && int(imagediff::Verdict::Warn) == kDiffWarn &&
              int(imagediff::Verdict::Fail) == kDiffFail);

struct DiffCommandOptions {
    std::string actual, golden, heatMap, metric = "numeric", channels;
    double pixelsPerDegree = 0;
    imagediff::Thresholds thresholds;
    double failMean = -1, hardFail = -1, hardWarn = -1;
    bool json = false;
    bool quiet = false;
    bool verbose = false;
};

// idiff's single-dash spellings that CLI11 would read as clusters of one-letter flags, and ours for each;
// null where charcoal diff has no equivalent (refused by name rather than misread). idiff's -o, -q and -v
// are one letter: they are plain short flags below.
struct IdiffSpelling {
    const char* idiff;
    const char* ours;
};
constexpr IdiffSpelling kIdiffSpellings[] = {
    {"-fail", "--fail"},
    {"-failpercent", "--fail-percent"},
    {"-warn", "--warn"},
    {"-warnpercent", "--warn-percent"},
    {"-hardfail", "--hard-fail"},
    {"-hardwarn", "--hard-warn"},
    {"-failrelative", nullptr},
    {"-warnrelative", nullptr},
    {"-allowfailures", nullptr},
    {"-od", nullptr},
    {"-abs", nullptr},
    {"-scale", nullptr},
    {"-a", nullptr},
    {"-p", nullptr},
};

// CLI11's own range checks print the whole double range in their message; these say what is expected.
CLI::Validator numberIn(double low, double high, const std::string& what) {
    return CLI::Validator(
        [low, high, what](std::string& text) -> std::string {
            char* end = nullptr;
            double value = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(value) || value < low || value > high)
                return "'" + text + "' is not " + what;
            return {};
        },
        "", what);
}

std::string vulkanVersion(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

// The device `charcoal render` would use here ($CHARCOAL_DEVICE, else the preferred one). Never fails:
// comparing images needs no GPU, so a machine without Vulkan gets a reason instead.
std::optional<imagediff::DriverSummary> findDriver(std::string* reason) {
    try {
        std::vector<offline::PhysicalDeviceInfo> devices = offline::listPhysicalDevices();
        std::optional<uint32_t> chosen = offline::preferredDevice(devices);
        if (const char* env = std::getenv("CHARCOAL_DEVICE"); env && *env) {
            char* end = nullptr;
            unsigned long index = std::strtoul(env, &end, 10);
            if (*end == '\0' && index < devices.size()) chosen = uint32_t(index);
        }
        if (!chosen) {
            *reason = devices.empty() ? "the Vulkan loader found no devices" : "no device can run charcoal";
            return std::nullopt;
        }
        const offline::PhysicalDeviceInfo& d = devices[*chosen];
        return imagediff::DriverSummary{d.name, d.driverName, d.driverInfo, vulkanVersion(d.apiVersion)};
    } catch (const std::exception& e) {
        *reason = e.what();
        return std::nullopt;
    }
}

int report(const DiffCommandOptions& options, int code, const std::string& error,
           const imagediff::DiffReport* result) {
    std::string reason;
    std::optional<imagediff::DriverSummary> driver = findDriver(&reason);
    if (!error.empty()) std::cerr << "charcoal diff: error: " << error << "\n";
    if (options.quiet) return code; // idiff -q: the exit status alone
    if (result) {
        imagediff::DiffReport withDriver = *result;
        withDriver.driver = driver;
        withDriver.noDriverReason = reason;
        std::cout << (options.json ? imagediff::formatJson(withDriver) : imagediff::formatText(withDriver));
    } else if (options.json) {
        std::cout << imagediff::formatJsonError(code, error, driver);
    }
    std::cout.flush();
    return code;
}

int runDiff(const DiffCommandOptions& options) {
    imagediff::DiffOptions diff;
    try {
        diff.channels = imagediff::parseChannelList(options.channels);
    } catch (const std::exception& e) {
        return report(options, kExitUsage, e.what(), nullptr);
    }
    // The heat map's type is known from the command line alone: a usage error, as a wrong output
    // extension is for every command, and said before any image is read.
    if (!options.heatMap.empty() && io::lowercaseExtension(options.heatMap) != ".png")
        return report(options, kExitUsage,
                      "--diff '" + options.heatMap + "': the heat map is a PNG, expected a .png file",
                      nullptr);
    diff.actual = options.actual;
    diff.golden = options.golden;
    diff.metric = options.metric == "flip" ? imagediff::Metric::Flip : imagediff::Metric::Numeric;
    diff.pixelsPerDegree = options.pixelsPerDegree;
    diff.thresholds = options.thresholds;
    if (options.failMean >= 0) diff.thresholds.failMean = options.failMean;
    if (options.hardFail >= 0) diff.thresholds.hardFail = options.hardFail;
    if (options.hardWarn >= 0) diff.thresholds.hardWarn = options.hardWarn;
    if (!options.heatMap.empty()) diff.heatMap = options.heatMap;
    try {
        // Before reading anything: `--diff golden.png` must never replace the golden with a heat map.
        if (!options.heatMap.empty()) io::checkNotAnInput(options.heatMap, {options.actual, options.golden});
        imagediff::DiffReport result = imagediff::diffImages(diff);
        return report(options, int(result.verdict), {}, &result);
    } catch (const imagediff::ImagesNotComparable& e) {
        return report(options, kDiffNotComparable, e.what(), nullptr);
    } catch (const std::exception& e) {
        return report(options, kDiffFileError, e.what(), nullptr);
    }
}

} // namespace

void translateIdiffSpellings(std::vector<std::string>& args) {
    for (std::string& arg : args)
        for (const IdiffSpelling& spelling : kIdiffSpellings) {
            if (arg != spelling.idiff) continue;
            if (!spelling.ours)
                throw UsageError("idiff's " + arg + " has no equivalent in charcoal diff (see its --help)");
            arg = spelling.ours;
        }
}

Command addDiffCommand(CLI::App& root) {
    auto options = std::make_shared<DiffCommandOptions>();
    CLI::Validator nonNegative = numberIn(0, std::numeric_limits<double>::max(), "a number >= 0");
    CLI::Validator percentage = numberIn(0, 100, "a percentage from 0 to 100");
    CLI::App* app = root.add_subcommand("diff", "compare a rendered image with a golden one (for CI)");
    app->description(
        "Compares ACTUAL with GOLDEN (PNG 8/16-bit or OpenEXR half/float) and prints, in one block: mean "
        "and\n"
        "max absolute error, RMS error, peak SNR, the worst pixel with both images' values, and how many\n"
        "pixels are over the fail and warn thresholds. Values are compared as stored, scaled to [0, 1] for\n"
        "PNG, with colour associated with alpha; the figures agree with OpenImageIO's idiff. With --metric\n"
        "flip, NVIDIA's LDR-FLIP is computed too and the thresholds apply to its per-pixel values.\n"
        "Verdict, as idiff: FAILURE when more than --fail-percent % of the pixels have an error over --fail\n"
        "(or the mean error is over --fail-mean); else WARNING when more than --warn-percent % are over\n"
        "--warn; else PASS. The defaults fail on any difference.");
    app->add_option("actual", options->actual, "the image under test (e.g. a fresh render)")
        ->required()
        ->option_text("ACTUAL");
    app->add_option("golden", options->golden, "the reference image it must match")
        ->required()
        ->option_text("GOLDEN");
    app->add_option("--fail", options->thresholds.fail,
                    "per-pixel error above which a pixel fails (any channel; FLIP value with --metric flip) "
                    "[default 1e-6]")
        ->check(nonNegative)
        ->option_text("T")
        ->group("Thresholds");
    app->add_option("--fail-percent", options->thresholds.failPercent,
                    "percentage of pixels allowed over --fail [default 0]")
        ->check(percentage)
        ->option_text("P")
        ->group("Thresholds");
    app->add_option("--warn", options->thresholds.warn,
                    "per-pixel error above which a pixel warns [default 1e-6]")
        ->check(nonNegative)
        ->option_text("T")
        ->group("Thresholds");
    app->add_option("--warn-percent", options->thresholds.warnPercent,
                    "percentage of pixels allowed over --warn [default 0]")
        ->check(percentage)
        ->option_text("P")
        ->group("Thresholds");
    app->add_option("--hard-fail", options->hardFail,
                    "also fail when any one pixel's error is above T (idiff -hardfail) [default: off]")
        ->check(nonNegative)
        ->option_text("T")
        ->group("Thresholds");
    app->add_option("--hard-warn", options->hardWarn,
                    "also warn when any one pixel's error is above T (idiff -hardwarn) [default: off]")
        ->check(nonNegative)
        ->option_text("T")
        ->group("Thresholds");
    app->add_option("--fail-mean", options->failMean,
                    "also fail when the mean error (mean FLIP with --metric flip) is above M [default: off]")
        ->check(nonNegative)
        ->option_text("M")
        ->group("Thresholds");
    app->add_option("--metric", options->metric,
                    "per-pixel error the thresholds apply to: numeric (largest channel difference) or flip "
                    "(LDR-FLIP in [0, 1]) [default numeric]")
        ->check(CLI::IsMember({"numeric", "flip"}))
        ->option_text("NAME");
    app->add_option(
           "--ppd", options->pixelsPerDegree,
           "FLIP's pixels per degree of visual angle [default 67.02: 0.7 m from a 0.7 m wide 4K monitor]")
        ->check(numberIn(1e-6, 1e6, "a number of pixels per degree > 0"))
        ->option_text("N");
    app->add_option("--channels", options->channels,
                    "channels to compare, by name, e.g. R,G,B or ViewLayer.Combined.R,... [default: R,G,B,A "
                    "where present, else every EXR channel]")
        ->option_text("LIST");
    app->add_option(
           "-o,--diff", options->heatMap,
           "write a heat map of the error (PNG): grey = equal, blue = under --warn, yellow = over --warn, "
           "red to white = over --fail (see docs/image-tests.md)")
        ->option_text("FILE");
    app->add_flag(
        "--json", options->json,
        "print the report as JSON (with the Vulkan driver's name and version, null without Vulkan)");
    app->add_flag("-q,--quiet", options->quiet,
                  "print nothing but errors: the exit status is the verdict (idiff -q)");
    app->add_flag("-v,--verbose", options->verbose,
                  "accepted for idiff's -v: the report always has every figure");
    app->footer(
        "Exit status of diff (differs from the other commands):\n"
        "  0   PASS: within the thresholds\n"
        "  1   WARNING: more pixels over --warn than --warn-percent allows\n"
        "  2   FAILURE: more pixels over --fail than --fail-percent allows, or mean over --fail-mean\n"
        "  3   the images cannot be compared: different sizes, channels or encodings\n"
        "  4   an image cannot be read (missing, corrupt, lacks a --channels name) or --diff cannot be "
        "written\n"
        "  64  usage error: unknown flag, missing or malformed argument\n"
        "\n"
        "Limits: EXR data windows up to 16384 pixels a side, PNGs up to 2^28 pixels, at most 4 GiB of\n"
        "compared channels per image (only the --channels ones are read); incomplete EXRs are refused\n"
        "before their pixels are allocated. --diff must not name ACTUAL or GOLDEN.\n"
        "\n"
        "idiff's spellings are accepted, so CI scripts written for idiff run unchanged: -fail, "
        "-failpercent,\n"
        "-warn, -warnpercent, -hardfail, -hardwarn, -o (the heat map), -q, -v. idiff's -failrelative,\n"
        "-warnrelative, -allowfailures, -od, -abs, -scale, -a and -p are refused by name.\n"
        "\n"
        "Examples:\n"
        "  charcoal diff actual.png golden.png --diff diff.png\n"
        "  charcoal diff out.png golden.png --fail 0.02 --fail-percent 0.1 --warn 0.004 --warn-percent 1\n"
        "  charcoal diff out.exr golden.exr --channels R,G,B --metric flip --fail 0.1 --fail-mean 0.01 "
        "--json\n"
        "  charcoal diff out.png golden.png -fail 0.02 -failpercent 1 -o diff.png -q\n");
    // runGuarded's codes (1, 2) would read as verdicts, so nothing may escape runDiff.
    auto run = [options] {
        try {
            return runDiff(*options);
        } catch (const std::exception& e) {
            std::cerr << "charcoal diff: error: " << e.what() << "\n";
            return int(kDiffFileError);
        }
    };
    return {app, run};
}

} // namespace charcoal::tools
