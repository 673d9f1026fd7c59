// charcoal_bench_drawing: does the picture read as a charcoal drawing of its scene? For each of the
// benchmark's Blender scenes (bench/scenes/: a full-frame still life, an interior from EEVEE, an isolated
// figure; rendered by bench/drawing.sh), side by side in one run: charcoal's default, `--grain classic`,
// ImageMagick's `convert -charcoal 2` and G'MIC's `pencilbw 0.3,60` of the beauty (over white paper), and
// the beauty itself, each measured against the scene's G-buffer (offline/imagediff/drawing_metrics.h):
//   * edge recall and edge contrast: are the geometry's edges drawn, and do they stand out;
//   * ground-to-subject ink: is the ground (floor, wall: named per scene below) lighter than the subject;
//   * mid-tone coherence: do the marks have a direction;
//   * the darkest 5 % and the brightest 5 % left as paper: the value structure.
// It checks the goals of docs/drawing.md on the still life, writes every picture and a contact sheet per
// scene into --out, and exits 1 when a goal is missed (0 otherwise): a benchmark, run by hand, not by ctest.
#include "charcoal/error.h"
#include "charcoal/params.h"
#include "offline/exr/cryptomatte.h"
#include "offline/frames/compositor.h"
#include "offline/imagediff/drawing_metrics.h"
#include "offline/io/exr_channels.h"
#include "offline/io/exr_writer.h"
#include "offline/io/png.h"

#include "shaders/shared/marks_curve.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

using namespace charcoal;
namespace fs = std::filesystem;

namespace {

const char* const kUsage =
    "usage: charcoal_bench_drawing --scenes DIR [--out DIR] [--only SCENE] [--reuse] [--marks-curve "
    "[--check]]\n"
    "\n"
    "Draws the benchmark's scenes (still_life.exr, interior.exr with interior.camera.json, figure.exr in\n"
    "DIR, as bench/drawing.sh renders them) with charcoal's default and --grain classic, ImageMagick's\n"
    "convert -charcoal 2 and G'MIC's pencilbw 0.3,60, and prints edge recall, edge contrast, ground-to-\n"
    "subject ink, mid-tone coherence, the darkest 5 % and the brightest 5 % as paper for each, beside the\n"
    "beauty's own. The pictures and a contact sheet per scene go to --out (default: DIR/drawings). Exit\n"
    "status 1 when a goal of docs/drawing.md is missed on the still life. --reuse measures the pictures\n"
    "already in --out instead of drawing them again (after drawing one by hand with other flags).\n"
    "--marks-curve instead measures the marks' mean ink at each step of tone on a flat quad and prints the\n"
    "table shaders/marks.glsl's kMarksCurve is made from; with --check (ctest's marks_curve_holds) it draws\n"
    "under the validation layers and exits 1 when the ink misses its aim by more than 0.015 anywhere from\n"
    "0.4 to 0.85 of darkness: the curve in the tree is not the shader's, measure it again.\n";

struct SceneSpec {
    std::string name;
    std::vector<std::string> ground; // the ground's objects, by name in the file's Cryptomatte manifest
    std::vector<std::string> flags;  // what composite needs besides the file
};

const std::vector<SceneSpec>& scenes() {
    static const std::vector<SceneSpec> list = {
        {"still_life", {"Floor", "Wall"}, {}},
        {"interior",
         {"Floor", "BackWall", "LeftWallLow", "LeftWallHigh", "LeftWallBack", "LeftWallFront", "Ceiling",
          "Skirting", "Rug"},
         {"--camera-track", "interior.camera.json"}},
        {"figure", {}, {}},
    };
    return list;
}

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

void run(const std::string& command) {
    if (std::system(command.c_str()) != 0) throw Error("command failed: " + command);
}

struct Beauty {
    uint32_t width = 0, height = 0;
    std::vector<float> rgba;      // linear, premultiplied
    std::vector<uint32_t> object; // Cryptomatte rank-0 object ID's bits, 0 where none
    std::vector<std::string> manifestNames;
    std::vector<uint32_t> manifestIds;
};

const io::ExrChannel* findChannel(const io::ExrFile& file, const std::string& suffix) {
    for (const io::ExrChannel& c : file.channels())
        if (c.name.size() >= suffix.size() &&
            c.name.compare(c.name.size() - suffix.size(), suffix.size(), suffix) == 0)
            return &c;
    return nullptr;
}

Beauty readBeauty(const fs::path& path) {
    io::ExrFile file(path, 1);
    Beauty b;
    b.width = uint32_t(file.width());
    b.height = uint32_t(file.height());
    const size_t pixels = size_t(b.width) * b.height;
    b.rgba.assign(pixels * 4, 0.0f);
    std::vector<float> ids(pixels, 0.0f);
    std::vector<io::ChannelTarget> targets;
    const char* rgba[] = {".Combined.R", ".Combined.G", ".Combined.B", ".Combined.A"};
    for (int c = 0; c < 4; ++c) {
        const io::ExrChannel* channel = findChannel(file, rgba[c]);
        if (!channel) throw Error(path.string() + " has no " + rgba[c] + " channel");
        targets.push_back({channel, io::SampleType::Float, reinterpret_cast<char*>(b.rgba.data() + c),
                           4 * sizeof(float), 4 * sizeof(float) * b.width, c == 3 ? 0.0 : 0.0});
    }
    const io::ExrChannel* crypto = findChannel(file, ".CryptoObject00.r");
    if (crypto)
        targets.push_back({crypto, io::SampleType::Float, reinterpret_cast<char*>(ids.data()), sizeof(float),
                           sizeof(float) * b.width, 0.0});
    file.read(targets);
    b.object.resize(pixels);
    for (size_t i = 0; i < pixels; ++i)
        b.object[i] = std::bit_cast<uint32_t>(ids[i]);
    if (crypto)
        for (const auto& [name, hash] : exr::cryptomatteManifest(file, *crypto)) {
            b.manifestNames.push_back(name);
            b.manifestIds.push_back(uint32_t(std::stoul(hash, nullptr, 16)));
        }
    return b;
}

uint8_t srgbByte(float linear) {
    linear = std::clamp(linear, 0.0f, 1.0f);
    const float v = linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(v * 255.0f));
}

// The beauty as a viewer shows it over white paper (Blender's Standard view: sRGB), for the filters.
void writeBeautyPng(const Beauty& b, const fs::path& path) {
    io::ImageRgba8 image;
    image.width = b.width;
    image.height = b.height;
    image.pixels.resize(size_t(b.width) * b.height * 4);
    for (size_t i = 0; i < size_t(b.width) * b.height; ++i) {
        const float a = std::clamp(b.rgba[i * 4 + 3], 0.0f, 1.0f);
        for (int c = 0; c < 3; ++c)
            image.pixels[i * 4 + size_t(c)] = srgbByte(b.rgba[i * 4 + size_t(c)] + (1.0f - a));
        image.pixels[i * 4 + 3] = 255;
    }
    io::writePng(path, image);
}

// Display-referred grey, as the eye reads the print: the encoded values' Rec. 709 weights.
float greyOf(float r, float g, float b) {
    return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}

// The picture's tone, 1 the bare paper: its grey over the paper's (`paper`, the page it was drawn on: white
// for the filters and the beauty, Params{}' cream for the drawing), so a tinted sheet is not counted as ink.
// The page's relief lifts some of it above the paper's own grey: held at 1, as an 8-bit white page holds it.
imagediff::ToneImage toneOf(const fs::path& png, const Vec3& paper = kArticlePaperColor) {
    const io::ImageRgba8 image = io::readPng(png);
    const float paperGrey = greyOf(paper.x, paper.y, paper.z);
    imagediff::ToneImage tone;
    tone.width = image.width;
    tone.height = image.height;
    tone.values.resize(size_t(image.width) * image.height);
    for (size_t i = 0; i < tone.values.size(); ++i) {
        const uint8_t* p = &image.pixels[i * 4];
        tone.values[i] = std::min(greyOf(p[0], p[1], p[2]) / 255.0f / paperGrey, 1.0f);
    }
    return tone;
}

imagediff::DrawingTruth truthOf(const SceneSpec& spec, const fs::path& dir, const Beauty& beauty) {
    frames::CompositeSettings settings;
    if (!spec.flags.empty()) {
        settings.cameraTrack =
            std::make_shared<exr::CameraTrack>(exr::CameraTrack::load(dir / spec.flags[1]));
    }
    const fs::path input = dir / (spec.name + ".exr");
    const frames::DecodedFrame decoded =
        frames::decodeFrame(input, exr::CameraTrack::kSingleFileFrame, settings);
    const render::HostGBuffer& g = decoded.gbuffer.gbuffer;
    const size_t pixels = size_t(g.width) * g.height;
    std::vector<float> normals(pixels * 3), coverage(pixels), depth, ids;
    for (size_t i = 0; i < pixels; ++i) {
        for (int c = 0; c < 3; ++c)
            normals[i * 3 + size_t(c)] = g.normalCoverage[i * 4 + size_t(c)];
        coverage[i] = g.normalCoverage[i * 4 + 3];
    }
    if (g.hasViewDepth) {
        depth.resize(pixels);
        for (size_t i = 0; i < pixels; ++i)
            depth[i] = g.intensityUv[i * 4 + 3];
    }
    if (!g.objects.empty()) {
        ids.resize(pixels);
        for (size_t i = 0; i < pixels; ++i)
            ids[i] = g.objects[i * 4];
    }
    imagediff::DrawingTruth truth;
    truth.width = g.width;
    truth.height = g.height;
    truth.edges = imagediff::geometricEdges(g.width, g.height, normals, coverage, depth, ids);
    std::set<uint32_t> groundIds;
    for (const std::string& name : spec.ground) {
        auto it = std::find(beauty.manifestNames.begin(), beauty.manifestNames.end(), name);
        if (it == beauty.manifestNames.end())
            throw Error(input.string() + "'s Cryptomatte manifest has no object '" + name + "'");
        groundIds.insert(beauty.manifestIds[size_t(it - beauty.manifestNames.begin())]);
    }
    truth.covered.resize(pixels);
    truth.ground.resize(pixels);
    truth.subject.resize(pixels);
    truth.luminance.resize(pixels);
    for (size_t i = 0; i < pixels; ++i) {
        truth.covered[i] = coverage[i] >= 0.5f;
        const bool ground = groundIds.count(beauty.object[i]) > 0;
        truth.ground[i] = truth.covered[i] && ground;
        truth.subject[i] = truth.covered[i] && !ground;
        const float* p = &beauty.rgba[i * 4];
        truth.luminance[i] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    }
    return truth;
}

struct Goal {
    const char* name;
    std::function<double(const imagediff::DrawingMetrics&)> value;
    bool atLeast;
    double bound;
};

const std::vector<Goal>& goals() {
    static const std::vector<Goal> list = {
        {"edge recall", [](const auto& m) { return m.edgeRecall; }, true, 0.75},
        {"edge contrast", [](const auto& m) { return m.edgeContrast; }, true, 3.0},
        {"ground / subject ink", [](const auto& m) { return m.groundToSubjectInk; }, false, 0.6},
        {"mid-tone coherence", [](const auto& m) { return m.midToneCoherence; }, true, 0.3},
        {"darkest 5 % tone", [](const auto& m) { return m.darkest5; }, false, 0.15},
        {"brightest 5 % as paper", [](const auto& m) { return m.brightestAsPaper; }, true, 0.8},
    };
    return list;
}

struct Method {
    std::string name;
    std::string file;
    Vec3 paper = kArticlePaperColor; // the page it is drawn on
};

// The marks' tone on a flat quad (docs/drawing.md, "Marks"): a 4096x512 G-buffer facing the camera whose
// intensity ramps from 0 on the left to 1 on the right, drawn with the marks alone (--debug-view marks),
// the key, ambient, oversaturation and alpha set so that the darkness drawn is 1 - the ramp; the mean ink
// of each twentieth of tone, over the 81 columns about it. What shaders/marks.glsl's kMarksCurve inverts.
// Where the marks must lay the darkness they are asked for, and by how much they may miss it: below 0.4 the
// target rises from nothing over a knee the table's eleven steps follow to within 0.03 only (and the
// smudged tone carries the lights), above 0.85 the three layers at full pressure are what the marks reach.
constexpr double kCheckedFrom = 0.4, kCheckedTo = 0.85, kCurveTolerance = 0.015;

int measureMarksCurve(const fs::path& out, bool check) {
    fs::create_directories(out);
    constexpr uint32_t kWidth = 4096, kHeight = 512;
    const size_t pixels = size_t(kWidth) * kHeight;
    std::vector<float> planes(pixels * 7);
    float* n = planes.data();
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            float* p = n + (size_t(y) * kWidth + x) * 7;
            p[0] = 0, p[1] = 0, p[2] = 1;                    // N
            p[3] = 1;                                        // A
            p[4] = (float(x) + 0.5f) / float(kWidth);        // intensity
            p[5] = 8.0f * (float(x) + 0.5f) / float(kWidth); // uv.U: texels as square as the pixels
            p[6] = (float(y) + 0.5f) / float(kHeight);       // uv.V
        }
    const char* names[] = {"N.X", "N.Y", "N.Z", "A", "intensity", "uv.U", "uv.V"};
    std::vector<io::OutputChannel> channels;
    for (int c = 0; c < 7; ++c)
        channels.push_back({names[c], io::SampleType::Float, io::SampleType::Float,
                            reinterpret_cast<const char*>(n + c), 7 * sizeof(float),
                            7 * sizeof(float) * kWidth});
    const fs::path quad = out / "marks_quad.exr", drawn = out / "marks_quad.png";
    io::writeExr(quad, io::outputHeader(int(kWidth), int(kHeight), Imf::ZIP_COMPRESSION), channels, 1);
    run(quoted(CHARCOAL_CLI_PATH) + " composite " + quoted(quad.string()) + " -q -o " +
        quoted(drawn.string()) +
        " --debug-view marks --stroke-follow 0 --key manual --key-gamma 1 --ambient 0 --oversaturation 1 "
        "--alpha 1" +
        (check ? " --validate" : ""));
    const imagediff::ToneImage tone = toneOf(drawn);
    // The mean ink at each 20th of darkness: F(d) = marks(T(d)) under the table T in use.
    std::vector<double> darkness, measured;
    // And the marks' contrast at each step: the mean 5x5 local deviation (the grain the article puts in the
    // darks: it should grow with the darkness).
    imagediff::GrayImage gray{kWidth, kHeight, std::vector<uint8_t>(size_t(kWidth) * kHeight)};
    for (size_t i = 0; i < gray.values.size(); ++i)
        gray.values[i] = uint8_t(std::lround(std::clamp(tone.values[i], 0.0f, 1.0f) * 255.0f));
    std::printf("darkness  mean ink  aimed at  local deviation\n");
    double worst = 0, worstAt = 0;
    for (int step = 0; step <= 20; ++step) {
        const double d = step / 20.0;
        const int centre = std::clamp(int(std::lround((1.0 - d) * kWidth)), 0, int(kWidth) - 1);
        double ink = 0;
        size_t count = 0;
        imagediff::Mask columns(gray.values.size(), 0);
        for (int x = std::max(0, centre - 40); x <= std::min(int(kWidth) - 1, centre + 40); ++x)
            for (uint32_t y = 0; y < kHeight; ++y) {
                ink += 1.0 - tone.values[size_t(y) * kWidth + size_t(x)], ++count;
                if (y >= 2 && y + 2 < kHeight) columns[size_t(y) * kWidth + size_t(x)] = 1;
            }
        const double missed = std::abs(ink / double(count) - double(shader::marksTarget(float(d))));
        if (d >= kCheckedFrom - 1e-9 && d <= kCheckedTo + 1e-9 && missed > worst) worst = missed, worstAt = d;
        darkness.push_back(d);
        measured.push_back(std::max(ink / double(count), measured.empty() ? 0.0 : measured.back()));
        std::printf("%.2f      %.3f     %.3f     %.3f\n", d, ink / double(count),
                    double(shader::marksTarget(float(d))), imagediff::meanLocalStdDev(gray, columns));
    }
    // The table that would draw the target: T'(d) = T(F^-1(target(d))), F made monotone above.
    auto table = [](double d) {
        const double at = std::clamp(d, 0.0, 1.0) * double(shader::kMarksCurveSteps - 1);
        const size_t i = std::min(size_t(at), size_t(shader::kMarksCurveSteps) - 2);
        return shader::kMarksCurve[i] +
               (shader::kMarksCurve[i + 1] - shader::kMarksCurve[i]) * (at - double(i));
    };
    std::printf("\nCHARCOAL_MARKS_CURVE for shaders/shared/marks_curve.h:\n");
    for (uint32_t step = 0; step < shader::kMarksCurveSteps; ++step) {
        const double target = shader::marksTarget(float(step) / float(shader::kMarksCurveSteps - 1));
        double d = 1.0;
        if (target <= 0) {
            d = 0.0;
        } else {
            for (size_t i = 1; i < measured.size(); ++i)
                if (measured[i] >= target) {
                    const double span = measured[i] - measured[i - 1];
                    d = darkness[i - 1] + (span > 0 ? (target - measured[i - 1]) / span : 0.0) *
                                              (darkness[i] - darkness[i - 1]);
                    break;
                }
        }
        std::printf("%.3f%s", target <= 0 ? 0.0 : table(d),
                    step + 1 < shader::kMarksCurveSteps ? ", " : "\n");
    }
    std::printf(
        "\nthe marks miss their aim by at most %.3f from %.2f to %.2f of darkness (at %.2f; tolerance "
        "%.3f)\n",
        worst, kCheckedFrom, kCheckedTo, worstAt, kCurveTolerance);
    if (check && worst > kCurveTolerance) {
        std::fprintf(stderr,
                     "charcoal_bench_drawing: the marks' curve in shaders/shared/marks_curve.h is not the "
                     "shader's: their mean ink misses its aim by %.3f at darkness %.2f; put the table above "
                     "in it and run again until it stops changing\n",
                     worst, worstAt);
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    fs::path sceneDir, out;
    std::string only;
    bool marksCurve = false, reuse = false, check = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--scenes" && i + 1 < argc)
            sceneDir = argv[++i];
        else if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--only" && i + 1 < argc)
            only = argv[++i];
        else if (a == "--marks-curve")
            marksCurve = true;
        else if (a == "--check")
            check = true;
        else if (a == "--reuse")
            reuse = true;
        else {
            std::fputs(kUsage, a == "--help" || a == "-h" ? stdout : stderr);
            return a == "--help" || a == "-h" ? 0 : 64;
        }
    }
    if (sceneDir.empty()) {
        std::fputs(kUsage, stderr);
        return 64;
    }
    if (out.empty()) out = sceneDir / "drawings";
    try {
        if (marksCurve) return measureMarksCurve(out, check);
        fs::create_directories(out);
        const std::string cli = CHARCOAL_CLI_PATH;
        bool missed = false;
        for (const SceneSpec& spec : scenes()) {
            if (!only.empty() && spec.name != only) continue;
            const fs::path input = sceneDir / (spec.name + ".exr");
            const Beauty beauty = readBeauty(input);
            const fs::path beautyPng = out / (spec.name + "_beauty.png");
            writeBeautyPng(beauty, beautyPng);
            std::string flags;
            for (size_t i = 0; i < spec.flags.size(); ++i) {
                flags += ' ';
                flags += quoted(i % 2 ? (sceneDir / spec.flags[i]).string() : spec.flags[i]);
            }
            // The default draws on Params{}' cream sheet; --grain classic on the article's white, as do the
            // filters over the beauty.
            const std::vector<Method> methods = {
                {"charcoal (default)", spec.name + "_default.png", Params{}.paperColor},
                {"charcoal --grain classic", spec.name + "_classic.png"},
                {"convert -charcoal 2", spec.name + "_imagemagick.png"},
                {"gmic pencilbw 0.3,60", spec.name + "_gmic.png"},
                {"the beauty", spec.name + "_beauty.png"},
            };
            if (!reuse) {
                run(quoted(cli) + " composite " + quoted(input.string()) + flags + " -q -o " +
                    quoted((out / methods[0].file).string()));
                run(quoted(cli) + " composite " + quoted(input.string()) + flags + " -q --grain classic -o " +
                    quoted((out / methods[1].file).string()));
                run("convert " + quoted(beautyPng.string()) + " -charcoal 2 " +
                    quoted((out / methods[2].file).string()));
                run("gmic -v - " + quoted(beautyPng.string()) + " -to_rgb -pencilbw 0.3,60 -o " +
                    quoted((out / methods[3].file).string()) + " > /dev/null 2>&1");
            }
            const imagediff::DrawingTruth truth = truthOf(spec, sceneDir, beauty);
            std::printf("\n%s (%ux%u)\n", spec.name.c_str(), truth.width, truth.height);
            std::printf(
                "| %-26s | recall | contrast | ground/subject ink | coherence | darkest 5 %% | brightest "
                "5 %% as paper |\n|---|---|---|---|---|---|---|\n",
                "method");
            for (const Method& method : methods) {
                const imagediff::DrawingMetrics m =
                    imagediff::drawingMetrics(toneOf(out / method.file, method.paper), truth);
                // A scene without a ground (the figure alone on its film) has no ratio to print.
                char groundToSubject[16] = "—";
                if (!spec.ground.empty())
                    std::snprintf(groundToSubject, sizeof groundToSubject, "%.2f", m.groundToSubjectInk);
                std::printf("| %-26s | %.2f | %.2f | %s | %.2f | %.3f | %.2f |\n", method.name.c_str(),
                            m.edgeRecall, m.edgeContrast, groundToSubject, m.midToneCoherence, m.darkest5,
                            m.brightestAsPaper);
                if (spec.name == "still_life" && &method == &methods[0]) {
                    for (const Goal& goal : goals()) {
                        const double v = goal.value(m);
                        const bool met = goal.atLeast ? v >= goal.bound : v <= goal.bound;
                        if (!met) {
                            missed = true;
                            std::printf("  goal missed: %s %.3f, expected %s %.2f\n", goal.name, v,
                                        goal.atLeast ? ">=" : "<=", goal.bound);
                        }
                    }
                }
            }
            std::fflush(stdout);
        }
        return missed ? 1 : 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "charcoal_bench_drawing: error: %s\n", e.what());
        return 1;
    }
}
