#include "tools/charcoal/camera_options.h"

#include "tools/charcoal/cli_common.h"

#include <CLI/CLI.hpp>
#include <optional>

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
    // Checked here, not only by raster::frameCamera, so that a bad value is a usage error naming its flag.
    auto angle = [](const std::string& flag, const std::string& what) {
        const std::string bound = std::to_string(long(raster::kMaxCameraAngleDegrees));
        return finiteIn(flag, -raster::kMaxCameraAngleDegrees, raster::kMaxCameraAngleDegrees, false,
                        "the camera's " + what + " must be between -" + bound + " and " + bound +
                            " degrees (past that a float no longer holds a hundredth of a degree)");
    };
    app.add_option("--yaw", options.camera.yawDegrees, "camera yaw about +Y, degrees [default 30]")
        ->check(angle("--yaw", "yaw"))
        ->option_text("DEG")
        ->group(group);
    app.add_option("--pitch", options.camera.pitchDegrees,
                   "camera pitch above the horizon, degrees [default 15]")
        ->check(angle("--pitch", "pitch"))
        ->option_text("DEG")
        ->group(group);
    app.add_option(
           "--roll", options.camera.rollDegrees,
           "camera roll about its view axis, degrees; positive turns the picture clockwise [default 0]")
        ->check(angle("--roll", "roll"))
        ->option_text("DEG")
        ->group(group);
    app.add_option("--distance", options.camera.distance,
                   "camera distance from the model's centre in bounding radii: 0 fits the model, else "
                   "finite and > 1 (outside its bounding sphere) [default 0]")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                std::optional<float> value = parseFloat(text);
                if (value && (*value == 0 || *value > 1)) return {};
                return "--distance " + text +
                       ": expected 0 (fit the model) or a finite distance > 1 bounding radii (outside the "
                       "model's bounding sphere)";
            },
            "RADII"))
        ->option_text("RADII")
        ->group(group);
    app.add_option("--fov", options.camera.fovYDegrees,
                   "vertical field of view, degrees, between 1 and 170 exclusive [default 30]")
        ->check(finiteIn("--fov", 1, 170, true,
                         "the vertical field of view must be between 1 and 170 degrees, exclusive"))
        ->option_text("DEG")
        ->group(group);
}

raster::UpAxis upAxis(const CameraOptions& options) {
    return options.up == "z" ? raster::UpAxis::Z : raster::UpAxis::Y;
}

} // namespace charcoal::tools
