// The tone abstraction's second pass (shaders/tone_abstraction_columns.frag, passes/tone_abstraction.cpp):
// its binding and parameter block. The first pass (tone_abstraction_rows.frag) reads the G-buffer through
// the charcoal pass's own bindings and push block (charcoal_params.h), whose `abstraction` row these mirror.
#ifndef CHARCOAL_SHADERS_SHARED_ABSTRACTION_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_ABSTRACTION_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

// Output pixels per texel of the abstraction's images, along each axis: the blur is wide (sigma 8 px at
// 1080 lines) and its edges come back at full resolution in the upsampling (abstract_tone.glsl). Measured
// (tests/test_abstraction.cpp, docs/drawing.md): 3 keeps a step of tone and removes the ripples as well as
// 2 did, for a ninth of the texels; 4 softens a step 2 px out to 77 % of its contrast.
CHARCOAL_SHARED_CONST kAbstractionDownsample = 3;

CHARCOAL_SHARED_CONST kAbstractionBindingRows = 0; // the first pass's output (texelFetch)
CHARCOAL_SHARED_CONST kAbstractionBindingCount = 1;

struct AbstractionPushConstants {
    vec4 blur;   // as CharcoalPushConstants::abstraction: x 1 / (2 sigma^2) in pixels, y the taps' spacing in
                 // pixels, z the taps either side, w 1 / (2 sigma_range^2) of the intensity
                 // edge-stop (edge_stop.glsl)
    uvec4 frame; // x: unused, y: render width, z: render height, w: unused
};

CHARCOAL_SHARED_END
#endif
