// An image a pass computes for itself with a fullscreen draw and then samples: the charcoal pass's paper
// term (one texel per output pixel), its tone curve (a 256-texel strip) and its tone abstraction. The image, the pass and
// pipeline that write it, and the record that rewrites it while earlier frames may still be reading it.
#pragma once

#include "charcoal/sync.h"
#include "core/fullscreen_pass.h"
#include "core/resources.h"

#include <span>
#include <vector>

namespace charcoal::core {

struct BakedImage {
    std::vector<Image> images; // COLOR_ATTACHMENT | SAMPLED, one level: the pass's outputs 0, 1...
    std::vector<VkImageView> views;
    FullscreenPass pass;
    VkPipeline pipeline = VK_NULL_HANDLE;
    bool written = false; // false until the first bake (or after Context::discardRecorded): nothing to keep
    // The state the bake leaves its images in for their reader: fragment-sampled, or read as storage
    // images (STORAGE usage, GENERAL layout).
    ImageState readState = imageStates::fragmentShaderSampled;
};

// Empty `fragmentSpirv`: no pipeline of its own; the caller keeps pipelines for bake.pass (specialized
// variants) and names one to each recordBake. `readState`: how the images are read once baked,
// imageStates::fragmentShaderSampled or imageStates::fragmentShaderStorageRead.
BakedImage createBakedImage(const Device& device, VkExtent2D size, std::span<const VkFormat> formats,
                            std::span<const uint32_t> fragmentSpirv, const FullscreenPassDesc& desc,
                            const ImageState& readState = imageStates::fragmentShaderSampled);
void destroyBakedImage(const Device& device, BakedImage& bake);
// The images made again at `size` (their formats and usage kept, their contents gone), the pass and its
// pipelines kept: for a new maxExtent (Context::setMaxExtent). The caller has waited for every read of the
// old images. Throws charcoal::Error when an image cannot be made.
void resizeBakedImage(const Device& device, BakedImage& bake, VkExtent2D size);

// Records the draw into the images' top-left `extent`: a barrier that waits for earlier frames' fragment
// reads of them (the queue's earlier submissions included), the draw, and a barrier to the state the
// reading pass expects (bake.readState). `pipeline`: one made for bake.pass; null draws with the bake's own.
// `uniformBuffers`: the pass's uniform buffers, when its desc has any.
void recordBake(const Device& device, BakedImage& bake, VkCommandBuffer cmd, VkExtent2D extent,
                std::span<const VkDescriptorImageInfo> images, const void* pushConstants, uint32_t slot,
                VkPipeline pipeline = VK_NULL_HANDLE,
                std::span<const VkDescriptorBufferInfo> uniformBuffers = {});

} // namespace charcoal::core
