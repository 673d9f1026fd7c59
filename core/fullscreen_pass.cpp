#include "core/fullscreen_pass.h"

#include "charcoal/error.h"
#include "core/pipeline.h"
#include "core/vk_check.h"

#include "shaders/fullscreen.vert.h"

#include <array>
#include <bit>
#include <string>

namespace charcoal::core {

FullscreenPass createFullscreenPass(const Device& device, const FullscreenPassDesc& desc) {
    if (desc.bindingCount > kMaxFullscreenBindings)
        throw Error("a fullscreen pass has at most " + std::to_string(kMaxFullscreenBindings) +
                    " bindings, not " + std::to_string(desc.bindingCount));
    if (desc.uniformBufferCount > kMaxFullscreenUniformBuffers)
        throw Error("a fullscreen pass has at most " + std::to_string(kMaxFullscreenUniformBuffers) +
                    " uniform buffers, not " + std::to_string(desc.uniformBufferCount));
    if (desc.storageImages >> desc.bindingCount)
        throw Error("a fullscreen pass's storage images are among its " + std::to_string(desc.bindingCount) +
                    " image bindings");
    const uint32_t totalBindings = desc.bindingCount + desc.uniformBufferCount;
    const DeviceFunctions& vk = device.vk;
    FullscreenPass pass;
    pass.desc = desc;
    try {
        std::array<VkDescriptorSetLayoutBinding, kMaxFullscreenBindings + kMaxFullscreenUniformBuffers>
            bindings{};
        for (uint32_t i = 0; i < totalBindings; ++i)
            bindings[i] = {
                i, i < desc.bindingCount ? imageDescriptorType(desc, i) : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
        VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        layoutInfo.flags = desc.pushDescriptors ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR : 0;
        layoutInfo.bindingCount = totalBindings;
        layoutInfo.pBindings = bindings.data();
        CHARCOAL_VK_CHECK(
            vk.vkCreateDescriptorSetLayout(device.device, &layoutInfo, device.allocator, &pass.setLayout));

        VkPushConstantRange pushRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, desc.pushConstantBytes};
        VkPipelineLayoutCreateInfo pipelineLayoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pipelineLayoutInfo.setLayoutCount = 1;
        pipelineLayoutInfo.pSetLayouts = &pass.setLayout;
        pipelineLayoutInfo.pushConstantRangeCount = desc.pushConstantBytes ? 1 : 0;
        pipelineLayoutInfo.pPushConstantRanges = &pushRange;
        CHARCOAL_VK_CHECK(
            vk.vkCreatePipelineLayout(device.device, &pipelineLayoutInfo, device.allocator, &pass.layout));
        if (desc.pushDescriptors || totalBindings == 0) return pass;

        // Without push descriptors: one set per frame in flight, rewritten when its slot comes round, so the
        // descriptor use is bounded by framesInFlight whatever the number of frames.
        std::array<VkDescriptorPoolSize, 3> poolSizes{};
        uint32_t poolSizeCount = 0;
        const uint32_t storageCount = uint32_t(std::popcount(desc.storageImages));
        if (desc.bindingCount > storageCount)
            poolSizes[poolSizeCount++] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                          (desc.bindingCount - storageCount) * desc.framesInFlight};
        if (storageCount)
            poolSizes[poolSizeCount++] = {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                          storageCount * desc.framesInFlight};
        if (desc.uniformBufferCount)
            poolSizes[poolSizeCount++] = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                          desc.uniformBufferCount * desc.framesInFlight};
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = desc.framesInFlight;
        poolInfo.poolSizeCount = poolSizeCount;
        poolInfo.pPoolSizes = poolSizes.data();
        CHARCOAL_VK_CHECK(vk.vkCreateDescriptorPool(device.device, &poolInfo, device.allocator, &pass.pool));
        std::vector<VkDescriptorSetLayout> layouts(desc.framesInFlight, pass.setLayout);
        VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        allocInfo.descriptorPool = pass.pool;
        allocInfo.descriptorSetCount = desc.framesInFlight;
        allocInfo.pSetLayouts = layouts.data();
        pass.sets.resize(desc.framesInFlight);
        CHARCOAL_VK_CHECK(vk.vkAllocateDescriptorSets(device.device, &allocInfo, pass.sets.data()));
    } catch (...) {
        destroyFullscreenPass(device, pass);
        throw;
    }
    return pass;
}

void destroyFullscreenPass(const Device& device, FullscreenPass& pass) {
    const DeviceFunctions& vk = device.vk;
    if (pass.pool) vk.vkDestroyDescriptorPool(device.device, pass.pool, device.allocator); // frees the sets
    if (pass.layout) vk.vkDestroyPipelineLayout(device.device, pass.layout, device.allocator);
    if (pass.setLayout) vk.vkDestroyDescriptorSetLayout(device.device, pass.setLayout, device.allocator);
    pass = {};
}

VkPipeline createFullscreenPipeline(const Device& device, const FullscreenPass& pass,
                                    std::span<const uint32_t> fragmentSpirv,
                                    std::span<const VkFormat> colorFormats,
                                    const VkSpecializationInfo* specialization) {
    GraphicsPipelineDesc desc;
    desc.vertexSpirv = fullscreen_vert_spirv;
    desc.fragmentSpirv = fragmentSpirv;
    desc.layout = pass.layout;
    desc.colorFormats.assign(colorFormats.begin(), colorFormats.end());
    desc.fragmentSpecialization = specialization;
    return createGraphicsPipeline(device, desc);
}

void recordFullscreenDraw(const Device& device, VkCommandBuffer cmd, const FullscreenPass& pass,
                          const FullscreenDraw& draw) {
    const DeviceFunctions& vk = device.vk;
    if (draw.images.size() != pass.desc.bindingCount)
        throw Error("recordFullscreenDraw: " + std::to_string(draw.images.size()) + " images for " +
                    std::to_string(pass.desc.bindingCount) + " bindings");
    if (draw.uniformBuffers.size() != pass.desc.uniformBufferCount)
        throw Error("recordFullscreenDraw: " + std::to_string(draw.uniformBuffers.size()) +
                    " uniform buffers for " + std::to_string(pass.desc.uniformBufferCount) + " bindings");
    if (!draw.inCallersScope && (draw.targets.empty() || draw.targets.size() > kMaxFullscreenTargets))
        throw Error("recordFullscreenDraw: " + std::to_string(draw.targets.size()) +
                    " targets, expected 1 to " + std::to_string(kMaxFullscreenTargets));
    const size_t targetCount = draw.inCallersScope ? 0 : draw.targets.size();
    std::array<VkRenderingAttachmentInfo, kMaxFullscreenTargets> colors{};
    for (size_t i = 0; i < targetCount; ++i) {
        colors[i].sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        colors[i].imageView = draw.targets[i];
        colors[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        colors[i].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE; // the triangle writes every pixel
        colors[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    }
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {draw.offset, draw.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = uint32_t(targetCount);
    rendering.pColorAttachments = colors.data();
    if (!draw.inCallersScope) vk.vkCmdBeginRendering(cmd, &rendering);
    setViewportAndScissor(device, cmd, draw.extent, draw.offset);
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);

    const uint32_t totalBindings = pass.desc.bindingCount + pass.desc.uniformBufferCount;
    if (totalBindings > 0) {
        std::array<VkWriteDescriptorSet, kMaxFullscreenBindings + kMaxFullscreenUniformBuffers> writes{};
        const VkDescriptorSet set = pass.desc.pushDescriptors ? VK_NULL_HANDLE : pass.sets[draw.slot];
        for (uint32_t i = 0; i < totalBindings; ++i) {
            writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            writes[i].dstSet = set;
            writes[i].dstBinding = i;
            writes[i].descriptorCount = 1;
            if (i < pass.desc.bindingCount) {
                writes[i].descriptorType = imageDescriptorType(pass.desc, i);
                writes[i].pImageInfo = &draw.images[i];
            } else {
                writes[i].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
                writes[i].pBufferInfo = &draw.uniformBuffers[i - pass.desc.bindingCount];
            }
        }
        if (pass.desc.pushDescriptors) {
            vk.vkCmdPushDescriptorSetKHR(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, 0, totalBindings,
                                         writes.data());
        } else {
            vk.vkUpdateDescriptorSets(device.device, totalBindings, writes.data(), 0, nullptr);
            vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, 0, 1, &set, 0,
                                       nullptr);
        }
    }
    if (pass.desc.pushConstantBytes)
        vk.vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, pass.desc.pushConstantBytes,
                              draw.pushConstants);
    vk.vkCmdDraw(cmd, 3, 1, 0, 0);
    if (!draw.inCallersScope) vk.vkCmdEndRendering(cmd);
}

} // namespace charcoal::core
