#include "passes/tone_curve.h"

#include "shaders/shared/tone_curve_params.h"
#include "shaders/tone_curve.frag.h"

namespace charcoal::passes {

using shader::ToneCurvePushConstants;
static_assert(sizeof(ToneCurvePushConstants) == 16);

ToneCurve createToneCurve(const core::Device& device, uint32_t framesInFlight) {
    ToneCurve curve;
    const VkFormat format = VK_FORMAT_R16G16_SFLOAT;
    curve.bake =
        core::createBakedImage(device, {shader::kToneCurveSize, 1}, {&format, 1}, tone_curve_frag_spirv,
                               {0, sizeof(ToneCurvePushConstants), framesInFlight, false});
    return curve;
}

void destroyToneCurve(const core::Device& device, ToneCurve& curve) {
    core::destroyBakedImage(device, curve.bake);
    curve.baked.reset();
}

void updateToneCurve(const core::Device& device, ToneCurve& curve, VkCommandBuffer cmd, uint32_t slot,
                     const Params& params) {
    const ToneCurveKey key{params.alpha};
    if (curve.baked == key) return;
    ToneCurvePushConstants pc{};
    pc.tone = glm::vec4(params.alpha, 0.0f, 0.0f, 0.0f);
    core::recordBake(device, curve.bake, cmd, {shader::kToneCurveSize, 1}, {}, &pc, slot);
    curve.baked = key;
}

} // namespace charcoal::passes
