// Graphics pipelines from defaults plus a few named deltas: dynamic rendering, dynamic viewport/scissor,
// no blending, no multisampling. A pass states only what differs (vertex input, depth, cull, formats).
#pragma once

#include "core/device.h"

#include <span>
#include <vector>

namespace charcoal::core {

VkShaderModule createShaderModule(const Device& device, std::span<const uint32_t> spirv);

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertexSpirv;
    std::span<const uint32_t> fragmentSpirv;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    // Empty for passes that generate their vertices (the fullscreen triangle).
    std::vector<VkVertexInputBindingDescription> vertexBindings;
    std::vector<VkVertexInputAttributeDescription> vertexAttributes;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    const VkSpecializationInfo* fragmentSpecialization = nullptr;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // rasterization samples, as the attachments have
};

VkPipeline createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc);

// Sets the dynamic viewport and scissor to the whole of `extent` (depth range 0..1).
void setViewportAndScissor(const Device& device, VkCommandBuffer cmd, VkExtent2D extent,
                           VkOffset2D offset = {0, 0});

} // namespace charcoal::core
