// The automatic key (Params::key = KeyMode::Auto; shaders/tone_key.frag, passes/tone_key.cpp): how the
// frame's intensities are sampled and which of their percentiles become the white and black points. One
// definition for the shader and for the C++ beside it (passes/tone_key.cpp checks the histogram's shape).
#ifndef CHARCOAL_SHADERS_SHARED_KEY_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_KEY_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

// The frame is sampled on a grid of kKeySamplesX x kKeySamplesY pixels (each cell's centre pixel): 2304
// intensities put a percentile within a few hundredths of the frame's, at a cost that does not grow with
// the frame.
CHARCOAL_SHARED_CONST kKeySamplesX = 64;
CHARCOAL_SHARED_CONST kKeySamplesY = 36;
// Their histogram: log2 of the intensity from kKeyLog2Min over 32 stops, kKeyBinsPerStop bins a stop (a
// percentile is interpolated within its bin), so any unit a producer writes falls in range: 2^-16 to 2^16.
CHARCOAL_SHARED_CONST kKeyBins = 128;
CHARCOAL_SHARED_CONST kKeyBinsPerStop = 4;
CHARCOAL_SHARED_FLOAT kKeyLog2Min = -16.0f;
// The lights: the intensity 85 % of the covered samples are below is keyed to the lightest value short of
// bare paper (where the closure begins: ambient + value = 1 / oversaturation), so the brightest 15 % of the
// frame - its lit planes and highlights - are the paper an artist leaves, and the rest keeps its steps of
// tone, whatever the exposure.
CHARCOAL_SHARED_FLOAT kKeyLightsPercentile = 0.85f;
// The black point: the intensity of the darkest 1 %, drawn as full dark.
CHARCOAL_SHARED_FLOAT kKeyBlackPercentile = 0.01f;
// The key light (tone_key.frag) is fitted to the samples above this percentile: the lit side, where the
// intensity follows the normal; the shadow side's flat ambient would bend the fit.
CHARCOAL_SHARED_FLOAT kKeyLightFitPercentile = 0.4f;
// The fit's ridge, added to the normals' second moments (about 1/3 each when unit normals vary): small
// enough not to bend a well-posed fit, enough to keep a singular one finite.
CHARCOAL_SHARED_FLOAT kKeyLightRidge = 1e-4f;
// A form shadow (a surface turned from the key light) is drawn no darker than this tone (0 black, 1 paper,
// the tone the marks then lay) at the terminator, rising to kFormShadowReflected where it faces away from
// the light (the light the ground reflects into it), times Params::formShadows and the fit's confidence; a
// cast shadow is drawn as dark as it is keyed.
CHARCOAL_SHARED_FLOAT kFormShadowCore = 0.15f;
CHARCOAL_SHARED_FLOAT kFormShadowReflected = 0.55f;
// The least light the key takes for light: a frame whose lights are dimmer than 2^-10 of the intensity's
// unit (an unlit engine frame, a render with its lights off) is drawn dark as it is, not keyed up from its
// noise. Raise Params::exposure for a frame that is really that dim. (A frame of less than one stop from
// its darks to its lights is drawn as lit, too: tone_key.frag.)
CHARCOAL_SHARED_FLOAT kKeyLeastLight = 0.0009765625f;

CHARCOAL_SHARED_END
#endif
