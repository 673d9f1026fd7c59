// charcoal/sync.h — how the pass names the state of an image between your work and its own.
#pragma once

#include <vulkan/vulkan.h>

namespace charcoal {

// The stages and accesses that last touched (or will next touch) an image, and its layout. The pass turns
// a pair of these into one synchronization2 image barrier.
struct ImageState {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

namespace imageStates {
// The contents may be thrown away (a fresh image, or an output the pass overwrites entirely).
inline constexpr ImageState discard{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
// Just written as a colour attachment (a G-buffer pass, the pass's own output).
inline constexpr ImageState colorAttachmentWritten{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
// Just written as a depth attachment (a depth pre-pass or G-buffer pass).
inline constexpr ImageState depthAttachmentWritten{
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};
// Sampled by fragment shaders (the pass's inputs; a following post-process).
inline constexpr ImageState fragmentShaderSampled{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
// Read by fragment shaders as a storage image (imageLoad): the pass's own baked paper, which a CPU
// rasterizer reads for less than a sampled texel (docs/performance.md, "Storage-image reads").
inline constexpr ImageState fragmentShaderStorageRead{
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL};
// Read by fragment shaders in GENERAL layout, both as storage images (imageLoad) and sampled: a G-buffer the
// pass reads as storage images (ContextCreateInfo::gbufferStorageFormat), whose tone abstraction and key
// passes sample it there.
inline constexpr ImageState fragmentShaderReadGeneral{
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_GENERAL};
// Read by a copy (a readback to the host).
inline constexpr ImageState copySource{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
// Written by a copy.
inline constexpr ImageState copyDestination{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
// Cleared by vkCmdClearColorImage (a G-buffer cleared before its pass draws into part of it).
inline constexpr ImageState cleared{VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};
// Written by a compute shader as a storage image (a compute G-buffer, a deferred resolve).
inline constexpr ImageState computeStorageWritten{
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL};
// Presented by the swapchain: nothing to wait for after the pass but the layout.
inline constexpr ImageState present{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                                    VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
} // namespace imageStates

} // namespace charcoal
