// charcoal composite INPUT -o OUTPUT: EXR G-buffers (Blender, Nuke, Arnold, our own) to charcoal drawings,
// one file or a frame sequence, on a workstation or split over a render farm.
#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"
#include "offline/exr/charcoal_profile.h"
#include "offline/frames/compositor.h"
#include "offline/frames/frame_pipeline.h"
#include "offline/io/atomic_file.h"
#include "tools/charcoal/input_options.h"
#include "tools/charcoal/paper_follow_options.h"
#include "tools/charcoal/paper_option.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/sequence_options.h"

#include <CLI/CLI.hpp>
#include <ImfThreading.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

namespace charcoal::tools {

namespace {

struct CompositeOptions {
    std::string input, output;
    SequenceOptions sequence;
    InputOptions read; // how the input's channels are read
    std::string outputColorspace, display, view;
    int bitDepth = 8;
    std::string exrType = "half", compression = "zip";
    bool passthrough = false;
    std::string paper = "drawn";
    bool dynamicPaper = false;
    PaperFollowOptions follow;
    bool timings = false;
    ParamOptions params;
    DeviceOptions device;
    CLI::App* app = nullptr;
};

// Time spent in each pipeline stage, summed over frames (stages overlap, so the sum exceeds the wall time).
struct StageTimes {
    double decode = 0, render = 0, encode = 0;
    std::mutex mutex;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

    double sinceStart() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    struct Scope {
        StageTimes& times;
        double& total;
        std::chrono::steady_clock::time_point begin = std::chrono::steady_clock::now();
        Scope(StageTimes& t, double& stage) : times(t), total(stage) {}
        ~Scope() {
            std::lock_guard lock(times.mutex);
            total +=
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
        }
    };
};

// Everything here is read from the arguments alone, so anything wrong is a usage error (64); only the
// preset and the camera track, files, can be bad input.
frames::CompositeSettings settingsFrom(const CompositeOptions& o, int threads) {
    frames::CompositeSettings s;
    applyInputOptions(o.read, s.profile, s.interpretation);
    // Checked for every output type, so a malformed value is refused even where it would not apply (then
    // warnAboutIgnoredFlags says it does not).
    if (o.bitDepth != 8 && o.bitDepth != 16)
        throw UsageError("--bit-depth " + std::to_string(o.bitDepth) + ": expected 8 or 16 bits per sample");
    if (o.exrType != "half" && o.exrType != "float")
        throw UsageError("--exr-type/--pixel-type '" + o.exrType + "': expected half or float");
    s.format = asUsage([&] {
        return frames::outputFormat(o.output, o.bitDepth,
                                    o.exrType == "float" ? io::SampleType::Float : io::SampleType::Half);
    });
    s.compression = asUsage([&] { return io::parseCompression(o.compression); });
    if (o.passthrough && !frames::isExr(s.format))
        throw UsageError("--passthrough copies channels into an EXR output; '" + o.output + "' is not .exr");
    ResolvedParams params = resolveParams(o.params);
    printParamWarnings(params, "charcoal composite");
    if (params.lightGiven) s.interpretation.light = params.params.light;
    s.params = params.params;
    applyPaperOption(o.paper, frames::isExr(s.format), s.params);
    // Parsed with or without --dynamic-paper, for the same reason as --bit-depth.
    const exr::PaperFollowSettings follow = paperFollowSettings(o.follow);
    if (o.dynamicPaper) s.paperFollow = follow;
    s.cameraTrack = loadCameraTrack(o.follow); // a file, so bad input (1), not a usage error
    s.passthrough = o.passthrough;
    if (!o.outputColorspace.empty() && !frames::isExr(s.format))
        throw UsageError("--output-colorspace converts an EXR output; '" + o.output +
                         "' is PNG (display-referred: give --display and --view to encode it for a display)");
    // Both say what the output's values are: a colour space, or a display's code values.
    if (!o.outputColorspace.empty() && !(o.display.empty() && o.view.empty()))
        throw UsageError("--output-colorspace and --display/--view both choose the output's encoding; give "
                         "one (--display/--view writes display-referred values, --output-colorspace "
                         "scene-linear ones)");
    s.threads = threads;
    return s;
}

// Flags that mean nothing for this output or this setting: said once, so a user who thought they changed
// the result learns that they did not (--passthrough with PNG is an error instead: it would drop data).
void warnAboutIgnoredFlags(const CompositeOptions& o, const frames::CompositeSettings& s) {
    auto given = [&](const char* flag) { return o.app->get_option(flag)->count() > 0; };
    auto warn = [](const std::string& text) {
        std::fprintf(stderr, "charcoal composite: warning: %s\n", text.c_str());
    };
    const bool exr = frames::isExr(s.format);
    if (exr && given("--bit-depth")) warn("--bit-depth applies to PNG outputs; '" + o.output + "' is EXR");
    if (!exr && given("--exr-type")) warn("--exr-type applies to EXR outputs; '" + o.output + "' is PNG");
    if (!exr && given("--compression"))
        warn("--compression applies to EXR outputs; '" + o.output + "' is PNG");
    if (given("--camera") && o.read.normalSpace != "camera")
        warn("--camera is used only with --normal-space camera");
    for (const char* flag : {"--paper-anchor", "--paper-up"})
        if (given(flag) && !o.dynamicPaper)
            warn(std::string(flag) +
                 " is used only with --dynamic-paper; the page stays fixed to the screen");
}

// Frames found on disk with gaps between them are usually a render that has not finished or a frame that
// failed: said once, since without --frames nothing else would tell.
void warnAboutHoles(const frames::FramePattern& input, const std::vector<int>& found) {
    std::string list;
    long long holes = 0; // counted, not listed: a gap can be a million frames wide
    for (size_t i = 1; i < found.size(); ++i)
        for (long long f = found[i - 1] + 1LL; f < found[i]; ++f) {
            if (++holes <= 10)
                list += (holes > 1 ? ", " : "") + std::to_string(f);
            else {
                holes += found[i] - f - 1;
                break;
            }
        }
    if (holes == 0) return;
    if (holes > 10) list += " and " + std::to_string(holes - 10) + " more";
    std::fprintf(stderr,
                 "charcoal composite: warning: '%s' has frames %d-%d on disk but not %s; compositing the %zu "
                 "found (give --frames to require a range)\n",
                 input.text().c_str(), found.front(), found.back(), list.c_str(), found.size());
}

// --normal-space against what the first file says of itself: a contradiction is most likely a wrong flag
// (our G-buffers are world-space), said once; the flag still wins.
void warnAboutNormalSpace(const CompositeOptions& o, const frames::FramePattern& input,
                          const std::vector<PlannedFrame>& todo, const frames::CompositeSettings& s) {
    if (todo.empty() || o.app->get_option("--normal-space")->count() == 0) return;
    std::string declared;
    try {
        declared = frames::declaredNormalSpace(input.path(todo.front().frame), s);
    } catch (const std::exception&) {
        return; // an unreadable first frame fails on its own, with --keep-going
    }
    if (!declared.empty() && declared != o.read.normalSpace)
        std::fprintf(stderr,
                     "charcoal composite: warning: --normal-space %s contradicts '%s', whose %s attribute "
                     "says its normals are in %s space; using %s as asked\n",
                     o.read.normalSpace.c_str(), input.path(todo.front().frame).string().c_str(),
                     exr::kNormalSpaceAttribute, declared.c_str(), o.read.normalSpace.c_str());
}

// Each frame's warnings (frames::frameWarnings), those said once a run said once.
class FrameWarnings {
public:
    void say(SequenceRun& run, size_t index, const std::filesystem::path& file, const exr::DecodedExr& frame,
             const frames::CompositeSettings& settings) {
        for (const frames::FrameWarning& warning : frames::frameWarnings(file, frame, settings)) {
            if (!warning.oncePerRun.empty()) {
                std::lock_guard lock(mutex_);
                if (!told_.insert(warning.oncePerRun).second) continue;
            }
            run.warning(index, warning.text);
        }
    }

private:
    std::mutex mutex_;
    std::set<std::string> told_; // the once-a-run warnings already said
};

std::vector<int> inputFrames(const frames::FramePattern& input, const std::string& frames) {
    if (!input.hasPlaceholder()) {
        if (!frames.empty())
            throw UsageError("--frames given but input '" + input.text() +
                             "' has no frame placeholder (####, %04d, @)");
        return {0};
    }
    std::vector<int> list =
        frames.empty() ? frames::findFrames(input) : asUsage([&] { return frames::parseFrameList(frames); });
    if (list.empty())
        throw Error("no file matches the input pattern '" + input.text() + "'" +
                    frames::otherPaddingHint(input));
    if (frames.empty()) warnAboutHoles(input, list);
    return list;
}

// Fails before any GPU work when frames are missing, unless --keep-going lets them fail one by one.
// The frames are looked up in one listing of the input's directory when the placeholders are in the file
// name (a million frames: one listing, not a million stats), and only the first ten missing are named:
// `--frames 1-999999` over an empty directory took 53 s and 359 MB to say so.
void checkInputsExist(const frames::FramePattern& input, const std::vector<PlannedFrame>& plan,
                      bool keepGoing) {
    std::optional<std::set<int>> listed;
    if (input.hasPlaceholder() && plan.size() > 16) {
        try {
            const std::vector<int> onDisk = frames::findFrames(input);
            listed.emplace(onDisk.begin(), onDisk.end());
        } catch (const Error&) {
            // Placeholders in the directory part, or a directory that cannot be listed: one stat a frame.
        }
    }
    std::string list;
    size_t missing = 0;
    for (const PlannedFrame& p : plan) {
        if (p.skip) continue;
        std::error_code error;
        // The listing only rules frames out: one it holds is still looked up by its own path.
        const bool exists =
            (!listed || listed->contains(p.frame)) && std::filesystem::exists(input.path(p.frame), error);
        if (exists) continue;
        if (++missing <= 10)
            list += std::string(missing > 1 ? ", " : "") + "frame " + std::to_string(p.frame) + " ('" +
                    input.path(p.frame).string() + "')";
    }
    if (missing == 0 || keepGoing) return;
    if (!input.hasPlaceholder()) throw Error("input '" + input.text() + "' does not exist");
    if (missing > 10) list += " and " + std::to_string(missing - 10) + " more";
    // What is there instead, so a wrong --frames or padding shows at once.
    const std::vector<int> onDisk = frames::findFrames(input);
    const std::string there = !onDisk.empty() ? "; on disk: " + std::to_string(onDisk.size()) +
                                                    (onDisk.size() == 1 ? " frame, " : " frames, ") +
                                                    std::to_string(onDisk.front()) + " to " +
                                                    std::to_string(onDisk.back())
                                              : frames::otherPaddingHint(input);
    throw Error("input " + list + (missing == 1 ? " is" : " are") + " missing" + there +
                "; nothing was written (--keep-going renders the others)");
}

int runComposite(const CompositeOptions& options, const CommandEnvironment& environment) {
    const int threads = threadCount(options.sequence.threads);
    frames::CompositeSettings settings = settingsFrom(options, threads);
    // Whatever the file: a --colorspace that could only be honoured by a beauty with a config must not
    // pass silently on a file without one (exit 1, as when the file has a beauty: the environment, not
    // the command line, lacks the config).
    if (const char* ocio = std::getenv("OCIO");
        !options.read.colorspace.empty() && options.read.ocioConfig.empty() && !(ocio && *ocio))
        throw Error("--colorspace " + options.read.colorspace +
                    " needs an OpenColorIO config to convert from: set $OCIO or give --ocio-config");
    if (!options.outputColorspace.empty())
        settings.outputColour = exr::resolveOutputColour(options.read.ocioConfig, options.outputColorspace);
    if (!options.display.empty() || !options.view.empty())
        settings.outputColour =
            exr::resolveDisplayView(options.read.ocioConfig, options.display, options.view);
    warnAboutIgnoredFlags(options, settings);
    frames::FramePattern input = asUsage([&] { return frames::FramePattern(options.input); });
    frames::FramePattern output = asUsage([&] { return frames::FramePattern(options.output); });
    if (!input.hasPlaceholder() && output.hasPlaceholder())
        throw UsageError("input '" + options.input + "' is one file but the output '" + options.output +
                         "' has a frame placeholder");
    const std::vector<int> frameList = inputFrames(input, options.sequence.frames);
    std::vector<PlannedFrame> plan = planOutputs(frameList, output, options.sequence.skipExisting);
    checkInputsExist(input, plan, options.sequence.keepGoing);
    for (const PlannedFrame& p : plan)
        io::checkNotAnInput(p.output, {input.path(p.frame)});
    Imf::setGlobalThreadCount(threads);

    SequenceRun run("charcoal composite", plan, options.sequence, input.hasPlaceholder());
    const std::vector<PlannedFrame>& todo = run.todo();
    // The frame number that picks a camera from the track: a single file takes the track's only one.
    auto frameOf = [&](size_t i) {
        return input.hasPlaceholder() ? todo[i].frame : exr::CameraTrack::kSingleFileFrame;
    };
    std::string description;
    if (!todo.empty() && !options.sequence.keepGoing) {
        description = frames::checkInput(input.path(todo.front().frame), frameOf(0), settings);
        if (const std::string& through = settings.outputColour.description(); !through.empty())
            description += ", output through " + through;
        if (std::string warning = frames::colourWarning(input.path(todo.front().frame), settings);
            !warning.empty())
            std::fprintf(stderr, "charcoal composite: warning: %s\n", warning.c_str());
        // Every frame's camera, not only the first's: one that the track lacks or the page cannot follow
        // fails the run before anything is written (headers only; --keep-going fails such frames one by
        // one instead).
        for (size_t i = 1; i < todo.size(); ++i)
            frames::checkCamera(input.path(todo[i].frame), frameOf(i), settings);
    }
    warnAboutNormalSpace(options, input, todo, settings);
    const std::string created = createdNotes(prepareOutputDirectories(plan));

    // The caller's device (the Python module's Renderer.run), or one of the run's own.
    std::optional<offline::HeadlessDevice> owned;
    std::optional<DeviceGuard> guard;
    if (!environment.device) {
        owned = openDevice(options.device);
        guard.emplace(*owned);
    }
    offline::HeadlessDevice& device = environment.device ? *environment.device : *owned;
    const size_t validationBefore = device.validationLog ? device.validationLog->count() : 0;
    if (!options.sequence.quiet)
        std::printf("compositing %zu frame(s) of '%s'%s on %s%s\n", plan.size(), options.input.c_str(),
                    description.empty() ? "" : (" (" + description + ")").c_str(), device.info.name.c_str(),
                    created.c_str());
    run.start();

    frames::FrameRenderer renderer(device, frames::drawingEncoding(settings));
    // Enough for every frame the pipeline holds: two G-buffer images and up to three scratch planes each.
    io::BufferPool pool(8);
    frames::PipelineStages<frames::DecodedFrame, frames::RenderedFrame> stages;
    StageTimes times;
    stages.decode = [&](size_t i) {
        StageTimes::Scope scope(times, times.decode);
        return frames::decodeFrame(input.path(todo[i].frame), frameOf(i), settings, &pool);
    };
    FrameWarnings warnings;
    stages.render = [&](size_t i, frames::DecodedFrame& frame) {
        warnings.say(run, i, input.path(todo[i].frame), frame.gbuffer, settings);
        StageTimes::Scope scope(times, times.render);
        return renderer.render(frame, settings.params, &pool);
    };
    // Without --keep-going the run stops at the first failed frame, and outputs are renamed into place in
    // frame order: what a failed run leaves is every frame before the failure, each complete, and nothing
    // of the frames after it (docs/composite.md, "Failures").
    std::optional<frames::CommitOrder> commits;
    if (!options.sequence.keepGoing) commits.emplace(todo.size());
    stages.encode = [&](size_t i, frames::RenderedFrame& frame) {
        {
            StageTimes::Scope scope(times, times.encode);
            frames::encodeFrame(todo[i].output, frame, settings, [&] {
                if (commits && !commits->waitForTurn(i)) throw frames::FrameAbandoned{};
            });
        }
        run.done(i);
    };
    stages.failed = [&](size_t i, std::exception_ptr error) {
        return run.failed(i, error, input.path(todo[i].frame).string());
    };
    frames::PipelineOptions pipeline;
    pipeline.decodeThreads = std::min(threads, 2);
    pipeline.encodeThreads = std::max(1, std::min(threads, 4) / 2 + 1);
    pipeline.commits = commits ? &*commits : nullptr;
    frames::runPipeline(todo.size(), stages, pipeline);
    int exitCode = run.finish();
    if (options.timings)
        std::printf("timings (ms, summed over frames): decode %.0f, GPU %.0f, encode %.0f; wall %.0f\n",
                    times.decode, times.render, times.encode, times.sinceStart());
    checkValidation(device, validationBefore);
    return exitCode;
}

} // namespace

Command addCompositeCommand(CLI::App& root, const CommandEnvironment& environment) {
    auto options = std::make_shared<CompositeOptions>();
    CLI::App* app =
        root.add_subcommand("composite", "EXR G-buffers (Blender, Nuke, Arnold, ours) to charcoal drawings");
    options->app = app;
    app->description(
        "Reads normal, UV, coverage and intensity (or beauty) passes from EXR files and draws them in "
        "charcoal.\n"
        "INPUT and OUTPUT may hold a frame placeholder: #### (one # per digit), %04d, or @. Without "
        "--frames,\n"
        "the frames are those found on disk. Any EXR OpenEXR reads works: scanline or tiled, single- or "
        "multi-\n"
        "part, multi-layer, half or float, any compression, data window inside or beyond the display window\n"
        "(the output has the display window's size; pixels outside the data window are paper).\n"
        "\n"
        "Profiles (detected; --profile overrides):\n" +
        exr::profileHelp(exr::builtinProfiles()) +
        "Roles: normal, uv, position, intensity, coverage (alpha; else finite depth), beauty, depth, "
        "albedo.\n"
        "Intensity: the intensity channel, else the beauty's Rec. 709 luminance, else Lambert from normals "
        "and\n"
        "--light. NaN/Inf pixels become paper, with one warning per frame. Outputs are written atomically;\n"
        "any subset of frames in any process gives the same bytes. Details: docs/gbuffer.md, "
        "docs/composite.md.");
    app->add_option("input", options->input, "input EXR file or frame pattern, e.g. 'renders/shot.####.exr'")
        ->required()
        ->option_text("INPUT");
    app->add_option("-o,--output", options->output,
                    "output .png or .exr, or a pattern such as 'out/shot.####.png' (missing directories are "
                    "created)")
        ->required()
        ->option_text("OUTPUT");
    addSequenceOptions(*app, options->sequence);
    const char* channels = "Channels";
    app->add_option("--profile", options->read.profile,
                    exr::profileChoices(exr::builtinProfiles()) + " [default auto]")
        ->option_text("NAME")
        ->group(channels);
    app->add_option("--layer", options->read.layer, "Blender view layer to use, e.g. ViewLayer")
        ->option_text("NAME")
        ->group(channels);
    app->add_option("--part", options->read.part, "use only the channels of the multi-part file's part NAME")
        ->option_text("NAME")
        ->group(channels);
    app->add_option(
           "--channel", options->read.channels,
           "map a role by hand: normal=N, uv=st, uv=s,t, depth=depth.Z, coverage=mask.A (repeatable); "
           "ROLE=none reads it from no channel (uv=none anchors the grain on the positions or the depth, "
           "as a file without a UV pass does)")
        ->option_text("ROLE=NAME")
        ->group(channels);
    const char* meaning = "Meaning";
    app->add_option("--normal-space", options->read.normalSpace,
                    "world, or camera (converted with the file's worldToCamera, or --camera) [default world]")
        ->option_text("SPACE")
        ->group(meaning);
    app->add_option(
           "--camera", options->read.camera,
           "worldToCamera for camera-space normals, 16 numbers row by row (OpenEXR's row vectors); wins "
           "over the file's attribute")
        ->option_text("M00,...,M33")
        ->group(meaning);
    app->add_option(
           "--intensity", options->read.intensity,
           "auto (channel, else beauty, else lambert), channel, beauty (Rec. 709 luminance), lighting "
           "(beauty / albedo), lambert (normals and --light) [default auto]")
        ->option_text("SOURCE")
        ->group(meaning);
    app->add_option(
           "--fov", options->read.fov,
           "without UV, position and camera matrices: the field of view across the image's larger side "
           "(Blender's Auto sensor fit: horizontal for a landscape frame, vertical for a portrait one), in "
           "degrees, to reconstruct positions from depth for the grain, 1..179 "
           "[default 39.6, Blender's 50 mm lens]")
        ->check(finiteIn("--fov", 1, 179, false, "the field of view must be between 1 and 179 degrees"))
        ->option_text("DEGREES")
        ->group(meaning);
    app->add_option(
           "--colorspace", options->read.colorspace,
           "the beauty's colour space in the OpenColorIO config, e.g. ACEScg; its luminance is taken "
           "after converting to the config's scene_linear [default: the file's colorspace attribute, "
           "else scene_linear]")
        ->option_text("NAME")
        ->group(meaning);
    app->add_option("--ocio-config", options->read.ocioConfig,
                    "OpenColorIO config for --colorspace, --output-colorspace, --display and --view [default "
                    "$OCIO; without one the beauty is linear Rec. 709]")
        ->option_text("FILE")
        ->group(meaning);
    app->add_option(
           "--ground-ids", options->read.groundIds,
           "objects drawn as ground, lighter and looser, whatever their size (docs/drawing.md, "
           "\"Figure and ground\"), comma-separated: their names in the file's Cryptomatte manifest "
           "(Floor,Wall), their IndexOB numbers, or Cryptomatte hashes as 8 hex digits [default: the "
           "objects filling the frame's edges, and those that are one plane running out of it]")
        ->delimiter(',')
        ->option_text("ID,...")
        ->group(meaning);
    app->add_option("--subject-ids", options->read.subjectIds,
                    "objects drawn as the subject even where they fill the frame's edges or are one plane "
                    "running out of it, IDs as for --ground-ids")
        ->delimiter(',')
        ->option_text("ID,...")
        ->group(meaning);
    const char* outputGroup = "Output";
    app->add_option("--bit-depth", options->bitDepth,
                    "PNG bits per sample, 8 or 16 (sRGB, or the display's code values with --display/--view) "
                    "[default 8]")
        ->option_text("BITS")
        ->group(outputGroup);
    // Also under gbuffer's name for it (OpenEXR's), so either command takes either.
    app->add_option("--exr-type,--pixel-type", options->exrType,
                    "EXR sample type, half or float (linear) [default half]")
        ->option_text("TYPE")
        ->group(outputGroup);
    app->add_option("--compression", options->compression,
                    "EXR compression: none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab [default zip]")
        ->option_text("NAME")
        ->group(outputGroup);
    app->add_option("--output-colorspace", options->outputColorspace,
                    "EXR output: write the drawing in this colour space of the OpenColorIO config (from its "
                    "linear Rec. 709 one) and name it in the colorspace attribute [default: linear Rec. 709]")
        ->option_text("NAME")
        ->group(outputGroup);
    app->add_option("--display", options->display,
                    "write the drawing for this display of the OpenColorIO config, through --view: its "
                    "DisplayViewTransform from the config's linear Rec. 709 space; a PNG stores the "
                    "display's code values untagged, an EXR names the view's colour space (not with "
                    "--output-colorspace) [default: the config's default display when --view is given; "
                    "without either, PNG is sRGB]")
        ->option_text("NAME")
        ->group(outputGroup);
    app->add_option("--view", options->view,
                    "the view of --display, e.g. Standard [default: the display's default view]")
        ->option_text("NAME")
        ->group(outputGroup);
    app->add_flag("--passthrough", options->passthrough,
                  "EXR output: copy every input channel next to the drawing's R G B A (clashing names get "
                  "'source.')")
        ->group(outputGroup);
    addPaperOption(*app, options->paper, outputGroup);
    app->add_flag("--dynamic-paper", options->dynamicPaper,
                  "move the page with the scene: each frame's page follows the --paper-anchor point, seen "
                  "through the frame's worldToNDC, and turns with the camera's roll (measured from "
                  "--paper-up); "
                  "removes the drawing's sliding over a still page when the camera pans, dollies or rolls "
                  "[default: the page is fixed to the screen]")
        ->group(outputGroup);
    addPaperFollowOptions(*app, options->follow, outputGroup, meaning);
    app->add_flag(
        "--timings", options->timings,
        "print the time spent decoding, on the GPU and encoding, summed over frames, and the wall time");
    addParamOptions(*app, options->params);
    addDeviceOptions(*app, options->device);
    app->footer(
        "Examples (from the source tree's root; 'charcoal gbuffer --help' writes the out/gb frames):\n"
        "  charcoal composite tests/data/blender/cycles_multilayer.exr -o out/drawing.png --preset "
        "sepia-conte\n"
        "  charcoal composite tests/data/blender/cycles_multilayer.exr -o out/drawing.png \\\n"
        "      --ocio-config tests/data/ocio/config.ocio --display sRGB --view Standard\n"
        "  charcoal composite 'out/gb/bunny.####.exr' --frames 1-48 -o 'out/bunny.####.png' --keep-going\n"
        "  charcoal composite 'out/gb/bunny.####.exr' --frames 1-48x4 -o 'out/bunny.####.png' "
        "--skip-existing\n"
        "Your own files, SHOT and BLEND standing for their paths:\n"
        "  charcoal composite SHOT.exr -o out/drawing.exr --profile nuke --normal-space camera\n"
        "  charcoal composite 'BLEND/gbuffer.####.exr' -o 'out/####.png' --camera-track "
        "BLEND/camera_track.json \\\n"
        "      --dynamic-paper --paper-up 0,0,1\n"
        "Farms: split --frames into chunks (one process each); --skip-existing resumes a partial run.\n"
        "Progress lines: 'progress: 37% (89/240) frame 89 done out/shot.0089.png'.\n"
        "\n" +
        exitStatusHelp() + "  (1 also when any frame failed, with or without --keep-going)\n");
    return {app, [options, &environment] { return runComposite(*options, environment); }};
}

} // namespace charcoal::tools
