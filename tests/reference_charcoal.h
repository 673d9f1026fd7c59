// A plain C++ evaluation of the charcoal pass's formulas (include/charcoal/params.h), independent of the
// shader, for the pass-math test. It samples level 0 of the textures bilinearly, which is what the GPU
// does when the test's G-buffer keeps every mip-level selection at 0 (see test_pass_math.cpp).
#pragma once

#include "charcoal/params.h"
#include "offline/render/offline_renderer.h"
#include "textures/noise_textures.h"

#include <array>

namespace charcoal::testing {

struct ReferenceTextures {
    textures::TextureImage randomNoise, contrastNoise, paperNormals;
};

ReferenceTextures makeReferenceTextures(const Params& params);

// A size x size G-buffer of random normals, intensities, coverages (1, 0.5, 0) and UVs, built so that the
// GPU's lookups are the reference's: values are constant over aligned 2x2 quads (zero derivatives, so mip
// level 0) and UVs land on random-noise texel centres after the pass multiplies them by grainScale.
render::HostGBuffer syntheticGBuffer(uint32_t size, const Params& params, bool hasIntensity, uint32_t seed);

// The display-referred colour (sRGB-encoded, 0..1) of pixel (x, y).
std::array<float, 3> referencePixel(const render::HostGBuffer& gbuffer, const Params& params,
                                    const ReferenceTextures& textures, uint32_t x, uint32_t y);

} // namespace charcoal::testing
