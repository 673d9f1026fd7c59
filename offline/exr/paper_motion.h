// offline/exr/paper_motion.h — dynamic paper for EXR sequences: how each frame's page moves, from the camera
// the file records (`charcoal composite --dynamic-paper`; docs/composite.md, "Dynamic paper").
//
// The page follows one world-space point, the anchor, seen through the file's worldToNDC:
//   offset  where the anchor lands on this frame, minus the display window's centre;
//   zoom    how large the camera shows the anchor's neighbourhood: the pixels per world unit there along
//           the image plane (the geometric mean of the projection's two scales), per pixel of image
//           height, so a dolly towards the anchor or a longer lens magnifies the page as it does the scene,
//           a pan leaves it as it is, and the same shot at another resolution gets the same page;
//   roll    not followed (0): a worldToNDC alone does not say which way is up.
// Each depends on the frame's own file alone (no history from earlier frames, unlike an accumulated 2D
// motion), so a farm chunk draws every frame as the whole shot does. A camera orbiting the anchor keeps it
// at the centre and at the same distance: the page holds still and the model turns on it.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/io/exr_channels.h"

namespace charcoal::exr {

// Throws charcoal::Error naming the file when part `part` has no worldToNDC attribute, when the anchor is
// behind the camera or on its plane in this frame, or when the offset or the zoom is beyond what the page
// can follow (charcoal::kMaxPaperOffset, kMaxPaperZoom).
PaperMotion paperMotionFromCamera(const io::ExrFile& file, int part, Vec3 anchor);

} // namespace charcoal::exr
