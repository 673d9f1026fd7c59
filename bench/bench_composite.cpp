// charcoal_bench_composite: how close `charcoal composite` comes to the cost of merely reading the EXR files
// and writing PNGs (the floor), on a 1920x1080 sequence. Not a test: it prints figures for
// docs/performance.md.
//
//   charcoal_bench_composite [--frames N] [--size WxH] [--runs R] [--keep DIR]   (--help: the flags)
//
// 1. `charcoal gbuffer` writes an N-frame turntable of the bunny (our profile), converted here into a
//    Blender Cycles multilayer sequence (ViewLayer.Combined.RGBA half, .Depth.Z, .Normal.XYZ, .UV.UVA float,
//    ZIP), the acceptance scenario.
// 2. composite: the wall time of `charcoal composite SEQ -o OUT.####.png` as a separate process (device
//    start-up included), best of R runs.
// 3. floor: in this process, for each frame, OpenEXR reads every channel of the file (same thread count as
//    composite) and the beauty is written as an 8-bit sRGB PNG with the same PNG writer, one frame after the
//    other; best of R runs.
#include "offline/io/exr_channels.h"
#include "offline/io/exr_writer.h"
#include "offline/io/png.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/parse_errors.h"

#include <CLI/CLI.hpp>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using charcoal::io::SampleType;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void run(const std::string& command) {
    if (std::system(command.c_str()) != 0) {
        std::fprintf(stderr, "bench: command failed: %s\n", command.c_str());
        std::exit(1);
    }
}

std::string frameName(const fs::path& dir, const char* stem, int frame, const char* ext) {
    char name[64];
    std::snprintf(name, sizeof name, "%s.%04d.%s", stem, frame, ext);
    return (dir / name).string();
}

uint8_t toSrgb8(float linear) {
    float v = std::clamp(linear, 0.0f, 1.0f);
    float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(s * 255.0f));
}

// Our G-buffer file -> the same pixels as Blender names and stores them (film not transparent).
void writeBlenderFrame(const fs::path& ours, const fs::path& blender) {
    charcoal::io::ExrFile in(ours, int(std::thread::hardware_concurrency()));
    const size_t w = size_t(in.width()), h = size_t(in.height()), n = w * h;
    std::vector<float> planes(in.channels().size() * n);
    std::vector<charcoal::io::ChannelTarget> targets;
    for (size_t i = 0; i < in.channels().size(); ++i)
        targets.push_back({&in.channels()[i], SampleType::Float,
                           reinterpret_cast<char*>(planes.data() + i * n), 4, 4 * w, 0});
    in.read(targets);
    auto plane = [&](const std::string& name) {
        for (size_t i = 0; i < in.channels().size(); ++i)
            if (in.channels()[i].name == name) return planes.data() + i * n;
        std::fprintf(stderr, "bench: %s lacks %s\n", ours.c_str(), name.c_str());
        std::exit(1);
    };
    const float *a = plane("A"), *intensity = plane("intensity"), *u = plane("uv.U"), *v = plane("uv.V");
    const float* normal[3] = {plane("N.X"), plane("N.Y"), plane("N.Z")};
    std::vector<float> blenderPlanes(11 * n);
    const float albedo[3] = {0.8f, 0.7f, 0.6f};
    for (size_t p = 0; p < n; ++p) {
        float* out = blenderPlanes.data();
        for (int c = 0; c < 3; ++c)
            out[c * n + p] = a[p] > 0 ? albedo[c] * intensity[p] : 0.05f; // Combined.RGB
        out[3 * n + p] = 1.0f;                                            // Combined.A
        out[4 * n + p] = a[p] > 0 ? 4.0f + float(p % 97) * 0.01f : 1e10f; // Depth.Z
        for (int c = 0; c < 3; ++c)
            out[(5 + c) * n + p] = normal[c][p];                              // Normal.XYZ
        out[8 * n + p] = u[p], out[9 * n + p] = v[p], out[10 * n + p] = a[p]; // UV.UVA
    }
    const char* names[] = {"ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B",
                           "ViewLayer.Combined.A", "ViewLayer.Depth.Z",    "ViewLayer.Normal.X",
                           "ViewLayer.Normal.Y",   "ViewLayer.Normal.Z",   "ViewLayer.UV.U",
                           "ViewLayer.UV.V",       "ViewLayer.UV.A"};
    std::vector<charcoal::io::OutputChannel> channels;
    for (int i = 0; i < 11; ++i)
        channels.push_back({names[i], i < 4 ? SampleType::Half : SampleType::Float, SampleType::Float,
                            reinterpret_cast<const char*>(blenderPlanes.data() + size_t(i) * n), 4, 4 * w});
    Imf::Header header = charcoal::io::outputHeader(int(w), int(h), Imf::ZIP_COMPRESSION);
    header.insert("BlenderMultiChannel", Imf::StringAttribute("Blender V2.55.1 and newer"));
    charcoal::io::writeExr(blender, header, channels, int(std::thread::hardware_concurrency()));
}

// The floor for one file: every channel decoded by OpenEXR, the beauty written as an 8-bit sRGB PNG.
void readAndWritePng(const fs::path& exr, const fs::path& png) {
    Imf::InputFile file(exr.c_str(), Imf::globalThreadCount());
    const Imath::Box2i window = file.header().dataWindow();
    const size_t w = size_t(window.max.x - window.min.x + 1), h = size_t(window.max.y - window.min.y + 1);
    std::vector<std::vector<float>> planes;
    Imf::FrameBuffer frameBuffer;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
        planes.emplace_back(w * h);
        frameBuffer.insert(it.name(), Imf::Slice::Make(Imf::FLOAT, planes.back().data(), window, 4, 4 * w));
    }
    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);
    // Channels are sorted by name: Combined.A, .B, .G, .R come first.
    charcoal::io::ImageRgba8 image{uint32_t(w), uint32_t(h), std::vector<uint8_t>(w * h * 4)};
    for (size_t p = 0; p < w * h; ++p) {
        image.pixels[p * 4 + 0] = toSrgb8(planes[3][p]);
        image.pixels[p * 4 + 1] = toSrgb8(planes[2][p]);
        image.pixels[p * 4 + 2] = toSrgb8(planes[1][p]);
        image.pixels[p * 4 + 3] = uint8_t(std::lround(std::clamp(planes[0][p], 0.0f, 1.0f) * 255.0f));
    }
    charcoal::io::writePng(png, image);
}

} // namespace

int main(int argc, char** argv) {
    int frames = 24, runs = 3;
    std::string size = "1920x1080";
    std::string keepText;
    // The tools' parser and error style: --help answers at once, an unknown flag is refused (64) instead of
    // silently starting a three-minute run.
    CLI::App app("charcoal_bench_composite: charcoal composite against the bare EXR read + PNG write floor "
                 "(docs/performance.md)",
                 "charcoal_bench_composite");
    app.add_option("--frames", frames, "frames in the sequence [default 24]")->check(CLI::Range(1, 10000));
    app.add_option("--size", size, "frame size [default 1920x1080]")->option_text("WxH");
    app.add_option("--runs", runs, "runs of each side, the best kept [default 3]")->check(CLI::Range(1, 100));
    app.add_option("--keep", keepText,
                   "keep the sequences and outputs in DIR [default: a temporary directory]")
        ->option_text("DIR");
    try {
        app.parse(argc, argv);
        charcoal::tools::parseSize("size", size);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return charcoal::tools::reportParseError("charcoal_bench_composite", app, e);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "charcoal_bench_composite: error: %s\n", e.what());
        return charcoal::tools::kExitUsage;
    }
    fs::path keep = keepText;
    const std::string cli = CHARCOAL_CLI_PATH;
    const fs::path dir =
        keep.empty() ? fs::temp_directory_path() / ("charcoal-bench-" + std::to_string(::getpid())) : keep;
    fs::create_directories(dir / "ours");
    fs::create_directories(dir / "blender");
    fs::create_directories(dir / "out");
    fs::create_directories(dir / "floor");
    const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    Imf::setGlobalThreadCount(threads);

    auto start = Clock::now();
    run(cli + " gbuffer /usr/share/glmark2/models/bunny.obj --frames 1-" + std::to_string(frames) +
        " --turntable --size " + size + " -q -o '" + (dir / "ours" / "bunny.####.exr").string() + "'");
    for (int f = 1; f <= frames; ++f)
        writeBlenderFrame(frameName(dir / "ours", "bunny", f, "exr"),
                          frameName(dir / "blender", "shot", f, "exr"));
    std::printf("sequence: %d frames of %s, Blender multilayer (11 channels: Combined half, Depth/Normal/UV "
                "float, ZIP), written in %.1f s; %d hardware threads\n",
                frames, size.c_str(), secondsSince(start), threads);

    double composite = 1e30, floor = 1e30, ours = 1e30;
    for (int r = 0; r < runs; ++r) {
        start = Clock::now();
        run(cli + " composite '" + (dir / "blender" / "shot.####.exr").string() + "' --frames 1-" +
            std::to_string(frames) + " -q -o '" + (dir / "out" / "shot.####.png").string() + "'");
        composite = std::min(composite, secondsSince(start));
        start = Clock::now();
        for (int f = 1; f <= frames; ++f)
            readAndWritePng(frameName(dir / "blender", "shot", f, "exr"),
                            frameName(dir / "floor", "shot", f, "png"));
        floor = std::min(floor, secondsSince(start));
        start = Clock::now();
        run(cli + " composite '" + (dir / "ours" / "bunny.####.exr").string() + "' --frames 1-" +
            std::to_string(frames) + " -q -o '" + (dir / "out" / "bunny.####.png").string() + "'");
        ours = std::min(ours, secondsSince(start));
    }
    std::printf(
        "composite (Blender sequence -> 8-bit PNG, one process, best of %d): %.2f s  (%.0f ms/frame)\n", runs,
        composite, composite * 1000 / frames);
    std::printf(
        "floor (OpenEXR read of every channel + 8-bit PNG write, best of %d): %.2f s  (%.0f ms/frame)\n",
        runs, floor, floor * 1000 / frames);
    std::printf("ratio composite / floor: %.2f (target <= 1.3)\n", composite / floor);
    std::printf(
        "composite of our own profile (7 half channels) -> PNG, best of %d: %.2f s  (%.0f ms/frame)\n", runs,
        ours, ours * 1000 / frames);
    if (keep.empty()) fs::remove_all(dir);
    return 0;
}
