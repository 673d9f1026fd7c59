// python/renderer.h — what the Python module's charcoal.Renderer does, in C++ and free of Python: one
// headless device and the pass's pipelines kept warm across calls, driving the same code as the command
// line (frames::decodeOpenFile and FrameRenderer for composite, render::OfflineRenderer for meshes), so a
// call draws the bytes the matching `charcoal` command writes. python/module.cpp binds it.
#pragma once

#include "charcoal/params.h"
#include "offline/device/headless_device.h"
#include "offline/frames/compositor.h"
#include "offline/io/exr_channels.h"
#include "offline/raster/camera.h"
#include "offline/raster/mesh.h"
#include "offline/render/offline_renderer.h"
#include "tools/charcoal/input_options.h"

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::python {

struct RendererOptions {
    std::optional<uint32_t> device; // a `charcoal devices` index; unset: $CHARCOAL_DEVICE, else the best
    bool validation = false;        // Khronos validation with synchronization validation
};

// The picture handed back: sRGB bytes (what a PNG of the drawing holds) or linear float RGBA (an EXR's).
enum class PixelFormat { Srgb8, LinearFloat };

struct Drawing {
    render::RenderedImage image;
    std::string description;           // composite: what was read ("nuke profile, intensity from beauty")
    std::vector<std::string> warnings; // what the command line would have warned of
};

struct CompositeRequest {
    tools::InputOptions read; // the composite command's input flags
    Params params;
    bool lightGiven = false;     // params.light wins over the file's light
    std::string paper = "drawn"; // --paper: the drawing, or its ink alone ("none")
    PixelFormat format = PixelFormat::Srgb8;
};

struct MeshRequest {
    VkExtent2D size{1024, 768};
    raster::CameraSettings camera;
    raster::UpAxis up = raster::UpAxis::Y;
    uint32_t samples = 4;
    bool dynamicPaper = false;
    std::string paper = "drawn";
    Params params;
    PixelFormat format = PixelFormat::Srgb8;
};

// Calls from several threads are taken one at a time (one queue, one command pool): each method holds the
// Renderer's lock while it works (the bindings release the GIL before taking it).
class Renderer {
public:
    explicit Renderer(const RendererOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    const offline::PhysicalDeviceInfo& deviceInfo() const { return device_.info; }

    // `charcoal composite` of one file, open on disk or in memory. Throws charcoal::Error naming the file.
    Drawing composite(const io::ExrFile& file, const CompositeRequest& request);
    // `charcoal render`: the model drawn (its mesh kept while the path is the same).
    Drawing render(const std::filesystem::path& model, const MeshRequest& request);
    // `charcoal gbuffer`: the model's G-buffer, as its EXR would hold it (light: request.params.light).
    render::HostGBuffer gbuffer(const std::filesystem::path& model, const MeshRequest& request);

    // `charcoal ARGS...` in this process, `composite` drawing on this Renderer's device: the command line's
    // flags, files, messages (on the process's stdout and stderr) and exit status, without starting a
    // process or a device (the Dask farm driver's workers run their chunks so).
    int run(const std::vector<std::string>& args);

    // Throws charcoal::Error when the validation layers have reported anything since the last call.
    void checkValidation();

private:
    std::mutex mutex_;
    offline::HeadlessDevice device_;
    size_t validationSeen_ = 0;
    std::unique_ptr<frames::FrameRenderer> composite_[2]; // by PixelFormat
    // The model last loaded, once for both pixel formats; `loads` counts the loads, so each renderer knows
    // whether it holds the current mesh.
    struct LoadedModel {
        std::filesystem::path path;
        raster::UpAxis up = raster::UpAxis::Y;
        raster::Mesh mesh;
        uint64_t loads = 0;
    };
    LoadedModel model_;
    struct MeshRenderer {
        std::unique_ptr<render::OfflineRenderer> renderer;
        VkExtent2D extent{0, 0};
        uint32_t samples = 0;
        uint64_t uploaded = 0; // the LoadedModel::loads whose mesh it holds
    };
    MeshRenderer mesh_[2]; // by PixelFormat

    MeshRenderer& meshRenderer(const std::filesystem::path& model, const MeshRequest& request);
};

} // namespace charcoal::python
