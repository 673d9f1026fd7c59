#include "passes/push_constants.h"

#include "textures/grain_noise.h"

#include "shaders/shared/output_encoding.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace charcoal::passes {
namespace {

using shader::CharcoalPushConstants;

// The C++ view of the GLSL block must match std430 exactly: 16-byte rows, no padding, and within the 128
// bytes every Vulkan device guarantees for push constants.
static_assert(sizeof(CharcoalPushConstants) == 128 && sizeof(CharcoalPushConstants) <= 128);
static_assert(offsetof(CharcoalPushConstants, lightAmbient) == 0);
static_assert(offsetof(CharcoalPushConstants, tone) == 16);
static_assert(offsetof(CharcoalPushConstants, noise) == 32);
static_assert(offsetof(CharcoalPushConstants, grain) == 48);
static_assert(offsetof(CharcoalPushConstants, inkColor) == 64);
static_assert(offsetof(CharcoalPushConstants, paperColor) == 80);
static_assert(offsetof(CharcoalPushConstants, frame) == 96);
static_assert(offsetof(CharcoalPushConstants, abstraction) == 112);

// The thresholded field's dominant wavelength, in texels of its octave at the wanted screen size: measured
// with charcoal_bench_coherence (the spectral centroid of the evenly lit quad), so that grainSize is the
// grain's wavelength on screen.
constexpr float kGrainTexels = 8.8f;
// The coherent grain's octaves are kept within 2^12 of the surface's own scale either way.
constexpr float kMaxOctave = 12.0f;
// The tone abstraction's edge-stop (shaders/edge_stop.glsl): a neighbour whose intensity differs by this
// much weighs e^-1/2 of one of the same intensity. The bunny's ripples differ by up to half the tone range
// within a few pixels and must still be blurred; a step of the whole range weighs 0.07 and stays a step.
constexpr float kAbstractionRangeSigma = 0.45f;
// Its taps either side at most: the spacing widens past sigma / 2 instead, so the cost is bounded.
constexpr float kAbstractionMaxTaps = 6.0f;

glm::vec3 toVec3(const Vec3& v) {
    return glm::vec3(v.x, v.y, v.z);
}

} // namespace

CharcoalPushConstants packPushConstants(const FrameInfo& frame) {
    const Params& p = frame.params;
    const GBufferInput& g = frame.gbuffer;
    glm::vec3 light = glm::normalize(toVec3(p.light));
    if (g.normalSpace == NormalSpace::View) {
        glm::mat4 worldToView;
        std::memcpy(&worldToView[0][0], g.worldToView, sizeof(g.worldToView));
        light = glm::normalize(glm::mat3(worldToView) * light);
    }
    CharcoalPushConstants pc{};
    pc.lightAmbient = glm::vec4(light, p.ambient);
    pc.tone = glm::vec4(p.oversaturation, p.alpha, p.ratio, p.tooth);
    // The flat page's shade is the paper light's z: its inverse makes bare flat paper the paper colour.
    const float flatShade = glm::normalize(toVec3(p.paperLight)).z;
    pc.noise = glm::vec4(p.uScale, p.vScale, p.grainScale, 1.0f / flatShade);
    // grainSize is in pixels of a 1080-line image: it scales with the output, as the paper does.
    const float grainPixels = p.grainSize * float(frame.extent.height) / 1080.0f;
    const float texelPixels = grainPixels / kGrainTexels;
    pc.grain = glm::vec4(p.grainScale * float(textures::kGrainNoiseSize), texelPixels * texelPixels,
                         kMaxOctave, 0.0f);
    pc.inkColor = glm::vec4(toVec3(p.inkColor), p.medium == Medium::Light ? 1.0f : 0.0f);
    // a: the paper white in scRGB units (1.0 is 80 nits), the factor on a linear output and, times 80, HDR10's
    // nits; exactly 1 for SDR, so SDR is unchanged.
    pc.paperColor =
        glm::vec4(toVec3(p.paperColor),
                  frame.paperWhiteNits > 0.0f ? frame.paperWhiteNits / shader::kScRgbUnitNits : 1.0f);
    // The offsets as x | y << 16 (record() keeps them below 65536): the shaders read the G-buffer at
    // inputOffset + p and write the output at outputOffset + p.
    auto packed = [](VkOffset2D o) { return uint32_t(o.x) | uint32_t(o.y) << 16; };
    pc.frame = glm::uvec4(packed(frame.inputOffset), frame.extent.width, frame.extent.height,
                          packed(frame.outputOffset));
    // The abstraction's sigma in pixels of this output, like grainSize; taps at most sigma / 2 apart (and at
    // least a pixel), out to 3 sigma.
    const float sigma = std::max(p.abstraction * float(frame.extent.height) / 1080.0f, 1e-3f);
    const float spacing = std::max(1.0f, std::max(sigma * 0.5f, 3.0f * sigma / kAbstractionMaxTaps));
    const float taps = std::min(kAbstractionMaxTaps, std::ceil(3.0f * sigma / spacing));
    pc.abstraction = glm::vec4(1.0f / (2.0f * sigma * sigma), spacing, taps,
                               1.0f / (2.0f * kAbstractionRangeSigma * kAbstractionRangeSigma));
    return pc;
}

} // namespace charcoal::passes
