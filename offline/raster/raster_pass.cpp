#include "offline/raster/raster_pass.h"

#include "charcoal/error.h"
#include "core/barriers.h"
#include "core/pipeline.h"
#include "core/samplers.h"
#include "core/vk_check.h"

#include "shaders/gbuffer.frag.h"
#include "shaders/gbuffer.vert.h"
#include "shaders/gbuffer_resolve.frag.h"
#include "shaders/shared/gbuffer_params.h"

#include <glm/geometric.hpp>

#include <cstddef>
#include <cstring>
#include <string>

namespace charcoal::raster {

namespace {

using shader::GBufferPushConstants;
static_assert(sizeof(GBufferPushConstants) == 80);
static_assert(offsetof(GBufferPushConstants, light) == 64);

core::Image createAttachment(const core::Device& device, VkExtent2D extent, VkFormat format,
                             VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t samples = 1) {
    core::ImageDesc desc;
    desc.extent = extent;
    desc.format = format;
    desc.usage = usage;
    desc.aspect = aspect;
    desc.samples = VkSampleCountFlagBits(samples);
    return core::createImage(device, desc);
}

constexpr VkImageUsageFlags kColorUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | kGBufferUsage;
// Multisampled images are drawn and then read by the resolve only.
constexpr VkImageUsageFlags kMultisampledUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;

core::Buffer createFilledBuffer(const core::Device& device, const void* data, size_t bytes,
                                VkBufferUsageFlags usage) {
    core::Buffer buffer = core::createBuffer(device, bytes, usage, core::MemoryUse::Upload);
    std::memcpy(buffer.mapped, data, bytes);
    core::flushBuffer(device, buffer);
    return buffer;
}

} // namespace

void requireSamplesSupported(const core::Device& device, uint32_t samples) {
    const VkSampleCountFlags offered = device.limits.framebufferColorSampleCounts &
                                       device.limits.framebufferDepthSampleCounts &
                                       device.limits.sampledImageColorSampleCounts;
    if (samples == 1 || ((samples & (samples - 1)) == 0 && (offered & samples))) return;
    std::string counts;
    for (uint32_t c = 1; c <= 64; c *= 2)
        if (offered & c) counts += (counts.empty() ? "" : ", ") + std::to_string(c);
    throw Error("--samples " + std::to_string(samples) +
                ": the device cannot rasterize the G-buffer with that many samples per pixel; it offers " +
                counts);
}

RasterTargets createRasterTargets(const core::Device& device, VkExtent2D extent, uint32_t samples) {
    requireSamplesSupported(device, samples);
    RasterTargets g;
    g.extent = extent;
    g.samples = samples;
    try {
        g.normalCoverage =
            createAttachment(device, extent, kNormalCoverageFormat, kColorUsage, VK_IMAGE_ASPECT_COLOR_BIT);
        g.intensityUv =
            createAttachment(device, extent, kIntensityUvFormat, kColorUsage, VK_IMAGE_ASPECT_COLOR_BIT);
        // Multisampled depth is only drawn into: nothing samples or copies it.
        g.depth =
            createAttachment(device, extent, kDepthFormat,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | (samples > 1 ? 0 : kDepthUsage),
                             VK_IMAGE_ASPECT_DEPTH_BIT, samples);
        if (samples > 1) {
            g.multisampledNormalCoverage =
                createAttachment(device, extent, kNormalCoverageFormat, kMultisampledUsage,
                                 VK_IMAGE_ASPECT_COLOR_BIT, samples);
            g.multisampledIntensityUv = createAttachment(
                device, extent, kIntensityUvFormat, kMultisampledUsage, VK_IMAGE_ASPECT_COLOR_BIT, samples);
        }
    } catch (...) {
        destroyRasterTargets(device, g);
        throw;
    }
    return g;
}

void destroyRasterTargets(const core::Device& device, RasterTargets& g) {
    core::destroyImage(device, g.normalCoverage);
    core::destroyImage(device, g.intensityUv);
    core::destroyImage(device, g.depth);
    core::destroyImage(device, g.multisampledNormalCoverage);
    core::destroyImage(device, g.multisampledIntensityUv);
    g = {};
}

MeshBuffers createMeshBuffers(const core::Device& device, const Mesh& mesh) {
    MeshBuffers buffers;
    try {
        buffers.vertices =
            createFilledBuffer(device, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex),
                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        buffers.indices =
            createFilledBuffer(device, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                               VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    } catch (...) {
        destroyMeshBuffers(device, buffers);
        throw;
    }
    buffers.indexCount = uint32_t(mesh.indices.size());
    return buffers;
}

void destroyMeshBuffers(const core::Device& device, MeshBuffers& buffers) {
    core::destroyBuffer(device, buffers.vertices);
    core::destroyBuffer(device, buffers.indices);
    buffers = {};
}

RasterPass createRasterPass(const core::Device& device, uint32_t samples, uint32_t framesInFlight) {
    requireSamplesSupported(device, samples);
    RasterPass pass;
    pass.samples = samples;
    VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                              sizeof(GBufferPushConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    CHARCOAL_VK_CHECK(
        device.vk.vkCreatePipelineLayout(device.device, &layoutInfo, device.allocator, &pass.layout));

    core::GraphicsPipelineDesc desc;
    desc.vertexSpirv = gbuffer_vert_spirv;
    desc.fragmentSpirv = gbuffer_frag_spirv;
    desc.layout = pass.layout;
    desc.colorFormats = {kNormalCoverageFormat, kIntensityUvFormat};
    desc.depthFormat = kDepthFormat;
    desc.vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertexAttributes = {
        {shader::kVertexLocationPosition, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {shader::kVertexLocationNormal, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {shader::kVertexLocationUv, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
    };
    desc.depthTest = true;
    desc.depthWrite = true;
    desc.samples = VkSampleCountFlagBits(samples);
    try {
        pass.pipeline = core::createGraphicsPipeline(device, desc);
        if (samples > 1) {
            pass.resolveSampler = core::createSampler(device, core::kPointClampSampler);
            pass.resolve =
                core::createFullscreenPass(device, {shader::kResolveBindingCount, 0, framesInFlight, false});
            const int32_t count = int32_t(samples);
            const VkSpecializationMapEntry entry{0, 0, sizeof(count)};
            const VkSpecializationInfo specialization{1, &entry, sizeof(count), &count};
            const VkFormat formats[] = {kNormalCoverageFormat, kIntensityUvFormat};
            pass.resolvePipeline = core::createFullscreenPipeline(
                device, pass.resolve, gbuffer_resolve_frag_spirv, formats, &specialization);
        }
    } catch (...) {
        destroyRasterPass(device, pass);
        throw;
    }
    return pass;
}

void destroyRasterPass(const core::Device& device, RasterPass& pass) {
    if (pass.resolvePipeline)
        device.vk.vkDestroyPipeline(device.device, pass.resolvePipeline, device.allocator);
    core::destroyFullscreenPass(device, pass.resolve);
    if (pass.resolveSampler) device.vk.vkDestroySampler(device.device, pass.resolveSampler, device.allocator);
    if (pass.pipeline) device.vk.vkDestroyPipeline(device.device, pass.pipeline, device.allocator);
    if (pass.layout) device.vk.vkDestroyPipelineLayout(device.device, pass.layout, device.allocator);
    pass = {};
}

void recordRasterPass(const core::Device& device, VkCommandBuffer cmd, const RasterPass& pass,
                      const MeshBuffers& mesh, const RasterTargets& g, const glm::mat4& viewProjection,
                      glm::vec3 lightDirection, uint32_t slot) {
    const core::DeviceFunctions& vk = device.vk;
    if (g.samples != pass.samples)
        throw Error("recordRasterPass: targets of " + std::to_string(g.samples) + " samples, a pass for " +
                    std::to_string(pass.samples));
    const bool resolve = g.samples > 1;
    // Where the mesh is drawn: the G-buffer itself, or its multisampled twins that the resolve reads.
    const core::Image& drawnNormal = resolve ? g.multisampledNormalCoverage : g.normalCoverage;
    const core::Image& drawnSurface = resolve ? g.multisampledIntensityUv : g.intensityUv;
    // Every pixel is cleared, so earlier contents are discarded; a previous frame's sampling of these
    // images is ordered before our writes by the same barrier.
    VkImageMemoryBarrier2 toAttachment[] = {
        core::imageBarrier(drawnNormal.image, imageStates::fragmentShaderSampled,
                           imageStates::colorAttachmentWritten),
        core::imageBarrier(drawnSurface.image, imageStates::fragmentShaderSampled,
                           imageStates::colorAttachmentWritten),
        core::imageBarrier(g.depth.image, imageStates::depthAttachmentWritten,
                           imageStates::depthAttachmentWritten, VK_IMAGE_ASPECT_DEPTH_BIT),
    };
    for (VkImageMemoryBarrier2& barrier : toAttachment)
        barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    core::pipelineBarrier(device, cmd, toAttachment);

    VkRenderingAttachmentInfo colors[2]{};
    for (int i = 0; i < 2; ++i) {
        colors[i].sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        colors[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        colors[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        colors[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        colors[i].clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    }
    colors[shader::kGBufferLocationNormalCoverage].imageView = drawnNormal.view;
    colors[shader::kGBufferLocationIntensityUv].imageView = drawnSurface.view;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = g.depth.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};

    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, g.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 2;
    rendering.pColorAttachments = colors;
    rendering.pDepthAttachment = &depth;
    vk.vkCmdBeginRendering(cmd, &rendering);
    core::setViewportAndScissor(device, cmd, g.extent);
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipeline);
    GBufferPushConstants pc{};
    pc.viewProjection = viewProjection;
    pc.light = glm::vec4(glm::normalize(lightDirection), 0.0f);
    vk.vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                          sizeof(pc), &pc);
    VkDeviceSize offset = 0;
    vk.vkCmdBindVertexBuffers(cmd, 0, 1, &mesh.vertices.buffer, &offset);
    vk.vkCmdBindIndexBuffer(cmd, mesh.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vk.vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
    vk.vkCmdEndRendering(cmd);
    if (!resolve) return;

    // Fractional coverage from the samples (shaders/gbuffer_resolve.frag), into the G-buffer images.
    VkImageMemoryBarrier2 toResolve[] = {
        core::imageBarrier(drawnNormal.image, imageStates::colorAttachmentWritten,
                           imageStates::fragmentShaderSampled),
        core::imageBarrier(drawnSurface.image, imageStates::colorAttachmentWritten,
                           imageStates::fragmentShaderSampled),
        // Every pixel is rewritten: the old contents go, after a previous frame's sampling of them.
        core::imageBarrier(g.normalCoverage.image, imageStates::fragmentShaderSampled,
                           imageStates::colorAttachmentWritten),
        core::imageBarrier(g.intensityUv.image, imageStates::fragmentShaderSampled,
                           imageStates::colorAttachmentWritten),
    };
    toResolve[2].oldLayout = toResolve[3].oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    core::pipelineBarrier(device, cmd, toResolve);
    const VkDescriptorImageInfo samples[shader::kResolveBindingCount] = {
        {pass.resolveSampler, drawnNormal.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {pass.resolveSampler, drawnSurface.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    const VkImageView targets[] = {g.normalCoverage.view, g.intensityUv.view};
    core::recordFullscreenDraw(
        device, cmd, pass.resolve,
        {pass.resolvePipeline, targets, g.extent, samples, nullptr, slot % pass.resolve.desc.framesInFlight});
}

} // namespace charcoal::raster
