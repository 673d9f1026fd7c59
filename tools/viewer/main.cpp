// charcoal_viewer MODEL: look at a model as a charcoal drawing and tune the parameters live.
//
// main() only parses the command line and wires the pieces: window.h (GLFW, input events),
// offline/device/window_device.h (the device that presents), frame_loop.h (the frames), controls.h (what the keys do).
#include "frame_loop.h"
#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/parse_errors.h"
#include "window.h"

#include "offline/device/window_device.h"
#include "offline/raster/mesh.h"
#include "offline/io/atomic_file.h"

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::viewer {

namespace {

constexpr const char* kDefaultModel = "/usr/share/glmark2/models/bunny.obj";

struct ViewerOptions {
    std::string model = kDefaultModel;
    tools::CameraOptions camera;
    tools::ParamOptions params;
    tools::DeviceOptions device;
    std::optional<uint32_t> frames;
    std::string screenshot;
    std::vector<std::string> resizeAt; // N WxH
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

int runViewer(const ViewerOptions& options) {
    // What needs no display or GPU is checked first, so a typo costs nothing.
    VkExtent2D size = tools::parseSize("size", options.camera.size);
    std::optional<ResizeRequest> resizeAt = parseResizeAt(options.resizeAt);
    if (options.frames && *options.frames == 0)
        throw tools::UsageError("--frames 0: give at least one frame");
    const Params params = tools::resolveParams(options.params).params;
    if (!options.screenshot.empty()) io::checkOutputWritable(options.screenshot);

    PFN_vkGetInstanceProcAddr loader = offline::loadVulkanLoader();
    GlfwSession glfw(loader); // before the model: no display is the likelier failure, and it is instant
    raster::Mesh mesh = raster::loadMesh(options.model, tools::upAxis(options.camera));

    WindowState state;
    Window window(size, "charcoal_viewer - " + options.model, state);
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

    ViewSettings view{options.camera.camera, params};
    FrameLoopOptions loopOptions{options.model, options.camera.up == "z", options.frames, resizeAt};
    FrameStats stats;
    {
        FrameLoop loop(device, window, mesh, !options.screenshot.empty());
        if (!options.frames)
            std::cout << "charcoal_viewer on " << deviceName << ": press H for help\n"
                      << paramsLine(view.params) << std::endl;
        stats = loop.run(view, loopOptions);
        if (!options.screenshot.empty()) loop.saveScreenshot(options.screenshot);
    }
    // Torn down before the verdict, so messages about destruction (leaks, in-use objects) count too.
    offline::destroyWindowDevice(device);
    tools::checkValidation(device.base);
    if (stats.frames > 0) {
        double steady = stats.frames > 1 ? (stats.totalMs - stats.firstFrameMs) / (stats.frames - 1) : 0;
        std::printf(
            "presented %u frames on %s: first %.1f ms (texture upload), then %.1f ms/frame; total %.1f ms\n",
            stats.frames, deviceName.c_str(), stats.firstFrameMs, steady, stats.totalMs);
    }
    if (!options.screenshot.empty()) std::printf("wrote %s\n", options.screenshot.c_str());
    return tools::kExitOk;
}

} // namespace

} // namespace charcoal::viewer

int main(int argc, char** argv) {
    using namespace charcoal;
    viewer::ViewerOptions options;
    CLI::App app("charcoal_viewer: a model as a charcoal drawing in a window, parameters tuned live "
                 "(press H in the window for the keys)",
                 "charcoal_viewer");
    app.add_option("model", options.model,
                   std::string("mesh file: OBJ, 3DS, PLY, glTF, FBX, ... (anything assimp reads) [default ") +
                       viewer::kDefaultModel + "]")
        ->option_text("MODEL");
    tools::addCameraOptions(app, options.camera);
    tools::addParamOptions(app, options.params);
    tools::addDeviceOptions(app, options.device);
    app.add_option("--frames", options.frames, "present this many frames, then exit (scripts, tests)")
        ->option_text("N");
    app.add_option("--screenshot", options.screenshot,
                   "on exit, write the last presented frame, read back from the swapchain image, to this PNG")
        ->option_text("FILE");
    app.add_option("--resize-at", options.resizeAt,
                   "after N presented frames, resize the window to WxH (tests swapchain recreation)")
        ->expected(2)
        ->option_text("N WxH")
        ->group("Testing");
    app.footer(
        viewer::helpText() + // the keys, from the table the window uses (docs/viewer.md)
        "\nExit status: 0 success; 1 no display, bad input or a Vulkan error (or a validation message with "
        "--validate); 2 no Vulkan driver or no device that can present; 64 usage error.\n"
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
