// The charcoal pass's parameter block, binding numbers and specialization constants: the one definition,
// compiled both as GLSL (included by shaders/charcoal.frag) and as C++ (included by passes/, which
// static_asserts the layout). Everything here is plain vec4/uvec4 so std430 push-constant layout and the
// C++ layout agree without padding rules to remember.
#ifndef CHARCOAL_SHADERS_SHARED_CHARCOAL_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_CHARCOAL_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

// Descriptor set 0 of the charcoal pass.
CHARCOAL_SHARED_CONST kBindingGBuffer0 = 0; // G-buffer colour images 0..3 (texelFetch)
CHARCOAL_SHARED_CONST kMaxGBufferImages = 4;
CHARCOAL_SHARED_CONST kBindingDepth = 4;       // G-buffer depth, when coverage comes from depth (texelFetch)
CHARCOAL_SHARED_CONST kBindingRandomNoise = 5; // random RGBA noise, repeat, level 0
CHARCOAL_SHARED_CONST kBindingContrastNoise = 6; // contrast-enhanced noise, u repeat / white border in v
CHARCOAL_SHARED_CONST kBindingPaperShade = 7;    // the baked paper term, a texel per pixel (a storage image)
CHARCOAL_SHARED_CONST kBindingGrainNoise =
    8; // the coherent grain's Gaussian fields, repeat, bilinear, level 0
CHARCOAL_SHARED_CONST kBindingToneCurve = 9; // the coherent grain's thresholds and depths by tone, bilinear
CHARCOAL_SHARED_CONST kBindingPaperHeight = 10;  // the baked paper height, in deviations (a storage image)
CHARCOAL_SHARED_CONST kBindingAbstractTone = 11; // the abstracted intensity, one texel per pixel (texelFetch)
CHARCOAL_SHARED_CONST kBindingKey = 12;          // the frame's key and light, 2x1 (tone_key.frag; texelFetch)
CHARCOAL_SHARED_CONST kBindingCount = 13;        // the images, bindings 0..12
CHARCOAL_SHARED_CONST kBindingDrawing = 13; // the drawing's uniform buffer (drawing_params.h), after them

// Specialization constants: the G-buffer layout and the output encoding, fixed per pipeline so the shader
// has no per-pixel branch on them (a CPU rasterizer runs every side of a branch under masks). One pipeline
// per layout (passes/pipeline_variants.h).
CHARCOAL_SHARED_CONST kSpecNormalRef = 0;      // where the normal is: image * 4 + first channel
CHARCOAL_SHARED_CONST kSpecNormalEncoding = 1; // kNormal* below
CHARCOAL_SHARED_CONST kSpecHasIntensity = 2;   // 1: intensity from the G-buffer; 0: Lambert from the normal
CHARCOAL_SHARED_CONST kSpecIntensityRef = 3;
CHARCOAL_SHARED_CONST kSpecUvRef = 4;
CHARCOAL_SHARED_CONST kSpecCoverageSource = 5; // kCoverage* below
CHARCOAL_SHARED_CONST kSpecCoverageRef = 6;
CHARCOAL_SHARED_CONST kSpecOutputEncoding = 7; // kOutput* (output_encoding.h): display-referred, linear, PQ
CHARCOAL_SHARED_CONST kSpecGrainModel = 8;     // kGrain* below (charcoal::GrainModel order)
CHARCOAL_SHARED_CONST kSpecAnchor = 9;         // kAnchor* below (charcoal::GrainAnchor order)
CHARCOAL_SHARED_CONST kSpecPositionRef = 10;
CHARCOAL_SHARED_CONST kSpecDebugView = 11; // kDebug* below (charcoal::DebugView order)
CHARCOAL_SHARED_CONST kSpecAbstraction =
    12; // 1: the intensity is the tone abstraction's (kBindingAbstractTone)
CHARCOAL_SHARED_CONST kSpecOutputLayer = 13;  // kLayer* below (charcoal::OutputLayer order)
CHARCOAL_SHARED_CONST kSpecViewDepthRef = 14; // the lines' and the focus's view depth, or kNoChannel
CHARCOAL_SHARED_CONST kSpecObjectIdRef = 15;  // the lines' object ID, or kNoChannel
CHARCOAL_SHARED_CONST kSpecGroundRef = 16;    // the figure-and-ground mask, or kNoChannel
CHARCOAL_SHARED_CONST kSpecCount = 17;

// A channel reference that names no channel: the G-buffer has no such value.
CHARCOAL_SHARED_CONST kNoChannel = 255u;

// Values of kSpecOutputLayer: the drawing, or its ink alone with alpha (shaders/ink_layer.glsl).
CHARCOAL_SHARED_CONST kLayerDrawing = 0u;
CHARCOAL_SHARED_CONST kLayerInk = 1u;       // alpha = 1 - tone: the over is exact on display-referred values
CHARCOAL_SHARED_CONST kLayerInkLinear = 2u; // alpha for an over exact on linear values

// Values of kSpecDebugView: the drawing, or one of its intermediate stages as grey (docs/figures.md).
CHARCOAL_SHARED_CONST kDebugNone = 0u;
CHARCOAL_SHARED_CONST kDebugIntensity = 1u;   // (ambient + Lambert) * oversaturation, saturated
CHARCOAL_SHARED_CONST kDebugEnhanced = 2u;    // its contrast enhancement x^alpha
CHARCOAL_SHARED_CONST kDebugGrain = 3u;       // the grain tone alone
CHARCOAL_SHARED_CONST kDebugSmudged = 4u;     // the smudge of the two, before the paper
CHARCOAL_SHARED_CONST kDebugPaper = 5u;       // the paper's shade
CHARCOAL_SHARED_CONST kDebugPaperHeight = 6u; // the paper's height: 0.5 + height / 6 standard deviations
CHARCOAL_SHARED_CONST kDebugCoverage = 7u;
CHARCOAL_SHARED_CONST kDebugNormal = 8u;  // the decoded unit normal, n * 0.5 + 0.5
CHARCOAL_SHARED_CONST kDebugAnchor = 9u;  // the grain's anchor: fract of the UV (or the position's x, y)
CHARCOAL_SHARED_CONST kDebugLines = 10u;  // the lines alone, on white
CHARCOAL_SHARED_CONST kDebugMarks = 11u;  // the marks alone, on white, before the smudge
CHARCOAL_SHARED_CONST kDebugGround = 12u; // the figure and ground: white subject, grey ground

// Values of kSpecAnchor.
CHARCOAL_SHARED_CONST kAnchorUv = 0u;
CHARCOAL_SHARED_CONST kAnchorPosition = 1u;

// Values of kSpecGrainModel.
CHARCOAL_SHARED_CONST kGrainCoherent = 0u;
CHARCOAL_SHARED_CONST kGrainClassic = 1u;

// Values of kSpecNormalEncoding (charcoal::NormalEncoding order).
CHARCOAL_SHARED_CONST kNormalSignedXyz = 0u;
CHARCOAL_SHARED_CONST kNormalUnormXyz = 1u;
CHARCOAL_SHARED_CONST kNormalSignedOctahedral = 2u;
CHARCOAL_SHARED_CONST kNormalUnormOctahedral = 3u;

// Values of kSpecCoverageSource (charcoal::CoverageSource order).
CHARCOAL_SHARED_CONST kCoverageChannel = 0u;
CHARCOAL_SHARED_CONST kCoverageDepth = 1u;         // standard Z: covered where depth < 1
CHARCOAL_SHARED_CONST kCoverageDepthReversed = 2u; // reversed Z: covered where depth > 0

// The coherent grain's noise (textures/grain_noise.h): its side in texels (a power of two: the shader
// wraps its texel fetches with a mask) and its encoding, value = (byte - zero) / steps per sigma.
CHARCOAL_SHARED_CONST kGrainNoiseSize = 256u;
CHARCOAL_SHARED_CONST kGrainNoiseZero = 128u;
CHARCOAL_SHARED_CONST kGrainNoiseStepsPerSigma = 32u;

// A channel reference: image * 4 + first channel.
CHARCOAL_SHARED_CONST kChannelsPerImage = 4u;

struct CharcoalPushConstants {
    vec4 lightAmbient; // xyz: unit direction towards the light, in the normals' space; w: ambient
    vec4 tone;        // x: oversaturation, y: alpha (contrast exponent), z: smudge ratio, w: tooth (coherent)
    vec4 noise;       // x: u scale, y: v scale, z: random-noise repeats per UV unit, w: 1 / the flat paper's
                      // shade (coherent: bare flat paper is exactly the paper colour)
    vec4 grain;       // coherent: x grain-noise texels per UV unit, y squared screen pixels per grain-noise
                      // texel, z the octaves' limit either way, w unused
    vec4 inkColor;    // rgb: colour of full charcoal, display-referred (sRGB-encoded); a: 1 for a light
                      // medium (Params::medium), else 0
    vec4 paperColor;  // rgb: colour of bare paper, display-referred (sRGB-encoded); a: the paper white in
                      // scRGB units, paperWhiteNits / kScRgbUnitNits (1 for SDR): the factor on a linear
                      // output, and times kScRgbUnitNits the nits of HDR10's
    uvec4 frame;      // x: G-buffer offset (x | y << 16), y: render width, z: render height, w: output offset
    vec4 abstraction; // the tone abstraction's blur: x its spatial sigma in pixels, y the spacing of its taps
                      // in pixels, z the taps either side, w 1 / (2 sigma_range^2) of its intensity edge-stop
};

CHARCOAL_SHARED_END
#endif
