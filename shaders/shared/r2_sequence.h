// The R2 low-discrepancy sequence (Roberts, 2018): point n is fract(n * (kR2StepX, kR2StepY)), the steps
// 1/g and 1/g^2 for g the plastic number. Each octave of the coherent grain's field (grain_coherent.glsl)
// and of the moving page (passes/paper_bake.cpp) is shifted by its octave's point, so no two octaves line
// up and an octave keeps its texels as a blend moves between octaves.
#ifndef CHARCOAL_SHADERS_SHARED_R2_SEQUENCE_H
#define CHARCOAL_SHADERS_SHARED_R2_SEQUENCE_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

CHARCOAL_SHARED_FLOAT kR2StepX = 0.7548776662f;
CHARCOAL_SHARED_FLOAT kR2StepY = 0.5698402910f;

CHARCOAL_SHARED_END
#endif
