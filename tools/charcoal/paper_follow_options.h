// tools/charcoal/paper_follow_options.h — what an EXR's page follows with --dynamic-paper, shared by
// `charcoal composite` and the viewer: --paper-anchor, --paper-up, and --camera-track for files that carry
// no camera (docs/composite.md, "Dynamic paper" and "Camera tracks").
#pragma once

#include "offline/exr/camera_track.h"
#include "offline/exr/paper_motion.h"

#include "tools/charcoal/cli_fwd.h"

#include <memory>
#include <optional>
#include <string>

namespace charcoal::tools {

struct PaperFollowOptions {
    std::string anchor, up, cameraTrack; // empty: not given
};

// Adds --paper-anchor and --paper-up to `followGroup`, --camera-track to `cameraGroup`.
void addPaperFollowOptions(CLI::App& app, PaperFollowOptions& options, const std::string& followGroup,
                           const std::string& cameraGroup);

// The anchor and the up given (defaults: the world origin, +Y; "none": no roll). Throws UsageError naming
// the flag for a value that is not three finite numbers, or a zero up.
exr::PaperFollowSettings paperFollowSettings(const PaperFollowOptions& options);

// The track of --camera-track, loaded (null without the flag). Throws charcoal::Error naming the file: bad
// input, not a usage error.
std::shared_ptr<const exr::CameraTrack> loadCameraTrack(const PaperFollowOptions& options);

} // namespace charcoal::tools
