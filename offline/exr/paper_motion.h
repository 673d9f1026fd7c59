// offline/exr/paper_motion.h — dynamic paper for EXR sequences: each frame's page follows a world-space
// anchor seen through the frame's camera, its file's worldToNDC or a camera track's (`charcoal composite
// --dynamic-paper`; the computation is offline/raster/paper_follow.h, docs/composite.md "Dynamic paper"),
// and turns with the camera's roll. From the frame's own
// camera alone, so a farm chunk draws every frame as the whole shot does.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/exr/surface_position.h"
#include "offline/io/exr_channels.h"

#include <optional>

namespace charcoal::exr {

struct PaperFollowSettings {
    Vec3 anchor{0.0f, 0.0f, 0.0f}; // --paper-anchor: the world point the page stays under
    // --paper-up: the world direction the page's roll is measured from (raster::followRoll), OpenEXR's
    // and most renderers' +Y by default (Blender's world is +Z up); none: the page never turns.
    std::optional<Vec3> up = Vec3{0.0f, 1.0f, 0.0f};
};

// The page's motion for `file`'s frame seen through `camera` (its header's, or a camera track's frame):
// all of it from the worldToNDC, the roll too. Throws charcoal::Error naming the file when there is no
// worldToNDC, when the anchor is behind the camera or on its plane in this frame, when the page cannot
// follow it (an offset beyond charcoal::kMaxPaperOffset, a zoom beyond kMaxPaperZoom), or when the camera
// looks along `up`, where its roll is undefined.
PaperMotion paperMotionFromCamera(const io::ExrFile& file, const CameraMatrices& camera,
                                  const PaperFollowSettings& follow);

} // namespace charcoal::exr
