// The paper pass's parameter block and bindings (shaders/paper_bake.frag, passes/paper_bake.cpp): the paper
// term of the charcoal pass depends only on the pixel and the paper parameters, so it is computed once per
// extent and paper setting into images the charcoal pass reads one texel of per pixel: the shade (R32F) and
// the paper's height there in standard deviations (R16F), where the coherent grain's ink catches first.
#ifndef CHARCOAL_SHADERS_SHARED_PAPER_PARAMS_H
#define CHARCOAL_SHADERS_SHARED_PAPER_PARAMS_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/vec4.hpp>
namespace charcoal::shader {
using vec4 = glm::vec4;
#define CHARCOAL_SHARED_CONST constexpr uint32_t
#else
#define CHARCOAL_SHARED_CONST const uint
#endif

CHARCOAL_SHARED_CONST kPaperBindingNormals =
    0; // paper normal map (xyz: normal * 0.5 + 0.5), repeat, trilinear
CHARCOAL_SHARED_CONST kPaperBindingCount = 1;

struct PaperPushConstants {
    vec4 light;  // xyz: unit direction towards the light in paper space (z out of the page); w: relief
    vec4 frame;  // x: paper tiles over the image height, y: render width, z: render height, w: unused
    vec4 height; // the paper's height (alpha) in the normal map: x its mean, y 1 / its standard deviation
};

#ifdef __cplusplus
} // namespace charcoal::shader
#endif
#undef CHARCOAL_SHARED_CONST
#endif
