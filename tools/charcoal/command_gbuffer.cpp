// charcoal gbuffer MODEL -o PATTERN: our raster G-buffer written to EXR files in the charcoal profile, to
// composite later or elsewhere; `charcoal composite` of those files draws exactly what `charcoal render`
// does.
#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"
#include "offline/exr/charcoal_profile.h"
#include "offline/frames/frame_pipeline.h"
#include "offline/io/atomic_file.h"
#include "offline/io/file_names.h"
#include "offline/render/offline_renderer.h"
#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/sequence_options.h"

#include <CLI/CLI.hpp>
#include <ImfThreading.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <utility>

namespace charcoal::tools {

namespace {

struct GBufferOptions {
    std::string model, output;
    CameraOptions camera;
    SequenceOptions sequence;
    bool turntable = false;
    std::optional<int> turntablePeriod; // frames per revolution; unset: the number of frames listed
    std::optional<int> turntableOrigin; // the frame at --yaw; unset: the first frame listed
    std::string pixelType = "half", compression = "zip";
    ParamOptions params;
    DeviceOptions device;
};

struct GBufferFrame {
    render::HostGBuffer gbuffer;
    raster::Camera camera;
};

int runGBuffer(const GBufferOptions& options) {
    const int threads = threadCount(options.sequence.threads);
    frames::FramePattern output = asUsage([&] { return frames::FramePattern(options.output); });
    if (output.hasPlaceholder() && options.sequence.frames.empty())
        throw UsageError("output '" + options.output +
                         "' has a frame placeholder: give the frames with --frames");
    std::vector<int> frames = options.sequence.frames.empty()
                                  ? std::vector<int>{1}
                                  : asUsage([&] { return frames::parseFrameList(options.sequence.frames); });
    std::vector<PlannedFrame> plan = planOutputs(frames, output, options.sequence.skipExisting);
    for (const PlannedFrame& p : plan)
        io::checkNotAnInput(p.output, {options.model});
    if (io::lowercaseExtension(options.output) != ".exr")
        throw UsageError("output '" + options.output +
                         "' must be an .exr file (the charcoal G-buffer profile)");
    if (options.pixelType != "half" && options.pixelType != "float")
        throw UsageError("--pixel-type/--exr-type '" + options.pixelType + "': expected half or float");
    exr::GBufferExrOptions exr;
    exr.sampleType = options.pixelType == "float" ? io::SampleType::Float : io::SampleType::Half;
    exr.compression = asUsage([&] { return io::parseCompression(options.compression); });
    exr.threads = threads;
    VkExtent2D extent = parseSize("size", options.camera.size);
    // 0 is refused, not read as "the default": a farm's unset variable must not change the angles.
    if (options.turntablePeriod && *options.turntablePeriod <= 0)
        throw UsageError("--turntable-period " + std::to_string(*options.turntablePeriod) +
                         ": expected at least 1 frame per turn (omit it for the number of frames listed)");
    const int period = options.turntablePeriod.value_or(int(frames.size()));
    const int origin = options.turntableOrigin.value_or(frames.front());
    // As composite says of --camera without --normal-space camera: a flag that changed nothing is said.
    const std::pair<const char*, bool> turntableFlags[] = {
        {"--turntable-period", options.turntablePeriod.has_value()},
        {"--turntable-origin", options.turntableOrigin.has_value()}};
    for (auto [flag, given] : turntableFlags)
        if (given && !options.turntable)
            std::fprintf(stderr,
                         "charcoal gbuffer: warning: %s is used only with --turntable; every frame is seen "
                         "from --yaw\n",
                         flag);
    const Params params = resolveParams(options.params).params;
    Imf::setGlobalThreadCount(threads);

    raster::Mesh mesh = raster::loadMesh(options.model, upAxis(options.camera));
    const std::string created = createdNotes(prepareOutputDirectories(plan));
    offline::HeadlessDevice device = openDevice(options.device);
    DeviceGuard guard{device};
    checkExtentFits(device, extent, options.camera.size);
    if (!options.sequence.quiet && !created.empty())
        std::printf("writing %zu G-buffer frame(s) to '%s'%s\n", plan.size(), options.output.c_str(),
                    created.c_str());
    render::OfflineRenderer renderer(device, extent, render::OutputEncoding::Srgb8, options.camera.samples);
    renderer.setMesh(mesh);

    SequenceRun run("charcoal gbuffer", plan, options.sequence, output.hasPlaceholder());
    run.start();
    const std::vector<PlannedFrame>& todo = run.todo();
    frames::PipelineStages<raster::CameraSettings, GBufferFrame> stages;
    stages.decode = [&](size_t i) {
        raster::CameraSettings camera = options.camera.camera;
        // A function of the frame number alone, so farm chunks agree on every frame's angle.
        // Whole turns dropped, so a long sequence keeps a yaw the camera accepts (and a float resolves).
        if (options.turntable)
            camera.yawDegrees += 360.0f * float((todo[i].frame - int64_t(origin)) % period) / float(period);
        return camera;
    };
    stages.render = [&](size_t, raster::CameraSettings& camera) {
        renderer.renderMesh(extent, camera, params);
        float aspect = float(extent.width) / float(extent.height);
        return GBufferFrame{renderer.readGBuffer(),
                            raster::frameCamera(mesh.boundsCenter, mesh.boundsRadius, camera, aspect)};
    };
    // As in composite: without --keep-going, outputs appear in frame order and none after a failed frame.
    std::optional<frames::CommitOrder> commits;
    if (!options.sequence.keepGoing) commits.emplace(todo.size());
    stages.encode = [&](size_t i, GBufferFrame& frame) {
        io::writeAtomically(todo[i].output, [&](const std::filesystem::path& temp) {
            exr::writeGBufferExr(temp, frame.gbuffer, frame.camera, params.light, exr);
            if (commits && !commits->waitForTurn(i)) throw frames::FrameAbandoned{};
        });
        run.done(i);
    };
    stages.failed = [&](size_t i, std::exception_ptr error) {
        return run.failed(i, error, todo[i].output.string());
    };
    frames::PipelineOptions pipeline;
    pipeline.encodeThreads = std::max(1, std::min(threads, 4) / 2);
    pipeline.commits = commits ? &*commits : nullptr;
    frames::runPipeline(todo.size(), stages, pipeline);
    int exitCode = run.finish();
    checkValidation(device);
    return exitCode;
}

} // namespace

Command addGBufferCommand(CLI::App& root) {
    auto options = std::make_shared<GBufferOptions>();
    CLI::App* app =
        root.add_subcommand("gbuffer", "write a mesh's G-buffer to EXR files (the charcoal profile)");
    app->description(
        "Rasterizes MODEL with the same G-buffer pass as 'charcoal render' and writes it to EXR in the "
        "charcoal\n"
        "profile: N.X N.Y N.Z (world normal), A (coverage), intensity (Lambert with --light), uv.U uv.V, "
        "with\n"
        "the light, worldToCamera and worldToNDC in the header (docs/gbuffer.md, 'EXR files'). 'charcoal\n"
        "composite' of these files, with the same parameters, gives the same image as 'charcoal render'.\n"
        "--turntable turns the camera once around the model over the frames: yaw + 360 * (frame - origin) /\n"
        "period; farm chunks must pass the whole shot's --turntable-origin and --turntable-period.\n"
        "Only --light changes the G-buffer; the other parameter flags are accepted for symmetry with "
        "render.");
    addModelArgument(*app, options->model);
    app->add_option("-o,--output", options->output,
                    "output .exr, or a pattern such as 'gb/bunny.####.exr' (missing directories are created)")
        ->required()
        ->option_text("OUTPUT");
    addCameraOptions(*app, options->camera);
    app->add_flag("--turntable", options->turntable, "one full turn of the camera over the frames")
        ->group("Camera");
    app->add_option("--turntable-period", options->turntablePeriod,
                    "frames per turn, at least 1 [default: the number of frames in --frames]")
        ->option_text("FRAMES")
        ->group("Camera");
    app->add_option("--turntable-origin", options->turntableOrigin,
                    "the frame seen at --yaw [default: the first frame in --frames]")
        ->option_text("FRAME")
        ->group("Camera");
    addSequenceOptions(*app, options->sequence);
    // Also under composite's name for it, so either command takes either.
    app->add_option("--pixel-type,--exr-type", options->pixelType,
                    "half (exact for our RGBA16F G-buffer, half the size) or float [default half]")
        ->option_text("TYPE")
        ->group("Output");
    app->add_option(
           "--compression", options->compression,
           "none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab (lossy ones lose the exact round "
           "trip) [default zip]")
        ->option_text("NAME")
        ->group("Output");
    addParamOptions(*app, options->params);
    addDeviceOptions(*app, options->device);
    app->footer("Examples (any directory; glmark2-data's models):\n"
                "  charcoal gbuffer /usr/share/glmark2/models/bunny.obj -o out/bunny.exr --size 1920x1080\n"
                "  charcoal gbuffer /usr/share/glmark2/models/bunny.obj --frames 1-48 --turntable "
                "-o 'out/gb/bunny.####.exr'\n"
                "  charcoal composite 'out/gb/bunny.####.exr' --frames 1-48 -o 'out/bunny.####.png'\n"
                "\n" +
                exitStatusHelp() + "  (1 also when any frame failed, with or without --keep-going)\n");
    return {app, [options] { return runGBuffer(*options); }};
}

} // namespace charcoal::tools
