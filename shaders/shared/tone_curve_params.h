// The coherent grain's tone curve (shaders/tone_curve.frag, passes/tone_curve.cpp): for each enhanced tone
// E = i / (size - 1), the grain's threshold in the Gaussian field and the depth of its ink. It depends on
// alpha only, so it is baked into a 256-texel strip when alpha changes and the charcoal pass interpolates
// two texels of it instead of evaluating the curve per pixel.
#ifndef CHARCOAL_SHADERS_SHARED_TONE_CURVE_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_TONE_CURVE_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

CHARCOAL_SHARED_CONST kToneCurveSize = 256;

struct ToneCurvePushConstants {
    vec4 tone; // x: alpha (the contrast exponent), yzw: unused
};

CHARCOAL_SHARED_END
#endif
