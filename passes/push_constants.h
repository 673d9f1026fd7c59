// A frame's Params as the charcoal pass's push constants (shaders/shared/charcoal_params.h).
#pragma once

#include "charcoal/charcoal.h"

#include "shaders/shared/charcoal_params.h"

namespace charcoal::passes {

// The light is normalized, and turned into view space for NormalSpace::View normals (one matrix product
// here instead of one per pixel in the shader).
shader::CharcoalPushConstants packPushConstants(const FrameInfo& frame);

} // namespace charcoal::passes
