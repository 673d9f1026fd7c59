// The coherent grain's tone curve, baked (shaders/tone_curve.frag): a 256-texel strip the charcoal pass
// reads one texel of per pixel, rebaked inside record()'s command buffer when alpha changes.
#pragma once

#include "charcoal/params.h"
#include "core/baked_image.h"

#include <optional>

namespace charcoal::passes {

struct ToneCurveKey {
    float alpha = 0;
    friend bool operator==(const ToneCurveKey&, const ToneCurveKey&) = default;
};

struct ToneCurve {
    core::BakedImage bake;             // R16G16_SFLOAT (filterable everywhere), kToneCurveSize x 1
    std::optional<ToneCurveKey> baked; // what the strip holds
};

ToneCurve createToneCurve(const core::Device& device, uint32_t framesInFlight);
void destroyToneCurve(const core::Device& device, ToneCurve& curve);

// Records the bake when the Params' alpha is not what the strip holds; nothing otherwise.
void updateToneCurve(const core::Device& device, ToneCurve& curve, VkCommandBuffer cmd, uint32_t slot,
                     const Params& params);

} // namespace charcoal::passes
