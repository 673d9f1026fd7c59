// charcoal animate PATTERN -o OUT.png: a frame sequence as one animated PNG, the preview a README, a review
// page or a chat plays (the README's turntables are made with it).
#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"
#include "offline/frames/frame_sequence.h"
#include "offline/io/apng.h"
#include "offline/io/atomic_file.h"
#include "offline/io/png.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace charcoal::tools {

namespace {

struct AnimateOptions {
    std::string input, output, frames;
    float fps = 12; // a whole number, checked by --fps's validator
    unsigned loops = 0;
    bool quiet = false;
};

int runAnimate(const AnimateOptions& options) {
    const frames::FramePattern input = asUsage([&] { return frames::FramePattern(options.input); });
    if (!input.hasPlaceholder())
        throw UsageError("input '" + options.input +
                         "' has no frame placeholder (####, %04d or @): expected a sequence");
    std::vector<int> list = options.frames.empty()
                                ? frames::findFrames(input)
                                : asUsage([&] { return frames::parseFrameList(options.frames); });
    if (list.empty()) throw Error("no file matches the input pattern '" + options.input + "'; give --frames");
    const std::filesystem::path output = options.output;
    for (int frame : list)
        if (std::filesystem::exists(input.path(frame)) &&
            std::filesystem::equivalent(input.path(frame), output))
            throw Error("output '" + options.output + "' would overwrite its own input frame " +
                        std::to_string(frame));
    std::vector<io::ImageRgba8> images;
    for (int frame : list)
        images.push_back(io::readPng(input.path(frame)));
    const std::string created = createdNote(prepareOutputDirectory(output)); // as every command's output
    io::writeAtomically(output, [&](const std::filesystem::path& temp) {
        io::writeApng(temp, images, {unsigned(options.fps), options.loops});
    });
    if (!options.quiet)
        std::printf("wrote %s (%zu frames, %ux%u, %u fps)%s\n", options.output.c_str(), images.size(),
                    images[0].width, images[0].height, unsigned(options.fps), created.c_str());
    return kExitOk;
}

} // namespace

Command addAnimateCommand(CLI::App& root) {
    auto options = std::make_shared<AnimateOptions>();
    CLI::App* app = root.add_subcommand("animate", "turn a PNG frame sequence into one animated PNG");
    app->description(
        "Reads the PNG frames of a sequence (INPUT holds a frame placeholder: ####, %04d or @) and writes "
        "them\n"
        "as one animated PNG (APNG), which browsers and image viewers play and any PNG reader shows as its\n"
        "first frame. Grey frames are stored as grey. The same frames give the same bytes.");
    app->add_option("input", options->input, "the frames, e.g. 'out/turn.####.png'")
        ->required()
        ->option_text("INPUT");
    app->add_option("-o,--output", options->output, "the animated .png to write")
        ->required()
        ->option_text("OUTPUT");
    app->add_option("--frames", options->frames, "which frames, e.g. 1-36 or 1-72x2 [default: those on disk]")
        ->option_text("LIST");
    app->add_option("--fps", options->fps, "frames per second, a whole number 1..1000 [default 12]")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                std::optional<float> fps = parseFloat(text);
                if (!fps || *fps < 1 || *fps > 1000)
                    return "--fps " + text + ": expected a whole number of frames per second, 1..1000";
                // io::writeApng stores each frame's delay as 1/fps s: a fractional rate (23.976) would
                // need a num/den delay, so it is refused, not silently rounded.
                if (*fps != std::floor(*fps))
                    return "--fps " + text +
                           ": expected a whole number of frames per second (fractional rates such as "
                           "23.976 are not supported; give the nearest whole rate, e.g. " +
                           std::to_string(long(std::lround(*fps))) + ")";
                return {};
            },
            "N"))
        ->option_text("N");
    app->add_option("--loops", options->loops, "times to play, 0 for ever [default 0]")->option_text("N");
    app->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    app->footer(
        "Example:\n  charcoal animate 'out/turn.####.png' --frames 1-36 --fps 12 -o turntable.png\n\n" +
        exitStatusHelp());
    return {app, [options] { return runAnimate(*options); }};
}

} // namespace charcoal::tools
