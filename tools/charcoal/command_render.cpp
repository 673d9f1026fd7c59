// charcoal render MODEL -o OUT: a mesh drawn in charcoal, to PNG or EXR.
#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/paper_option.h"
#include "tools/charcoal/param_options.h"

#include "charcoal/error.h"
#include "offline/io/atomic_file.h"
#include "offline/io/exr_image.h"
#include "offline/io/file_names.h"
#include "offline/io/png.h"
#include "offline/render/offline_renderer.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace charcoal::tools {

namespace {

struct RenderOptions {
    std::string model;
    std::string output;
    CameraOptions camera; // --size, --up and the orbit, as `charcoal gbuffer` and the viewer have them
    ParamOptions params;
    std::string paper = "drawn"; // --paper: the drawing, or its ink alone (tools/charcoal/paper_option.h)
    bool dynamicPaper = false;   // the page follows the orbit's centre (offline/raster/paper_follow.h)
    DeviceOptions device;
    bool timings = false;
    bool quiet = false;
};

enum class OutputType { Png, Exr };

OutputType outputType(const std::filesystem::path& path) {
    const std::string extension = io::lowercaseExtension(path);
    if (extension == ".png") return OutputType::Png;
    if (extension == ".exr") return OutputType::Exr;
    throw UsageError(
        "output '" + path.string() + "' has " +
        (extension.empty() ? std::string("no extension") : "the unknown extension '" + extension + "'") +
        ": expected .png (8-bit sRGB) or .exr (half-float linear)");
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int runRender(const RenderOptions& options) {
    auto start = std::chrono::steady_clock::now();
    // Everything that can be checked without the GPU is checked first, so a typo costs nothing.
    std::filesystem::path output = options.output;
    OutputType type = outputType(output);
    io::checkNotAnInput(output, {options.model});
    VkExtent2D extent = parseSize("size", options.camera.size);
    const ResolvedParams resolved = resolveParams(options.params);
    printParamWarnings(resolved, "charcoal render");
    Params params = resolved.params;
    applyPaperOption(options.paper, type == OutputType::Exr, params);

    raster::Mesh mesh = raster::loadMesh(options.model, upAxis(options.camera));
    std::filesystem::path created = prepareOutputDirectory(output);
    double loadMs = millisecondsSince(start);

    auto deviceStart = std::chrono::steady_clock::now();
    offline::HeadlessDevice device = openDevice(options.device);
    DeviceGuard guard{device};
    checkExtentFits(device, extent, options.camera.size);
    auto encoding =
        type == OutputType::Png ? render::OutputEncoding::Srgb8 : render::OutputEncoding::LinearHalf;
    auto renderer =
        std::make_unique<render::OfflineRenderer>(device, extent, encoding, options.camera.samples, params);
    renderer->setMesh(mesh);
    double startupMs = millisecondsSince(deviceStart);

    render::RenderTimings timings;
    render::RenderedImage image =
        renderer->renderMesh(extent, options.camera.camera, params, &timings, options.dynamicPaper);
    renderer.reset();

    auto writeStart = std::chrono::steady_clock::now();
    io::writeAtomically(output, [&](const std::filesystem::path& temp) {
        if (type == OutputType::Png)
            io::writePng(temp, {image.width, image.height, std::move(image.rgba8)});
        else
            io::writeExrRgba(temp, {image.width, image.height, std::move(image.rgbaLinear)});
    });
    double writeMs = millisecondsSince(writeStart);
    checkValidation(device);

    if (options.timings) {
        std::printf("timings (ms): load %.1f, start-up %.1f, G-buffer pass %.1f, charcoal pass %.1f, "
                    "readback %.1f, %s write %.1f, total %.1f\n",
                    loadMs, startupMs, timings.gbufferMs, timings.charcoalMs, timings.readbackMs,
                    type == OutputType::Png ? "PNG" : "EXR", writeMs, millisecondsSince(start));
    }
    if (!options.quiet)
        std::printf("wrote %s (%ux%u) on %s%s\n", output.string().c_str(), extent.width, extent.height,
                    device.info.name.c_str(), createdNote(created).c_str());
    return kExitOk;
}

} // namespace

Command addRenderCommand(CLI::App& root) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* app = root.add_subcommand("render", "render a mesh as a charcoal drawing on paper");
    app->description(
        "Rasterizes MODEL into a G-buffer (world-space normals, Lambert intensity, surface UV, coverage) and "
        "runs\n"
        "the charcoal pass over it: contrast enhancement, noise indexing, smudge and the screen-space paper\n"
        "bump of Majumder & Gopi (NPAR 2002). The camera orbits the model's bounding sphere; the light is\n"
        "fixed in world space. Output type follows the extension: .png is 8-bit sRGB, .exr is half-float\n"
        "linear RGBA. Outputs are written atomically: a failed run leaves no file and never touches an\n"
        "existing one.");
    addModelArgument(*app, options->model);
    app->add_option("-o,--output", options->output,
                    "output image, .png or .exr (missing directories are created)")
        ->required()
        ->option_text("FILE");
    addCameraOptions(*app, options->camera);
    addPaperOption(*app, options->paper, "Output");
    app->add_flag("--dynamic-paper", options->dynamicPaper,
                  "magnify the page with the camera: it follows the orbit's centre, so --distance and --fov "
                  "zoom the page as they do the model while its tooth keeps its size on screen (frames of "
                  "a dolly then match; 'charcoal composite --dynamic-paper' of the same view anchored there "
                  "draws the same) [default: the page is fixed to the screen]")
        ->group("Output");
    addParamOptions(*app, options->params);
    addDeviceOptions(*app, options->device);
    app->add_flag("--timings", options->timings,
                  "print the time of each step (load, start-up, passes, write)");
    app->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    app->footer("Examples (any directory; glmark2-data's models):\n"
                "  charcoal render /usr/share/glmark2/models/bunny.obj -o out/bunny.png\n"
                "  charcoal render /usr/share/glmark2/models/horse.3ds -o out/horse.exr --size 1920x1080 "
                "--yaw 120 --ratio 0.4\n"
                "  charcoal render /usr/share/glmark2/models/bunny.obj -o out/dark.png --alpha 4.5 "
                "--light -1,1,0.5 --validate\n"
                "  charcoal render /usr/share/glmark2/models/bunny.obj -o out/sepia.png --preset sepia-conte "
                "--ratio 0.3\n"
                "  charcoal render /usr/share/glmark2/models/bunny.obj -o out/ink.exr --paper none   "
                "# the ink alone\n"
                "\n" +
                exitStatusHelp());
    return {app, [options] { return runRender(*options); }};
}

} // namespace charcoal::tools
