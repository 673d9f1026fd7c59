// The drawing's parameter block (the coherent model's layers, docs/drawing.md): the key, the lines, the
// marks, the figure and ground and the page, as a uniform buffer beside the charcoal pass's push constants,
// which are full at the 128 bytes every device guarantees. One definition for GLSL (shaders/charcoal.frag,
// shaders/tone_abstraction_rows.frag) and C++ (passes/drawing_uniforms.cpp, which static_asserts it). Plain
// vec4 rows, so std140 and the C++ layout agree without padding rules.
#ifndef CHARCOAL_SHADERS_SHARED_DRAWING_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_DRAWING_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

// The tooth as the stick meets it (marks.glsl): the page's fine height averaged over 2 kToothAlongHalfTaps + 1
// pixels kToothAlongStep apart along the stroke, so the valleys it skips are streaks the way the stroke runs
// (tests/test_paper.cpp takes the same mean).
CHARCOAL_SHARED_CONST kToothAlongHalfTaps = 2;
CHARCOAL_SHARED_FLOAT kToothAlongStep = 2.0f;
// Of that height the stick meets only the page's fine grain: less the height's mean over the four pixels
// kToothFineReach away (a high pass), times kToothFine (in the fine height's deviations), so it skips the
// small pits along the stroke, many of them, and not the page's broad valleys, which the darks showed as
// "random white blotches ... like noise" (every judge of panels 21 to 25; panel 26 put the fine pits first
// in all nine rankings, docs/drawing.md).
CHARCOAL_SHARED_CONST kToothFineReach = 3;
CHARCOAL_SHARED_FLOAT kToothFine = 1.3f;

// How much a full contact accent takes off the intensity (in its oversaturated units, before the tone
// curve) at Params::contact 1: a lit floor at the foot of a box drawn near the darkest (blind panel 29).
CHARCOAL_SHARED_FLOAT kContactDarkness = 1.2f;

struct DrawingUniforms {
    // The key (key.glsl): intensity -> value. x: 2^exposure; y: the value curve's exponent (1 / the key's
    // gamma); z: 1 when the white and black points are the frame's (the key image, tone_key.frag), 0 for
    // keyPoints'; w: how much form shadows are held at a half-tone (Params::formShadows).
    vec4 key;
    // The manual key: x the black point, y 1 / (white point - black point), z the white point, w unused.
    vec4 keyPoints;
    // The lines (lines.glsl). x: weight (0: none); y: the reach of their outer taps, whole output pixels,
    // at least 2; z: how much of that band a line in the darks fills (its width over the reach, at least
    // 0.25); w: how much they break up toward the light, 0 to 1.
    vec4 lines;
    // x: the wobble's amplitude, output pixels; y: the creases' weight beside the contours'; z: the cosine
    // of the angle between two normals that makes a crease; w: the depth step, relative to the depth, that
    // makes an occluding contour.
    vec4 lineShape;
    // The marks (marks.glsl). x: how much of the tone they lay (0: the isotropic grain); y: their spacing
    // across, output pixels; z: their half-length; w: how much they follow the form (0: the hand's angle).
    vec4 marks;
    // x, y: the hand's direction on screen (cos, sin of the stroke angle, y up); z: the angle's jitter
    // from patch to patch, radians; w: output pixels per pixel of a 1080-line image.
    vec4 hand;
    // The figure and ground (figure_ground.glsl). x: how much lighter the ground is; y: the focus depth
    // (0: the depth at the frame's centre); z: 1 / the focus range in stops; w: how dark the ground's
    // lights are drawn (the toned page behind the subject).
    vec4 ground;
    // The page. x: how much of the lit relief shows on bare paper (0: flat in the paper colour); y: how
    // much the medium skips the paper's valleys (the tooth); z: 1 on laid paper (its ribs, not the stroke,
    // decide where the stick skips), 0 on wove; w: how far in the ground is left unfinished
    // (Params::vignette; figure_ground.glsl), 0: drawn to the frame's edges.
    vec4 page;
    // What is read in the view depth's geometry. x: how much a contact's hollow darkens the intensity
    // (Params::contact times kContactDarkness; contact.glsl); y: how much the ground's strokes run with its
    // planes (Params::strokePlanes; strokeDirection in charcoal.frag); z: how much the subject's wrap round
    // its forms (Params::strokeWrap, the same); w: how dark the shadow under a subject standing on bare
    // paper (Params::groundShadow; pageShadow in figure_ground.glsl).
    vec4 geometry;
};

CHARCOAL_SHARED_END
#endif
