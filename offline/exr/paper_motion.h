// offline/exr/paper_motion.h — dynamic paper for EXR sequences: each frame's page follows a world-space
// anchor seen through the file's own worldToNDC (`charcoal composite --dynamic-paper`; the computation is
// offline/raster/paper_follow.h, docs/composite.md "Dynamic paper"). From the frame's own file alone, so a
// farm chunk draws every frame as the whole shot does.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/io/exr_channels.h"

namespace charcoal::exr {

// Throws charcoal::Error naming the file when part `part` has no worldToNDC attribute, when the anchor is
// behind the camera or on its plane in this frame, or when the page cannot follow it (an offset beyond
// charcoal::kMaxPaperOffset, a zoom beyond kMaxPaperZoom).
PaperMotion paperMotionFromCamera(const io::ExrFile& file, int part, Vec3 anchor);

} // namespace charcoal::exr
