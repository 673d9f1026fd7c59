// offline/raster/paper_follow.h — dynamic paper from a camera: the PaperMotion that keeps the page under one
// world-space point, the anchor (docs/composite.md, "Dynamic paper"). One computation for every tool:
// `charcoal composite --dynamic-paper` (the EXR's worldToNDC), `charcoal render --dynamic-paper` and the
// viewer (the orbit camera, anchored on the model's centre).
//
//   offset  where the anchor lands, minus the picture's centre: the page's fixed point is on the anchor;
//   zoom    how large the camera shows the anchor's surroundings: the pixels per world unit there along the
//           image plane (the geometric mean of the projection's two scales), per pixel of image height, so
//           a dolly or a longer lens magnifies the page as it does the scene, a pan leaves it as it is, and
//           the same view at another resolution gets the same page;
//   roll    how far the camera has turned about its view axis, measured from a world direction called
//           up (followRoll): the page turns as the picture does. The projection says where the camera's
//           right and down point in the world; the up is the caller's convention.
// Each depends on this view alone, not on earlier frames, so any subset of a sequence's frames gets the
// pages the whole sequence gets.
#pragma once

#include "charcoal/charcoal.h"
#include "offline/raster/camera.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace charcoal::raster {

enum class PaperFollowProblem {
    None,
    BehindCamera,   // the anchor is on or behind the camera's plane: it has no place on the picture
    OffsetTooLarge, // it lands more than kMaxPaperOffset pixels from the centre
    ZoomOutOfRange, // it is shown beyond 2^20 times larger or smaller than an image height per unit
};

struct PaperFollow {
    PaperMotion motion;
    PaperFollowProblem problem = PaperFollowProblem::None;
    double pixelsPerUnit = 0; // the scale the zoom comes from, for messages
};

// `worldToNdc` maps world points (column vectors) to NDC (0, 0) at the picture's top-left corner, (1, 1)
// at its bottom-right, after the division by w; `extent` is the picture's size in pixels.
PaperFollow followPaper(const glm::dmat4& worldToNdc, glm::dvec3 anchor, VkExtent2D extent);

// The roll that keeps the page turned with the picture: the angle, clockwise on the screen, from the
// picture's up to where the world's `up` points on it, atan2(u.x, u.y) for u = up in the camera's axes
// (x right, y up on the picture). The axes come from `worldToNdc` itself (as followPaper's): its x and y
// rows without their part along the view (the w row), so a principal point off the centre or pixels that
// are not square change nothing. A pan or a tilt keeps the roll; a roll of the camera changes it by as
// much. Empty when the camera looks along `up` within half a degree, where the angle is undefined (an
// overhead camera: measure the roll from a horizontal direction instead). Below 1e-6 radians it is 0, so
// a level camera's page is the unturned one bit for bit.
std::optional<float> followRoll(const glm::dmat4& worldToNdc, glm::dvec3 up);

// The orbit camera's motion (`charcoal render --dynamic-paper`, the viewer): followPaper anchored on
// `anchor` (the orbit's centre) through its projection, turned by its roll from world +Y (followRoll; 0
// looking straight down or up, where an orbit has no up on the screen). The same numbers as composite's
// for the G-buffer `charcoal gbuffer` writes of this view.
PaperFollow followOrbit(const Camera& camera, glm::vec3 anchor, VkExtent2D extent);

// The camera's world-to-NDC in that convention (its Vulkan clip space mapped to [0, 1]).
glm::mat4 worldToNdc(const Camera& camera);

} // namespace charcoal::raster
