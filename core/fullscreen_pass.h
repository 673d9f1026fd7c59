// A fullscreen pass: one generated triangle (shaders/fullscreen.vert), a fragment shader that reads
// images at bindings 0..n-1 (combined image samplers, or storage images where the desc says so),
// optionally uniform buffers after them, and a push-constant block, one or a few colour targets.
//
// What every such pass would otherwise repeat lives here: the descriptor set layout, one descriptor set per
// frame in flight (rewritten when its slot comes round) or push descriptors, the pipeline layout, pipelines
// per fragment shader and specialization, and the dynamic-rendering draw. A new pass is its shader, its
// binding numbers and push block (shaders/shared/), and a few lines that fill a FullscreenDraw.
#pragma once

#include "core/device.h"

#include <span>
#include <vector>

namespace charcoal::core {

inline constexpr uint32_t kMaxFullscreenBindings = 16;
inline constexpr uint32_t kMaxFullscreenUniformBuffers = 2;
inline constexpr uint32_t kMaxFullscreenTargets = 4;

struct FullscreenPassDesc {
    uint32_t bindingCount = 0;      // combined image samplers at bindings 0..bindingCount-1 (at most 16)
    uint32_t pushConstantBytes = 0; // fragment stage, offset 0; 0 for none
    uint32_t framesInFlight = 1;    // descriptor sets to rotate through; none are made with push descriptors
    bool pushDescriptors = false;   // VK_KHR_push_descriptor: descriptors go into the command buffer
    // Uniform buffers at bindings bindingCount..bindingCount+uniformBufferCount-1 (at most 2): parameters
    // that do not fit the 128 bytes of push constants every device offers.
    uint32_t uniformBufferCount = 0;
    // The image bindings read as storage images (imageLoad, GENERAL layout, no sampler), one bit each:
    // on a CPU rasterizer a storage read costs less than a sampled one (docs/performance.md,
    // "Storage-image reads"). Their FullscreenDraw::images entries' samplers are ignored.
    uint32_t storageImages = 0;
};

inline VkDescriptorType imageDescriptorType(const FullscreenPassDesc& desc, uint32_t binding) {
    return (desc.storageImages >> binding) & 1u ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                                : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

struct FullscreenPass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE; // none with push descriptors
    std::vector<VkDescriptorSet> sets;      // one per frame in flight, without push descriptors
    VkPipelineLayout layout = VK_NULL_HANDLE;
    FullscreenPassDesc desc;
};

FullscreenPass createFullscreenPass(const Device& device, const FullscreenPassDesc& desc);
// Accepts a partly created or empty pass; leaves it empty.
void destroyFullscreenPass(const Device& device, FullscreenPass& pass);

// A pipeline for `pass` running `fragmentSpirv` (specialized by `specialization` when given) into colour
// targets of `colorFormats` (fragment outputs 0, 1...). The caller destroys it.
VkPipeline createFullscreenPipeline(const Device& device, const FullscreenPass& pass,
                                    std::span<const uint32_t> fragmentSpirv,
                                    std::span<const VkFormat> colorFormats,
                                    const VkSpecializationInfo* specialization = nullptr);
inline VkPipeline createFullscreenPipeline(const Device& device, const FullscreenPass& pass,
                                           std::span<const uint32_t> fragmentSpirv, VkFormat colorFormat,
                                           const VkSpecializationInfo* specialization = nullptr) {
    return createFullscreenPipeline(device, pass, fragmentSpirv, std::span(&colorFormat, 1), specialization);
}

struct FullscreenDraw {
    VkPipeline pipeline = VK_NULL_HANDLE;
    // In COLOR_ATTACHMENT_OPTIMAL, the pipeline's colour formats in order; every pixel of `extent` is written.
    std::span<const VkImageView> targets;
    VkExtent2D extent{0, 0};                       // from `offset`
    std::span<const VkDescriptorImageInfo> images; // bindings 0..n-1, exactly desc.bindingCount of them
    const void* pushConstants = nullptr;           // desc.pushConstantBytes bytes
    uint32_t slot = 0;                             // frame slot: which descriptor set (ignored when pushed)
    VkOffset2D offset{0, 0};                       // where in the targets the drawn rectangle starts
    std::span<const VkDescriptorBufferInfo> uniformBuffers; // exactly desc.uniformBufferCount of them
    // Drawn inside a rendering scope the caller began (on targets matching the pipeline's formats), not in
    // one of its own: `targets` is then ignored.
    bool inCallersScope = false;
};

// Begins rendering into the targets (unless draw.inCallersScope), binds the pipeline and descriptors,
// pushes the constants, sets the viewport and scissor to the rectangle, draws the triangle and ends the
// rendering it began. The caller has put the targets and the images in their states.
void recordFullscreenDraw(const Device& device, VkCommandBuffer cmd, const FullscreenPass& pass,
                          const FullscreenDraw& draw);

} // namespace charcoal::core
