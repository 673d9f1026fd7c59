#include "tools/charcoal/camera_options.h"

namespace charcoal::tools {

void addModelArgument(CLI::App& app, std::string& model) {
    app.add_option("model", model,
                   "mesh file: OBJ, 3DS, PLY, glTF, FBX, ... (anything assimp reads; imported in a child "
                   "process, at most 10 s)")
        ->required()
        ->option_text("MODEL");
}

void addCameraOptions(CLI::App& app, CameraOptions& options) {
    app.add_option("--size", options.size, "image size in pixels, at most 16384 per side [default 1024x768]")
        ->option_text("WxH");
    app.add_option("--samples", options.samples,
                   "rasterization samples per pixel: 1, 2, 4, 8 or 16 where the device offers them (every "
                   "Vulkan device offers 1 and 4); more give silhouettes fractional coverage, antialiased "
                   "[default 4]")
        ->check(CLI::IsMember({1u, 2u, 4u, 8u, 16u}))
        ->option_text("N");
    const char* group = "Camera";
    app.add_option("--up", options.up, "the model's up axis: y, or z for Z-up exports [default y]")
        ->check(CLI::IsMember({"y", "z"}))
        ->option_text("AXIS")
        ->group(group);
    app.add_option("--yaw", options.camera.yawDegrees, "camera yaw about +Y, degrees [default 30]")
        ->option_text("DEG")
        ->group(group);
    app.add_option("--pitch", options.camera.pitchDegrees,
                   "camera pitch above the horizon, degrees [default 15]")
        ->option_text("DEG")
        ->group(group);
    app.add_option(
           "--roll", options.camera.rollDegrees,
           "camera roll about its view axis, degrees; positive turns the picture clockwise [default 0]")
        ->option_text("DEG")
        ->group(group);
    app.add_option("--distance", options.camera.distance,
                   "camera distance from the model's centre in bounding radii, > 1 [default: fit the model]")
        ->option_text("RADII")
        ->group(group);
    app.add_option("--fov", options.camera.fovYDegrees, "vertical field of view, degrees [default 30]")
        ->option_text("DEG")
        ->group(group);
}

raster::UpAxis upAxis(const CameraOptions& options) {
    return options.up == "z" ? raster::UpAxis::Z : raster::UpAxis::Y;
}

} // namespace charcoal::tools
