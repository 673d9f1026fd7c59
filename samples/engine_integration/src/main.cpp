// charcoal_engine_sample — a small engine that owns its Vulkan device and G-buffer and adds charcoal's
// pass to its frame through the public API only. docs/integration.md walks through it.
//
//   charcoal_engine_sample [--output frame.png] [--size 256x256] [--frames N] [--window] [--validate]
//                          [--caller-barriers] [--no-push-descriptors] [--pass-lighting]
//
// Exit status: 0 on success; 1 on any error, or when --validate was given and the validation layers said
// anything at all; 2 on a bad command line.
#include "frame_loop.h"

#include <charcoal/error.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

namespace {

constexpr const char* kUsage =
    "usage: charcoal_engine_sample [options]\n"
    "  --output PATH          PNG written from the last frame, headless (default frame.png)\n"
    "  --size WxH             render size (default 256x256)\n"
    "  --frames N             frames to render, two in flight, the camera turning (default 1; with --window\n"
    "                         0, until the window is closed)\n"
    "  --window               present in a GLFW window instead of writing a PNG (needs a display)\n"
    "  --validate             Khronos validation with synchronization validation: any message fails the run\n"
    "  --caller-barriers      BarrierMode::Caller: the engine records the barriers from requirements()\n"
    "  --no-push-descriptors  do not enable VK_KHR_push_descriptor, so charcoal uses descriptor sets\n"
    "  --pass-lighting        charcoal lights the view-space normals instead of reading the engine's "
    "lighting\n"
    "  --grain MODEL          coherent (default) or classic, the article's grain exactly\n";

std::optional<VkExtent2D> parseSize(const char* text) {
    unsigned width = 0, height = 0;
    char end = 0;
    if (std::sscanf(text, "%ux%u%c", &width, &height, &end) != 2 || width == 0 || height == 0 ||
        width > 16384 || height > 16384)
        return std::nullopt;
    return VkExtent2D{width, height};
}

std::optional<uint32_t> parseCount(const char* text) {
    char* end = nullptr;
    unsigned long value = std::strtoul(text, &end, 10);
    if (end == text || *end != '\0' || value > 1000000) return std::nullopt;
    return uint32_t(value);
}

struct CommandLine {
    sample::RunOptions run;
    bool window = false;
    bool framesGiven = false;
};

// Returns nullopt (after saying why) on a bad command line.
std::optional<CommandLine> parse(int argc, char** argv) {
    CommandLine line;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        auto needsValue = [&] {
            if (!value) std::cerr << arg << " needs a value\n";
            ++i;
            return value != nullptr;
        };
        if (arg == "--help" || arg == "-h") {
            std::cout << kUsage;
            std::exit(0);
        } else if (arg == "--output") {
            if (!needsValue()) return std::nullopt;
            line.run.output = value;
        } else if (arg == "--size") {
            if (!needsValue()) return std::nullopt;
            std::optional<VkExtent2D> size = parseSize(value);
            if (!size)
                return std::cerr << "--size '" << value << "' is not WxH (e.g. 640x480)\n", std::nullopt;
            line.run.extent = *size;
        } else if (arg == "--frames") {
            if (!needsValue()) return std::nullopt;
            std::optional<uint32_t> frames = parseCount(value);
            if (!frames) return std::cerr << "--frames '" << value << "' is not a count\n", std::nullopt;
            line.run.frames = *frames;
            line.framesGiven = true;
        } else if (arg == "--window") {
            line.window = true;
        } else if (arg == "--validate") {
            line.run.validate = true;
        } else if (arg == "--caller-barriers") {
            line.run.charcoal.barrierMode = charcoal::BarrierMode::Caller;
        } else if (arg == "--no-push-descriptors") {
            line.run.pushDescriptors = false;
        } else if (arg == "--pass-lighting") {
            line.run.charcoal.passLighting = true;
        } else if (arg == "--grain") {
            if (!needsValue()) return std::nullopt;
            if (std::string(value) == "classic")
                line.run.charcoal.grain = charcoal::GrainModel::Classic;
            else if (std::string(value) != "coherent")
                return std::cerr << "--grain '" << value << "': expected coherent or classic\n", std::nullopt;
        } else {
            std::cerr << "unknown option '" << arg << "'\n" << kUsage;
            return std::nullopt;
        }
    }
    if (line.window && !line.framesGiven) line.run.frames = 0;
    return line;
}

} // namespace

int main(int argc, char** argv) {
    std::optional<CommandLine> line = parse(argc, argv);
    if (!line) return 2;
    sample::ValidationLog log;
    try {
        if (line->window)
            sample::runWindowed(line->run, log);
        else
            sample::runHeadless(line->run, log);
    } catch (const charcoal::Error& e) {
        // The library's errors name the field or image and what was expected.
        std::cerr << "charcoal: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    if (log.messages > 0) {
        std::cerr << "validation: " << log.messages << " message(s): failing the run\n";
        return 1;
    }
    return 0;
}
