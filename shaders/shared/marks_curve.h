// The marks' tone curve (shaders/marks.glsl): the darkness the strokes are laid at for each darkness to
// draw, at 0, 0.1 ... 1, so that the strokes' mean ink is the darkness to draw up to what their layers
// reach at full pressure, fading to none in the lights, which the smudged tone carries alone. Measured on a
// flat, evenly keyed quad: `charcoal_bench_drawing --marks-curve` prints the marks' mean ink at each step
// of tone under this table and the table that would draw the target (re-run it until it stops changing).
// One definition for the shader and the benchmark.
#ifndef CHARCOAL_SHADERS_SHARED_MARKS_CURVE_H
#define CHARCOAL_SHADERS_SHARED_MARKS_CURVE_H

#include "shared_types.h"

#define CHARCOAL_MARKS_CURVE 0.000, 0.000, 0.107, 0.483, 0.708, 0.762, 0.823, 0.880, 0.938, 1.000, 1.000

CHARCOAL_SHARED_BEGIN
CHARCOAL_SHARED_CONST kMarksCurveSteps = 11;
#ifdef __cplusplus
inline constexpr float kMarksCurve[kMarksCurveSteps] = {CHARCOAL_MARKS_CURVE};
#else
const float kMarksCurve[kMarksCurveSteps] = float[](CHARCOAL_MARKS_CURVE);
#endif

// The mean ink the marks aim at for a darkness d: d itself, faded out below a quarter (the lights are the
// smudged tone's alone).
CHARCOAL_SHARED_FUNC float marksTarget(float darkness) {
    float t = (darkness - 0.18f) / (0.4f - 0.18f);
    t = t < 0.0f ? 0.0f : t > 1.0f ? 1.0f : t;
    return darkness * t * t * (3.0f - 2.0f * t);
}
CHARCOAL_SHARED_END
#endif
