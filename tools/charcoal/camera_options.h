// tools/charcoal/camera_options.h — the model, size and orbit-camera flags of commands that rasterize a mesh
// (`charcoal render`, `charcoal gbuffer`, the viewer): one set of names and defaults for all of them.
#pragma once

#include "offline/raster/camera.h"
#include "offline/raster/mesh.h"

#include "tools/charcoal/cli_fwd.h"

#include <string>

namespace charcoal::tools {

struct CameraOptions {
    std::string size = "1024x768";
    std::string up = "y";
    raster::CameraSettings camera;
    uint32_t samples = 4; // rasterization samples per pixel: fractional coverage at silhouettes
};

// --size, --up, --yaw, --pitch, --distance, --fov, --samples.
void addCameraOptions(CLI::App& app, CameraOptions& options);

// The required positional MODEL: a mesh file, imported in a child process (offline/raster/isolated_import.h).
void addModelArgument(CLI::App& app, std::string& model);

raster::UpAxis upAxis(const CameraOptions& options);

} // namespace charcoal::tools
