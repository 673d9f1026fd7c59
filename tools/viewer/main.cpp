// charcoal_viewer [MODEL|EXR]: a mesh or EXR G-buffers as a charcoal drawing in a window, with a panel to
// tune every parameter live.
//
// main() only parses the command line and wires the pieces: window.h (GLFW, input events),
// offline/device/window_device.h (the device that presents), mesh_scene.h or exr_scene.h (what is drawn),
// frame_loop.h (the frames), panel.h (the panel), script.h (scripted input), controls.h (the keys).
#include "command_line.h"
#include "exr_scene.h"
#include "frame_loop.h"
#include "mesh_scene.h"
#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/paper_follow_options.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/parse_errors.h"
#include "window.h"

#include "offline/device/window_device.h"
#include "offline/frames/frame_sequence.h"
#include "offline/io/atomic_file.h"
#include "offline/io/exr_channels.h"
#include "offline/io/file_names.h"
#include "offline/raster/mesh.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace charcoal::viewer {

namespace {

constexpr const char* kDefaultModel = "/usr/share/glmark2/models/bunny.obj";
constexpr VkExtent2D kSmallestExrWindow{1024, 768}; // room for the panel beside a small frame

struct ViewerOptions {
    std::string input = kDefaultModel;
    tools::CameraOptions camera;
    tools::ParamOptions params;
    tools::DeviceOptions device;
    std::optional<uint32_t> frames;
    std::optional<int> frame;
    std::string screenshot, windowScreenshot, script;
    bool hidePanel = false;
    bool dynamicPaper = false;
    tools::PaperFollowOptions follow;  // EXR inputs: what the page follows, and the camera track
    std::vector<std::string> resizeAt; // N WxH
    CLI::App* app = nullptr;
};

std::optional<ResizeRequest> parseResizeAt(const std::vector<std::string>& values) {
    if (values.empty()) return std::nullopt;
    const std::string& frames = values.at(0);
    if (frames.empty() || frames.size() > 9 || frames.find_first_not_of("0123456789") != std::string::npos ||
        std::stoul(frames) == 0)
        throw tools::UsageError("--resize-at '" + frames +
                                "': expected a frame count of at least 1, then WIDTHxHEIGHT");
    return ResizeRequest{uint32_t(std::stoul(frames)), tools::parseSize("resize-at", values.at(1))};
}

bool isExrInput(const std::string& input) {
    return io::lowercaseExtension(input) == ".exr";
}

// An EXR's frame at 1:1 with room for the panel, unless --size says otherwise: the frame shown first
// (--frame's, else the sequence's first).
VkExtent2D exrWindowSize(const std::string& input, std::optional<int> startFrame) {
    frames::FramePattern pattern(input);
    std::filesystem::path first = input;
    if (pattern.hasPlaceholder()) {
        std::vector<int> found = frames::findFrames(pattern);
        if (found.empty())
            throw Error("no file matches the input pattern '" + input + "'" +
                        frames::otherPaddingHint(pattern));
        const bool startFound =
            startFrame && std::find(found.begin(), found.end(), *startFrame) != found.end();
        first = pattern.path(startFound ? *startFrame : found.front()); // a missing --frame: ExrScene says so
    }
    io::ExrFile file(first, 1);
    // The frame and the panel's room beside it (scene.h), so the panel covers none of the picture.
    return {std::max(uint32_t(file.width()) + kPanelRoom, kSmallestExrWindow.width),
            std::max(uint32_t(file.height()), kSmallestExrWindow.height)};
}

int runViewer(const ViewerOptions& options) {
    // What needs no display or GPU is checked first, so a typo costs nothing.
    const bool exr = isExrInput(options.input);
    VkExtent2D size = tools::parseSize("size", options.camera.size);
    std::optional<ResizeRequest> resizeAt = parseResizeAt(options.resizeAt);
    if (options.frame && (!exr || !frames::FramePattern(options.input).hasPlaceholder()))
        throw tools::UsageError("--frame picks a frame of an EXR sequence: '" + options.input +
                                "' is not a frame pattern (shot.####.exr)");
    if (resizeAt && options.frames && resizeAt->afterFrames >= *options.frames)
        throw tools::UsageError("--resize-at " + std::to_string(resizeAt->afterFrames) +
                                ": the run ends after --frames " + std::to_string(*options.frames) +
                                ", so the window would never be resized");
    for (const char* flag : {"--paper-anchor", "--paper-up", "--camera-track"})
        if (!exr && options.app->get_option(flag)->count() > 0)
            throw tools::UsageError(std::string(flag) +
                                    " applies to EXR inputs, which carry their own cameras; a model's page "
                                    "follows its orbit's centre");
    // And the reverse: an EXR file carries its camera and its samples, so the model's camera flags would
    // change nothing (the window's --size still applies).
    for (const char* flag : {"--yaw", "--pitch", "--roll", "--distance", "--fov", "--up", "--samples"})
        if (exr && options.app->get_option(flag)->count() > 0)
            throw tools::UsageError(std::string(flag) +
                                    " applies to models; an EXR G-buffer was rendered with its own camera");
    ExrCameraOptions exrCamera;
    if (exr) {
        exrCamera.follow = tools::paperFollowSettings(options.follow);
        exrCamera.track = tools::loadCameraTrack(options.follow);
        for (const auto& [flag, value] : {std::pair{"--paper-anchor", &options.follow.anchor},
                                          std::pair{"--paper-up", &options.follow.up},
                                          std::pair{"--camera-track", &options.follow.cameraTrack}})
            if (!value->empty()) exrCamera.flags += std::string(" ") + flag + " " + shellQuoted(*value);
    }
    const tools::ResolvedParams params = tools::resolveParams(options.params);
    tools::printParamWarnings(params, "charcoal_viewer");
    // The screenshots are PNGs: a path that says otherwise (or none at all) is refused, not written as one.
    for (const auto& [flag, output] : {std::pair{"--screenshot", &options.screenshot},
                                       std::pair{"--window-screenshot", &options.windowScreenshot}}) {
        if (options.app->get_option(flag)->count() > 0 && io::lowercaseExtension(*output) != ".png")
            throw tools::UsageError(std::string(flag) + " '" + *output + "': expected a .png file");
    }
    for (const std::string& output : {options.screenshot, options.windowScreenshot})
        if (!output.empty()) {
            io::checkNotAnInput(output, {options.input});
            tools::prepareOutputDirectory(output);
        }
    FrameLoopOptions loopOptions;
    loopOptions.frames = options.frames;
    loopOptions.resizeAt = resizeAt;
    if (!options.script.empty()) loopOptions.script = InputScript::load(options.script);
    loopOptions.panelHidden = options.hidePanel;
    loopOptions.startPreset = options.params.preset;
    loopOptions.drawingScreenshots = !options.screenshot.empty();
    loopOptions.windowScreenshots = !options.windowScreenshot.empty();
    if (exr && options.app->get_option("--size")->count() == 0)
        size = exrWindowSize(options.input, options.frame);

    // A model that is not there is said before the display is looked for, as a missing EXR or script is;
    // its import (slower) waits until the display is known to be there.
    if (!exr) raster::checkModelFile(options.input);
    PFN_vkGetInstanceProcAddr loader = offline::loadVulkanLoader();
    GlfwSession glfw(loader); // before the import: no display is the likelier failure, and it is instant
    std::optional<raster::Mesh> mesh;
    if (!exr) mesh = raster::loadMesh(options.input, tools::upAxis(options.camera));

    WindowState state;
    Window window(size, "charcoal_viewer - " + options.input, state);
    offline::HeadlessDeviceOptions deviceOptions;
    deviceOptions.validation = options.device.validate;
    deviceOptions.deviceIndex = options.device.index;
    std::vector<const char*> extensions = glfw.requiredInstanceExtensions();
    offline::WindowDevice device = offline::createWindowDevice(
        deviceOptions, extensions, [&](VkInstance instance) { return window.createSurface(instance); });
    struct DeviceGuard {
        offline::WindowDevice& device;
        ~DeviceGuard() { offline::destroyWindowDevice(device); } // a no-op after the explicit teardown below
    } guard{device};
    std::string deviceName = device.base.info.name;

    ViewSettings view{options.camera.camera, params.params};
    view.dynamicPaper = options.dynamicPaper;
    FrameStats stats;
    {
        const VkSurfaceFormatKHR format = chooseSurfaceFormat(device.base.device, device.surface);
        std::unique_ptr<Scene> scene;
        if (exr) {
            auto files = std::make_unique<ExrScene>(device, options.input, options.frame, params.lightGiven,
                                                    format.format, exrCamera);
            if (options.dynamicPaper && !files->followsCamera())
                throw Error("--dynamic-paper: " + files->whyNotFollowing());
            view.frame = files->startIndex();
            scene = std::move(files);
        } else {
            scene = std::make_unique<MeshScene>(device, *mesh, options.input, options.camera.up == "z",
                                                options.camera.samples, format.format);
        }
        FrameLoop loop(device, window, *scene, format, std::move(loopOptions));
        if (!options.frames && options.script.empty())
            std::cout << "charcoal_viewer on " << deviceName
                      << ": F1 shows or hides the panel, H prints the keys\n"
                      << paramsLine(view.params) << std::endl;
        stats = loop.run(view);
        if (!options.screenshot.empty()) loop.saveDrawing(options.screenshot);
        if (!options.windowScreenshot.empty()) loop.saveWindow(options.windowScreenshot);
    }
    // Torn down before the verdict, so messages about destruction (leaks, in-use objects) count too.
    offline::destroyWindowDevice(device);
    tools::checkValidation(device.base);
    if (stats.frames > 0) {
        double steady = stats.frames > 1 ? (stats.totalMs - stats.firstFrameMs) / (stats.frames - 1) : 0;
        if (stats.frames == 1)
            std::printf("presented 1 frame on %s: %.1f ms (texture upload included)\n", deviceName.c_str(),
                        stats.firstFrameMs);
        else
            std::printf("presented %u frames on %s: first %.1f ms (texture upload), then %.1f ms/frame; "
                        "total %.1f ms\n",
                        stats.frames, deviceName.c_str(), stats.firstFrameMs, steady, stats.totalMs);
    }
    for (const std::string& output : {options.screenshot, options.windowScreenshot})
        if (!output.empty()) std::printf("wrote %s\n", output.c_str());
    return tools::kExitOk;
}

} // namespace

} // namespace charcoal::viewer

int main(int argc, char** argv) {
    using namespace charcoal;
    viewer::ViewerOptions options;
    CLI::App app(
        "charcoal_viewer: a mesh or EXR G-buffers as a charcoal drawing in a window, every parameter "
        "tuned live in a panel (F1 hides it; H prints the keys)",
        "charcoal_viewer");
    options.app = &app;
    app.add_option("input", options.input,
                   std::string("a mesh (anything assimp reads), or an EXR G-buffer or frame pattern "
                               "('shot.####.exr', drawn as 'charcoal composite' draws it) [default ") +
                       viewer::kDefaultModel + "]")
        ->option_text("MODEL|EXR");
    tools::addCameraOptions(app, options.camera);
    app.get_option("--size")->description(
        "window size [default 1024x768; for an EXR its frame's size, at least 1024x768]");
    tools::addParamOptions(app, options.params);
    tools::addDeviceOptions(app, options.device);
    app.add_option("--frame", options.frame,
                   "the frame of an EXR sequence shown first [default: the first found]")
        ->option_text("N");
    app.add_flag("--hide-panel", options.hidePanel, "start with the panel hidden (F1 shows it)");
    app.add_flag(
        "--dynamic-paper", options.dynamicPaper,
        "a model's page follows its centre, so zooming magnifies the page with it (as 'charcoal render "
        "--dynamic-paper'); EXR files' pages follow --paper-anchor through each frame's camera (as "
        "'charcoal composite --dynamic-paper'); the panel's box toggles it");
    tools::addPaperFollowOptions(app, options.follow, "Dynamic paper (EXR)", "Dynamic paper (EXR)");
    const char* scripting = "Scripts and tests";
    app.add_option("--frames", options.frames, "present this many frames, then exit")
        ->check(CLI::Range(1u, 4294967295u))
        ->option_text("N")
        ->group(scripting);
    app.add_option("--screenshot", options.screenshot,
                   "on exit, write the last frame's drawing (copied before the panel is drawn) to this PNG")
        ->option_text("FILE")
        ->group(scripting);
    app.add_option("--window-screenshot", options.windowScreenshot,
                   "on exit, write the last frame as presented, panel included, to this PNG")
        ->option_text("FILE")
        ->group(scripting);
    app.add_option(
           "--script", options.script,
           "play this panel input, one event per frame: set LABEL VALUE, choose LABEL ITEM, click LABEL, "
           "wait N, quit (docs/viewer.md)")
        ->option_text("FILE")
        ->group(scripting);
    app.add_option("--resize-at", options.resizeAt,
                   "after N presented frames, resize the window to WxH (tests swapchain recreation)")
        ->expected(2)
        ->option_text("N WxH")
        ->group(scripting);
    app.footer(viewer::helpText() + // the keys, from the table the window uses (docs/viewer.md)
               "\n" + tools::exitStatusHelp() +
               "  (1 also: no display, or a validation message with --validate)\n" +
               "Without a display: xvfb-run -a charcoal_viewer MODEL --frames 10 --screenshot shot.png\n");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return tools::reportParseError("charcoal_viewer", app, e);
    } catch (const std::exception& e) { // our own flag parsers (--light 1,2)
        std::cerr << "charcoal_viewer: error: " << e.what() << "\n";
        return tools::kExitUsage;
    }
    return tools::runGuarded("charcoal_viewer", [&] { return viewer::runViewer(options); });
}
