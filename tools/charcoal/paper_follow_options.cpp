#include "tools/charcoal/paper_follow_options.h"

#include "tools/charcoal/cli_common.h"

#include <CLI/CLI.hpp>
#include <vector>

namespace charcoal::tools {

void addPaperFollowOptions(CLI::App& app, PaperFollowOptions& options, const std::string& followGroup,
                           const std::string& cameraGroup) {
    app.add_option("--paper-anchor", options.anchor,
                   "the world-space point the page follows with --dynamic-paper; in front of the camera in "
                   "every frame [default 0,0,0]")
        ->option_text("X,Y,Z")
        ->group(followGroup);
    app.add_option("--paper-up", options.up,
                   "the world direction the page's roll is measured from with --dynamic-paper, or none "
                   "for a page that never turns; a camera looking along it has no roll (an overhead "
                   "shot: give a horizontal one) [default 0,1,0; Blender's world: 0,0,1]")
        ->option_text("X,Y,Z|none")
        ->group(followGroup);
    app.add_option("--camera-track", options.cameraTrack,
                   "the shot's camera frame by frame, for files whose headers have none (Blender 3.4's): "
                   "JSON with each frame's worldToCamera and worldToNDC (docs/composite.md; the Blender "
                   "add-on writes it); wins over the files' attributes")
        ->option_text("FILE")
        ->group(cameraGroup);
}

exr::PaperFollowSettings paperFollowSettings(const PaperFollowOptions& options) {
    exr::PaperFollowSettings follow;
    if (!options.anchor.empty()) {
        const std::vector<float> p = parseNumbers("paper-anchor", options.anchor, 3);
        follow.anchor = Vec3{p[0], p[1], p[2]};
    }
    if (options.up == "none") {
        follow.up.reset();
    } else if (!options.up.empty()) {
        const std::vector<float> p = parseNumbers("paper-up", options.up, 3);
        if (!(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > 1e-12f))
            throw UsageError("--paper-up " + options.up +
                             ": expected a direction, not a zero vector (or none)");
        follow.up = Vec3{p[0], p[1], p[2]};
    }
    return follow;
}

std::shared_ptr<const exr::CameraTrack> loadCameraTrack(const PaperFollowOptions& options) {
    if (options.cameraTrack.empty()) return nullptr;
    return std::make_shared<const exr::CameraTrack>(exr::CameraTrack::load(options.cameraTrack));
}

} // namespace charcoal::tools
