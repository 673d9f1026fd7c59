// The paper pass's parameter block and bindings (shaders/paper_bake.frag, passes/paper_bake.cpp): the paper
// term of the charcoal pass depends only on the pixel and the paper parameters, so it is computed once per
// extent and paper setting into images the charcoal pass reads one texel of per pixel: the shade (R32F) and
// the paper's fine height there in standard deviations (R16F: the tooth, the height less its mean over 8x8
// texels), where the coherent grain's ink catches first.
#ifndef CHARCOAL_SHADERS_SHARED_PAPER_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_PAPER_PARAMS_H

#include "shared_types.h"

CHARCOAL_SHARED_BEGIN

CHARCOAL_SHARED_CONST kPaperBindingNormals =
    0; // paper normal map (xyz: normal * 0.5 + 0.5), repeat, trilinear
CHARCOAL_SHARED_CONST kPaperBindingCount = 1;

// Specialization constant: 1 for the moving page's pipeline (turned or magnified: PaperMotion's zoom or
// roll), 0 for the plain lookup's. Two pipelines, not a branch: a CPU rasterizer runs both sides of a
// branch under masks, and the plain side's filtered lookup is a third of the moving page's cost.
CHARCOAL_SHARED_CONST kPaperSpecMovingPage = 0;

struct PaperPushConstants {
    vec4 light;  // xyz: unit direction towards the light in paper space (z out of the page); w: relief
    vec4 frame;  // x: paper tiles over the image height, y: render width, z: render height, w: unused
    vec4 height; // the paper's height (alpha) in the normal map: x unused, y 1 / its fine height's standard
                 // deviation (textures::HeightStatistics::fineDeviation);
                 // zw: how far the page has slid with the scene, output pixels (PaperMotion::offset; the
                 // plain lookup's, the moving page's is in its octaves)
    // The moving page (kPaperSpecMovingPage), turned and magnified about its fixed point, the output's
    // centre slid by the offset, and fractal: two octaves of the page blended by the fraction of log2 zoom.
    // All of it is the same at every pixel, so passes/paper_bake.cpp works it out once per bake.
    vec4 turn;    // x, y: cos and sin of PaperMotion::roll (the page's slopes turn with it); z: octave 0's
                  // level of detail, log2 of the map's texels per output pixel (octave 1's is one more)
    vec4 octave0; // octave 0's map coordinates (tiles) of the fragment at (fx, fy):
                  // (x fx + y fy + z, -y fx + x fy + w), a turn and a scale, then a shift
    vec4 octave1; // the same for octave 1, the page twice as fine
    vec4 blend;   // x, y: the two octaves' weights, variance-preserving (x^2 + y^2 = 1); zw: unused
};
CHARCOAL_SHARED_END
#endif
