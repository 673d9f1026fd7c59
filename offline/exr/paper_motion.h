// offline/exr/paper_motion.h — dynamic paper for EXR sequences: how far each frame's page slides, from the
// camera the file records (`charcoal composite --dynamic-paper`; docs/composite.md, "Dynamic paper").
//
// The page follows one world-space point, the anchor: the offset is where the anchor lands on this frame,
// from the file's worldToNDC, minus the display window's centre. It depends on the frame's own file alone
// (no history from earlier frames, unlike an accumulated 2D motion), so a farm chunk draws every frame as
// the whole shot does. A camera orbiting the anchor keeps it at the centre: the page holds still and the
// model turns on it; a camera that pans carries the page along with what is drawn on it.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/io/exr_channels.h"

namespace charcoal::exr {

// The offset for FrameInfo::paperOffset, in output pixels (+x right, +y down). Throws charcoal::Error
// naming the file when part `part` has no worldToNDC attribute, when the anchor is behind the camera or on
// its plane in this frame, or when it lands more than charcoal::kMaxPaperOffset pixels away.
Vec2 paperOffsetFromCamera(const io::ExrFile& file, int part, Vec3 anchor);

} // namespace charcoal::exr
