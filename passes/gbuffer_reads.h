// How the charcoal pass reads a frame's G-buffer colour images: through samplers, or as storage images
// (imageLoad in GENERAL layout) where the Context was made for it (ContextCreateInfo::gbufferStorageFormat)
// and the frame's images allow it. The two read the same texels: the picture is the same to the byte.
#pragma once

#include "charcoal/charcoal.h"

#include <cstdint>
#include <span>

namespace charcoal::passes {

// shaders/charcoal.frag as the pipelines for `storageFormat` run it: built with CHARCOAL_GBUFFER_FORMAT for
// each format the pass reads G-buffers of as storage images (the shader declares the format, since a device
// need not read storage images without one: lavapipe does not), or the sampled build for
// VK_FORMAT_UNDEFINED.
std::span<const uint32_t> charcoalFragmentSpirv(VkFormat storageFormat);

// Throws charcoal::Error naming ContextCreateInfo::gbufferStorageFormat unless it is VK_FORMAT_UNDEFINED
// or a format charcoalFragmentSpirv has a build for that `optimalFeatures` (the device's for it) can be a
// storage image in.
void checkStorageFormat(VkFormat format, VkFormatFeatureFlags optimalFeatures);

// Whether a frame's G-buffer is read as storage images of `storageFormat` (ContextCreateInfo's): every
// colour image has that format and declares VK_IMAGE_USAGE_STORAGE_BIT.
bool readsAsStorage(VkFormat storageFormat, const GBufferInput& gbuffer);

// The state the pass reads the G-buffer's colour images in: read as storage images of `storageFormat`, in
// GENERAL layout, where the tone abstraction's and the key's passes still sample them; or, for
// VK_FORMAT_UNDEFINED, sampled in SHADER_READ_ONLY_OPTIMAL.
inline const ImageState& gbufferReadState(VkFormat storageFormat) {
    return storageFormat != VK_FORMAT_UNDEFINED ? imageStates::fragmentShaderReadGeneral
                                                : imageStates::fragmentShaderSampled;
}

} // namespace charcoal::passes
