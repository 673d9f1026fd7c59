// How the charcoal pass encodes its colour for the output's colour space (ContextCreateInfo::outputColorSpace):
// the one definition of the HDR maths, compiled as GLSL by shaders/charcoal.frag and as C++ by the tests'
// CPU reference, so the shader and the numbers it is checked against cannot drift apart.
//
// The drawing's colour is display-referred sRGB (the article's 8-bit picture). For an HDR target:
//   scRGB (RGBA16F):  linear = srgbToLinear(colour) * paperWhiteNits / 80        (1.0 is 80 nits)
//   HDR10 (PQ):       nits   = kRec709ToRec2020 * srgbToLinear(colour) * paperWhiteNits
//                     code   = pqInverseEotf(nits)                              (SMPTE ST 2084, 10000 nits = 1)
#ifndef CHARCOAL_SHADERS_SHARED_OUTPUT_ENCODING_H
#define CHARCOAL_SHADERS_SHARED_OUTPUT_ENCODING_H

#include "shared_types.h"

#ifdef __cplusplus
#include <glm/common.hpp>      // clamp, as GLSL's
#include <glm/exponential.hpp> // pow
#endif

CHARCOAL_SHARED_BEGIN

// Values of kSpecOutputEncoding (charcoal_params.h): what the pass writes, decided per pipeline.
CHARCOAL_SHARED_CONST kOutputDisplayReferred = 0u; // the sRGB-encoded colour itself (UNORM targets)
CHARCOAL_SHARED_CONST kOutputLinear = 1u; // its linear decode, times the scRGB paper white (SRGB, float)
CHARCOAL_SHARED_CONST kOutputPq = 2u;     // BT.2020 primaries, PQ-encoded absolute luminance (HDR10)

// scRGB's unit: 1.0 is 80 nits (IEC 61966-2-2). The push constant carries paperWhiteNits / kScRgbUnitNits.
CHARCOAL_SHARED_FLOAT kScRgbUnitNits = 80.0f;

// SMPTE ST 2084 (PQ): the inverse EOTF's constants, exactly as the standard writes them.
CHARCOAL_SHARED_FLOAT kPqPeakNits = 10000.0f; // luminance of code value 1.0
CHARCOAL_SHARED_FLOAT kPqM1 = 2610.0f / 16384.0f;
CHARCOAL_SHARED_FLOAT kPqM2 = 2523.0f / 4096.0f * 128.0f;
CHARCOAL_SHARED_FLOAT kPqC1 = 3424.0f / 4096.0f;
CHARCOAL_SHARED_FLOAT kPqC2 = 2413.0f / 4096.0f * 32.0f;
CHARCOAL_SHARED_FLOAT kPqC3 = 2392.0f / 4096.0f * 32.0f;

// Linear BT.709 (sRGB's primaries, D65) to linear BT.2020 (D65): ITU-R BT.2087, rows summing
// to 1 so white stays white. Column-major, as both GLSL and glm take nine scalars: the first three are the
// first column (what red becomes).
CHARCOAL_SHARED_FUNC mat3 rec709ToRec2020() {
    return mat3(0.6274039f, 0.0690973f, 0.0163914f,  // column 0
                0.3292830f, 0.9195404f, 0.0880133f,  // column 1
                0.0433131f, 0.0113623f, 0.8955953f); // column 2
}

// Absolute luminance in nits (negative clamps to 0) to PQ code values in [0, 1].
CHARCOAL_SHARED_FUNC vec3 pqInverseEotf(vec3 nits) {
    vec3 y = pow(clamp(nits / kPqPeakNits, vec3(0.0f), vec3(1.0f)), vec3(kPqM1));
    return pow((vec3(kPqC1) + kPqC2 * y) / (vec3(1.0f) + kPqC3 * y), vec3(kPqM2));
}

// The HDR10 value of a linear BT.709 colour whose 1.0 is bare white paper, at paperWhiteNits.
CHARCOAL_SHARED_FUNC vec3 hdr10FromLinearRec709(vec3 linear709, float paperWhiteNits) {
    return pqInverseEotf(rec709ToRec2020() * linear709 * paperWhiteNits);
}

CHARCOAL_SHARED_END
#endif
