// The paper pass's parameter block and bindings (shaders/paper_bake.frag, passes/paper_bake.cpp): the paper
// term of the charcoal pass depends only on the pixel and the paper parameters, so it is computed once per
// extent and paper setting into images the charcoal pass reads one texel of per pixel: the shade (R32F) and
// the paper's height there in standard deviations (R16F), where the coherent grain's ink catches first.
#ifndef CHARCOAL_SHADERS_SHARED_PAPER_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_PAPER_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

CHARCOAL_SHARED_CONST kPaperBindingNormals =
    0; // paper normal map (xyz: normal * 0.5 + 0.5), repeat, trilinear
CHARCOAL_SHARED_CONST kPaperBindingCount = 1;

struct PaperPushConstants {
    vec4 light;  // xyz: unit direction towards the light in paper space (z out of the page); w: relief
    vec4 frame;  // x: paper tiles over the image height, y: render width, z: render height, w: unused
    vec4 height; // the paper's height (alpha) in the normal map: x its mean, y 1 / its standard deviation;
                 // zw: how far the page has slid with the scene, output pixels (PaperMotion::offset)
    vec4 motion; // the page turned and magnified with the scene about its fixed point (the output's centre
                 // slid by the offset): x log2 PaperMotion::zoom, y cos and z sin PaperMotion::roll,
                 // w 1 when the page is neither turned nor magnified (the plain lookup, bit for bit)
};

CHARCOAL_SHARED_END
#endif
