// What an engine does around charcoal::Context, for the integration tests: its own images in any format,
// filled from bytes, the pass recorded into its own command buffer, the output read back.
#pragma once

#include "charcoal/charcoal.h"
#include "charcoal/charcoal_c.h"
#include "core/resources.h"
#include "offline/device/headless_device.h"

#include <functional>
#include <string>
#include <vector>

namespace charcoal::testing {

// The usage an engine gives its G-buffer images (sampled by the pass, filled by copies in the tests) and its
// outputs (drawn by the pass, read back by the tests).
inline constexpr VkImageUsageFlags kInputUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
inline constexpr VkImageUsageFlags kOutputUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

struct EngineImage {
    core::Image image;
    VkImageUsageFlags usage = 0;
};

// The message of the charcoal::Error `call` throws, or "" when it throws none: what the refusal tests
// compare against the field and value they expect named.
std::string errorMessage(const std::function<void()>& call);

EngineImage createEngineImage(offline::HeadlessDevice& device, VkFormat format, VkExtent2D extent,
                              VkImageUsageFlags usage);
void destroyEngineImage(offline::HeadlessDevice& device, EngineImage& image);

// Copies tightly packed texels into the image; it ends in the copyDestination state.
void uploadTexels(offline::HeadlessDevice& device, const EngineImage& image,
                  const std::vector<uint8_t>& texels);

// Copies an image in the copySource state back to the host.
std::vector<uint8_t> readTexels(offline::HeadlessDevice& device, const EngineImage& image,
                                size_t bytesPerTexel);

InputImage asInput(const EngineImage& image, const ImageState& before);

// Texels for a one-image RGBA16F G-buffer (both default roles: normal and coverage, intensity and UV) whose
// intensity and UV vary across the frame, so the grain, the marks and the seed show; for uploadTexels.
std::vector<uint8_t> gradientGBufferTexels(VkExtent2D extent);

// The image as the pass's output, every pixel overwritten (discard) and left for a readback (copySource).
OutputImage asReadbackOutput(const EngineImage& image);

// The frame of the tests that need one picture and no particular G-buffer: `gbuffer` in both default roles
// (normal and coverage, intensity and UV) from the state `before`, drawn over the whole of `output`, which
// is left for a readback (copySource).
FrameInfo singleImageFrame(VkCommandBuffer cmd, const EngineImage& gbuffer, const ImageState& before,
                           const EngineImage& output, VkExtent2D extent);

ContextCreateInfo contextInfoFor(offline::HeadlessDevice& device, VkExtent2D maxExtent,
                                 VkFormat outputFormat);
// The same device, extent and format for the C interface (the rest its defaults).
charcoal_context_create_info cContextInfoFor(offline::HeadlessDevice& device, VkExtent2D maxExtent,
                                             VkFormat outputFormat);

} // namespace charcoal::testing
