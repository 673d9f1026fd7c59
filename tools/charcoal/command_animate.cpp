// charcoal animate PATTERN -o OUT.png: a frame sequence as one animated PNG, the preview a README, a review
// page or a chat plays (the README's turntables are made with it).
#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"
#include "offline/frames/frame_sequence.h"
#include "offline/io/apng.h"
#include "offline/io/atomic_file.h"
#include "offline/io/png.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

namespace charcoal::tools {

namespace {

struct AnimateOptions {
    std::string input, output, frames;
    double fps = 12; // 1..1000, checked by --fps's validator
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
    if (list.empty())
        throw Error("no file matches the input pattern '" + options.input + "'" +
                    frames::otherPaddingHint(input));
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
        io::writeApng(temp, images, {options.fps, options.loops});
    });
    if (!options.quiet)
        std::printf("wrote %s (%zu frames, %ux%u, %g fps)%s\n", options.output.c_str(), images.size(),
                    images[0].width, images[0].height, options.fps, created.c_str());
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
    app->add_option(
           "--fps", options->fps,
           "frames per second, 1..1000; fractional rates (23.976, 29.97) are kept exact [default 12]")
        ->check(finiteIn("--fps", 1, 1000, false, "expected 1 to 1000 frames per second"))
        ->option_text("FPS");
    app->add_option("--loops", options->loops, "times to play, 0 for ever [default 0]")->option_text("N");
    app->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    app->footer("Example ('charcoal gbuffer --help' and 'charcoal composite --help' make the frames):\n"
                "  charcoal animate 'out/bunny.####.png' --frames 1-48 --fps 12 -o out/turntable.png\n\n" +
                exitStatusHelp());
    return {app, [options] { return runAnimate(*options); }};
}

} // namespace charcoal::tools
