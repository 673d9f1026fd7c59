// charcoal sweep INPUT -o SHEET.png --vary NAME=VALUES [--vary NAME=VALUES]: one drawing per value (or per
// pair of values, as a grid) on one labelled contact sheet, for picking a parameter's value by eye.
#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/contact_sheet.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/sweep_axis.h"

#include "offline/frames/compositor.h"
#include "offline/io/atomic_file.h"
#include "offline/io/file_names.h"
#include "offline/io/png.h"
#include "offline/render/offline_renderer.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>

namespace charcoal::tools {

namespace {

constexpr const char* kDefaultCellSize = "256x192";
constexpr size_t kMaxColumnsOfOneAxis = 8;

struct SweepOptions {
    std::string input, output;
    std::vector<std::string> vary;
    size_t columns = 0; // 0: every value of one axis in a row (up to kMaxColumnsOfOneAxis)
    CameraOptions camera;
    ParamOptions params;
    DeviceOptions device;
    bool quiet = false;
    CLI::App* app = nullptr;
};

bool isExrPath(const std::string& path) {
    return io::lowercaseExtension(path) == ".exr";
}

struct Cell {
    Params params;
    std::vector<std::string> caption;
};

// Axis 0 across, axis 1 down: cell (column i, row j) takes value i of axis 0 and value j of axis 1.
std::vector<Cell> planCells(const std::vector<SweepAxis>& axes, const Params& base) {
    std::vector<Cell> cells;
    const size_t rows = axes.size() > 1 ? axes[1].values.size() : 1;
    for (size_t j = 0; j < rows; ++j)
        for (size_t i = 0; i < axes[0].values.size(); ++i) {
            Cell cell{base, {axes[0].name + " " + axes[0].labels[i]}};
            axes[0].values[i](cell.params);
            if (axes.size() > 1) {
                axes[1].values[j](cell.params);
                cell.caption.push_back(axes[1].name + " " + axes[1].labels[j]);
            }
            if (std::string problem = validateParams(cell.params); !problem.empty())
                throw UsageError("the sweep's cell " + cell.caption.front() +
                                 (axes.size() > 1 ? ", " + cell.caption.back() : "") + " gives " + problem);
            cells.push_back(std::move(cell));
        }
    return cells;
}

// The drawings, in the cells' order: meshes through render::OfflineRenderer as `charcoal render` draws
// them, EXR files through the compositor as `charcoal composite` does.
std::vector<SheetCell> drawCells(const SweepOptions& options, const std::vector<Cell>& cells, bool lightGiven,
                                 bool lightVaries) {
    std::vector<SheetCell> drawn;
    if (isExrPath(options.input)) {
        frames::CompositeSettings settings;
        settings.params = cells.front().params;
        if (lightGiven) settings.interpretation.light = settings.params.light;
        frames::DecodedFrame frame =
            frames::decodeFrame(options.input, exr::CameraTrack::kSingleFileFrame, settings);
        offline::HeadlessDevice device = openDevice(options.device);
        DeviceGuard guard{device};
        {
            frames::FrameRenderer renderer(device, render::OutputEncoding::Srgb8);
            for (const Cell& cell : cells) {
                // The renderer lights the frame with the light decoding chose; a swept light is the cell's.
                if (lightVaries) frame.gbuffer.light = cell.params.light;
                frames::RenderedFrame image = renderer.render(frame, cell.params);
                drawn.push_back(
                    {image.image.width, image.image.height, std::move(image.image.rgba8), cell.caption});
            }
        }
        checkValidation(device);
        return drawn;
    }
    VkExtent2D extent = parseSize("size", options.camera.size);
    raster::Mesh mesh = raster::loadMesh(options.input, upAxis(options.camera));
    offline::HeadlessDevice device = openDevice(options.device);
    DeviceGuard guard{device};
    checkExtentFits(device, extent, options.camera.size);
    {
        render::OfflineRenderer renderer(device, extent, render::OutputEncoding::Srgb8);
        renderer.setMesh(mesh);
        for (const Cell& cell : cells) {
            render::RenderedImage image = renderer.renderMesh(extent, options.camera.camera, cell.params);
            drawn.push_back({image.width, image.height, std::move(image.rgba8), cell.caption});
        }
    }
    checkValidation(device);
    return drawn;
}

int runSweep(const SweepOptions& options) {
    if (options.vary.empty() || options.vary.size() > 2)
        throw UsageError("give one --vary (a row) or two (a grid), got " +
                         std::to_string(options.vary.size()));
    std::vector<SweepAxis> axes;
    for (const std::string& text : options.vary)
        axes.push_back(parseSweepAxis(text));
    if (axes.size() == 2 && axes[0].name == axes[1].name)
        throw UsageError("both --vary name " + axes[0].name + ": a grid needs two parameters");
    std::filesystem::path output = options.output;
    if (io::lowercaseExtension(output) != ".png")
        throw UsageError("output '" + options.output + "': a contact sheet is a .png file");
    const bool exr = isExrPath(options.input);
    if (exr && options.app->get_option("--size")->count() > 0)
        throw UsageError("--size: an EXR's cells have the file's own size");
    if (!exr) parseSize("size", options.camera.size);
    ResolvedParams params = resolveParams(options.params);
    printParamWarnings(params, "charcoal sweep");
    std::vector<Cell> cells = planCells(axes, params.params);
    // Each cell in the colours `charcoal render` would give its own flags: where no colour is chosen (by a
    // flag, the preset or an axis), a cell whose axis turns the grain to classic or the medium to light takes
    // that look's colours, and one turned back takes Params{}'.
    const bool coloursGiven =
        params.coloursGiven || std::any_of(axes.begin(), axes.end(), [](const SweepAxis& a) {
            return a.name.rfind("ink-color", 0) == 0 || a.name.rfind("paper-color", 0) == 0;
        });
    if (!coloursGiven)
        for (Cell& cell : cells) {
            cell.params.inkColor = Params{}.inkColor;
            cell.params.paperColor = Params{}.paperColor;
            applyOwnColours(cell.params, false);
        }
    const bool lightVaries =
        std::any_of(axes.begin(), axes.end(), [](const SweepAxis& a) { return a.movesLight; });

    std::vector<SheetCell> drawn = drawCells(options, cells, params.lightGiven, lightVaries);
    size_t columns = axes.size() > 1   ? axes[0].values.size()
                     : options.columns ? options.columns
                                       : std::min(cells.size(), kMaxColumnsOfOneAxis);
    std::string title = std::filesystem::path(options.input).filename().string() + ": " + axes[0].name;
    if (axes.size() > 1) title += " across, " + axes[1].name + " down";
    if (params.preset) title += "  (preset " + options.params.preset + ")";
    Canvas sheet = layoutSheet(drawn, columns, title);

    std::string created = createdNote(prepareOutputDirectory(output));
    io::writeAtomically(output, [&](const std::filesystem::path& temp) {
        io::writePng(temp, {sheet.width, sheet.height, std::move(sheet.rgba)});
    });
    if (!options.quiet)
        std::printf("wrote %s (%ux%u, %zu drawings of %ux%u)%s\n", output.string().c_str(), sheet.width,
                    sheet.height, drawn.size(), drawn.front().width, drawn.front().height, created.c_str());
    return kExitOk;
}

} // namespace

Command addSweepCommand(CLI::App& root) {
    auto options = std::make_shared<SweepOptions>();
    CLI::App* app = root.add_subcommand("sweep", "a labelled contact sheet of parameter values");
    options->app = app;
    options->camera.size = kDefaultCellSize;
    app->description(
        "Draws INPUT once per value of a parameter (one --vary: a row) or per pair of values (two --vary: a\n"
        "grid, the first across, the second down) and lays the drawings out on one PNG, each labelled with\n"
        "its values, for picking values by eye. INPUT is a mesh (drawn as 'charcoal render' draws it, each\n"
        "drawing --size) or an EXR G-buffer (drawn as 'charcoal composite' does, at the file's size). The\n"
        "other parameters come from --preset and the parameter flags, as for render.\n"
        "VALUES: A..B:N (N evenly spaced, default 5), a list 0.2,0.4,0.8; NAME.x/.y/.z varies one component\n"
        "of a vector (light.y=-1..1:3), whole vectors are separated by ';'; choices by name (grain=all);\n"
        "seed=1..4.");
    app->add_option("input", options->input, "mesh file (anything assimp reads) or EXR G-buffer")
        ->required()
        ->option_text("INPUT");
    app->add_option("-o,--output", options->output,
                    "the contact sheet, .png (missing directories are created)")
        ->required()
        ->option_text("FILE");
    app->add_option("--vary", options->vary, "a parameter and its values, e.g. ratio=0..1:5 (once or twice)")
        ->required()
        ->option_text("NAME=VALUES");
    app->add_option("--columns", options->columns, "drawings per row with one --vary [default: all, up to 8]")
        ->check(CLI::Range(size_t(1), kMaxSweepValues))
        ->option_text("N");
    addCameraOptions(*app, options->camera);
    app->get_option("--size")->description("size of each mesh drawing [default " +
                                           std::string(kDefaultCellSize) + "]");
    addParamOptions(*app, options->params);
    addDeviceOptions(*app, options->device);
    app->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    app->footer(
        "Examples (from the source tree's root):\n"
        "  charcoal sweep /usr/share/glmark2/models/bunny.obj -o out/ratio.png --vary ratio=0..1:5\n"
        "  charcoal sweep /usr/share/glmark2/models/bunny.obj -o out/grid.png --vary "
        "ratio=0.2,0.5,0.8 --vary alpha=1..4:4\n"
        "  charcoal sweep tests/data/blender/cycles_multilayer.exr -o out/exposure.png "
        "--vary exposure=-1..1:3\n"
        "  charcoal sweep tests/data/blender/cycles_multilayer.exr -o out/grains.png --vary grain=all "
        "--preset sepia-conte\n"
        "\n" +
        exitStatusHelp());
    return {app, [options] { return runSweep(*options); }};
}

} // namespace charcoal::tools
