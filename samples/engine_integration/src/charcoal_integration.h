// charcoal_integration.h — everything the engine does with charcoal, in one place: create a Context once
// from the engine's own device, and each frame describe the engine's G-buffer and record the pass into the
// engine's command buffer, with the library's barriers (BarrierMode::Library) or the engine's (Caller).
#pragma once

#include "scene.h"

#include <charcoal/charcoal.h>

namespace sample {

// The engine's frames in flight; charcoal gets the same number, so its per-frame slots follow our fences.
inline constexpr uint32_t kFramesInFlight = 2;

// The image charcoal draws into this frame, and how the engine hands it over and takes it back.
struct FrameTarget {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED; // the Context's outputFormat
    VkImageUsageFlags usage = 0;
    charcoal::ImageState before; // the image's last use before the pass (its contents are not kept)
    charcoal::ImageState after;  // its next use after the pass: a copy, or the presentation engine
};

struct CharcoalSettings {
    charcoal::BarrierMode barrierMode = charcoal::BarrierMode::Library;
    // charcoal lights the G-buffer's view-space normals itself (Params::light through worldToView) instead
    // of reading the engine's lighting from the G-buffer.
    bool passLighting = false;
    charcoal::GrainModel grain = charcoal::GrainModel::Coherent; // Classic: the article's grain, exactly
};

// Borrows the engine's instance, device and queue family. Throws charcoal::Error on a bad description.
charcoal::Context createCharcoalContext(const Gpu& gpu, VkExtent2D maxExtent, VkFormat outputFormat,
                                        charcoal::BarrierMode barrierMode);

// Records the charcoal pass into cmd: it reads the G-buffer as the engine's G-buffer pass left it
// (kGBufferResting, kDepthResting) and writes every pixel of target. Afterwards the G-buffer is back in its
// resting states and target is in target.after, whichever barrier mode the Context was created with.
void recordCharcoalPass(charcoal::Context& context, const CharcoalSettings& settings, VkCommandBuffer cmd,
                        uint32_t frameIndex, const GBuffer& gbuffer, const Camera& camera,
                        const FrameTarget& target);

} // namespace sample
