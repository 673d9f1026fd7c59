// The drop-in charcoal pass: charcoal::Context (include/charcoal/charcoal.h).
#include "charcoal/charcoal.h"

#include "core/barriers.h"
#include "core/device.h"
#include "core/pipeline.h"
#include "core/vk_check.h"
#include "passes/input_formats.h"
#include "textures/texture_set.h"

#include "shaders/charcoal.frag.h"
#include "shaders/fullscreen.vert.h"
#include "shaders/shared/charcoal_params.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

namespace charcoal {

namespace {

using shader::CharcoalPushConstants;

// The C++ view of the GLSL block must match std430 exactly: eight 16-byte rows, no padding, and within the
// 128 bytes every Vulkan device guarantees for push constants.
static_assert(sizeof(CharcoalPushConstants) == 128);
static_assert(offsetof(CharcoalPushConstants, lightAmbient) == 0);
static_assert(offsetof(CharcoalPushConstants, tone) == 16);
static_assert(offsetof(CharcoalPushConstants, noise) == 32);
static_assert(offsetof(CharcoalPushConstants, paperLight) == 48);
static_assert(offsetof(CharcoalPushConstants, inkColor) == 64);
static_assert(offsetof(CharcoalPushConstants, paperColor) == 80);
static_assert(offsetof(CharcoalPushConstants, frame) == 96);
static_assert(offsetof(CharcoalPushConstants, channels) == 112);
static_assert(shader::kMaxGBufferImages == kMaxGBufferImages);
static_assert(uint32_t(NormalEncoding::SignedXyz) == shader::kNormalSignedXyz &&
              uint32_t(NormalEncoding::UnormXyz) == shader::kNormalUnormXyz &&
              uint32_t(NormalEncoding::SignedOctahedral) == shader::kNormalSignedOctahedral &&
              uint32_t(NormalEncoding::UnormOctahedral) == shader::kNormalUnormOctahedral);

constexpr uint32_t kMaxFramesInFlight = 8;
// Depth is sampled in SHADER_READ_ONLY_OPTIMAL like the colour images: unlike the depth-stencil read-only
// layouts it asks nothing of the image but SAMPLED usage.
constexpr VkImageLayout kDepthReadLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr ImageState kDepthSampled = imageStates::fragmentShaderSampled;

glm::vec3 toVec3(const Vec3& v) {
    return glm::vec3(v.x, v.y, v.z);
}

uint32_t channelRef(ChannelRef ref) {
    return ref.image * shader::kChannelsPerImage + ref.channel;
}

CharcoalPushConstants packPushConstants(const FrameInfo& frame, bool linearOutput) {
    const Params& p = frame.params;
    const GBufferInput& g = frame.gbuffer;
    glm::vec3 light = glm::normalize(toVec3(p.light));
    // Normals in view space are lit by the light in view space: one matrix product here instead of one
    // per pixel in the shader.
    if (g.normalSpace == NormalSpace::View) {
        glm::mat4 worldToView;
        std::memcpy(&worldToView[0][0], g.worldToView, sizeof(g.worldToView));
        light = glm::normalize(glm::mat3(worldToView) * light);
    }
    CharcoalPushConstants pc{};
    pc.lightAmbient = glm::vec4(light, p.ambient);
    pc.tone = glm::vec4(p.oversaturation, p.alpha, p.ratio, 0.0f);
    pc.noise = glm::vec4(p.uScale, p.vScale, p.grainScale, p.paperScale);
    pc.paperLight = glm::vec4(glm::normalize(toVec3(p.paperLight)), p.paperRelief);
    pc.inkColor = glm::vec4(toVec3(p.inkColor), 0.0f);
    pc.paperColor = glm::vec4(toVec3(p.paperColor), 0.0f);
    uint32_t flags = (g.hasIntensity ? shader::kFlagIntensityFromGBuffer : 0u) |
                     (linearOutput ? shader::kFlagLinearOutput : 0u) |
                     (g.coverageSource != CoverageSource::Channel ? shader::kFlagCoverageFromDepth : 0u) |
                     (g.coverageSource == CoverageSource::DepthReversed ? shader::kFlagDepthReversed : 0u);
    pc.frame = glm::uvec4(flags, frame.extent.width, frame.extent.height, uint32_t(g.normalEncoding));
    pc.channels =
        glm::uvec4(channelRef(g.normal), channelRef(g.intensity), channelRef(g.uv), channelRef(g.coverage));
    return pc;
}

std::string extentText(VkExtent2D e) {
    return std::to_string(e.width) + "x" + std::to_string(e.height);
}

bool usesDepth(const GBufferInput& g) {
    return g.coverageSource != CoverageSource::Channel;
}

} // namespace

struct Context::Impl {
    core::Device device;
    VkExtent2D maxExtent{};
    VkFormat outputFormat = VK_FORMAT_UNDEFINED;
    uint32_t framesInFlight = 0;
    BarrierMode barrierMode = BarrierMode::Library;
    bool pushDescriptors = false;
    VkSampler gbufferSampler = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE; // none with push descriptors
    std::vector<VkDescriptorSet> sets;      // one per frame in flight, without push descriptors
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    textures::TextureSet textures;

    explicit Impl(const ContextCreateInfo& info);
    ~Impl();
    void createDescriptors();
    void destroy();
    void checkFrame(const FrameInfo& frame) const;
    void bindDescriptors(VkCommandBuffer cmd, uint32_t slot, const GBufferInput& gbuffer);
    void recordBarriers(VkCommandBuffer cmd, const FrameInfo& frame, bool before) const;
};

Context::Impl::Impl(const ContextCreateInfo& info) {
    if (info.maxExtent.width == 0 || info.maxExtent.height == 0)
        throw Error("ContextCreateInfo::maxExtent is " + extentText(info.maxExtent) +
                    ": both sides must be > 0");
    if (info.framesInFlight < 1 || info.framesInFlight > kMaxFramesInFlight)
        throw Error("ContextCreateInfo::framesInFlight is " + std::to_string(info.framesInFlight) +
                    ": expected 1 to " + std::to_string(kMaxFramesInFlight));
    std::span<const VkFormat> formats = passes::outputFormats();
    if (std::find(formats.begin(), formats.end(), info.outputFormat) == formats.end())
        throw Error(std::string("ContextCreateInfo::outputFormat ") + passes::formatName(info.outputFormat) +
                    " is not an output format of the pass (RGBA8/BGRA8 UNORM or SRGB, A2B10G10R10_UNORM, "
                    "RGBA16F)");
    device = core::makeDevice(info.instance, info.physicalDevice, info.device, info.queueFamilyIndex,
                              info.getInstanceProcAddr, info.getDeviceProcAddr, info.allocator,
                              info.pipelineCache);
    if (info.maxExtent.width > device.limits.maxImageDimension2D ||
        info.maxExtent.height > device.limits.maxImageDimension2D)
        throw Error("ContextCreateInfo::maxExtent " + extentText(info.maxExtent) +
                    " exceeds the device's limit of " + std::to_string(device.limits.maxImageDimension2D));
    VkFormatProperties formatProperties;
    device.vki.vkGetPhysicalDeviceFormatProperties(device.physicalDevice, info.outputFormat,
                                                   &formatProperties);
    if (!(formatProperties.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT))
        throw Error(std::string("ContextCreateInfo::outputFormat ") + passes::formatName(info.outputFormat) +
                    " cannot be a colour attachment on this device");
    if (info.pushDescriptors && !device.vk.vkCmdPushDescriptorSetKHR)
        throw Error("ContextCreateInfo::pushDescriptors is set but the device does not provide "
                    "vkCmdPushDescriptorSetKHR: enable VK_KHR_push_descriptor when creating it");
    maxExtent = info.maxExtent;
    outputFormat = info.outputFormat;
    framesInFlight = info.framesInFlight;
    barrierMode = info.barrierMode;
    pushDescriptors = info.pushDescriptors;

    try {
        createDescriptors();
        VkPushConstantRange pushRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(CharcoalPushConstants)};
        VkPipelineLayoutCreateInfo pipelineLayoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pipelineLayoutInfo.setLayoutCount = 1;
        pipelineLayoutInfo.pSetLayouts = &setLayout;
        pipelineLayoutInfo.pushConstantRangeCount = 1;
        pipelineLayoutInfo.pPushConstantRanges = &pushRange;
        CHARCOAL_VK_CHECK(device.vk.vkCreatePipelineLayout(device.device, &pipelineLayoutInfo,
                                                           device.allocator, &pipelineLayout));
        core::GraphicsPipelineDesc desc;
        desc.vertexSpirv = fullscreen_vert_spirv;
        desc.fragmentSpirv = charcoal_frag_spirv;
        desc.layout = pipelineLayout;
        desc.colorFormats = {outputFormat};
        pipeline = core::createGraphicsPipeline(device, desc);
        textures = textures::createTextureSet(device, framesInFlight);
    } catch (...) {
        destroy();
        throw;
    }
}

void Context::Impl::createDescriptors() {
    const core::DeviceFunctions& vk = device.vk;
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = samplerInfo.minFilter = VK_FILTER_NEAREST;
    samplerInfo.addressModeU = samplerInfo.addressModeV = samplerInfo.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    CHARCOAL_VK_CHECK(vk.vkCreateSampler(device.device, &samplerInfo, device.allocator, &gbufferSampler));

    std::array<VkDescriptorSetLayoutBinding, shader::kBindingCount> bindings{};
    for (uint32_t i = 0; i < bindings.size(); ++i) {
        bindings[i].binding = i;
        bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    }
    VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layoutInfo.flags = pushDescriptors ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR : 0;
    layoutInfo.bindingCount = uint32_t(bindings.size());
    layoutInfo.pBindings = bindings.data();
    CHARCOAL_VK_CHECK(
        vk.vkCreateDescriptorSetLayout(device.device, &layoutInfo, device.allocator, &setLayout));
    if (pushDescriptors) return;

    // Without push descriptors: one set per frame in flight, rewritten when its slot comes round, so the
    // descriptor use is bounded by framesInFlight whatever the number of frames.
    VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                  shader::kBindingCount * framesInFlight};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = framesInFlight;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    CHARCOAL_VK_CHECK(vk.vkCreateDescriptorPool(device.device, &poolInfo, device.allocator, &pool));
    std::vector<VkDescriptorSetLayout> layouts(framesInFlight, setLayout);
    VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = pool;
    allocInfo.descriptorSetCount = framesInFlight;
    allocInfo.pSetLayouts = layouts.data();
    sets.resize(framesInFlight);
    CHARCOAL_VK_CHECK(vk.vkAllocateDescriptorSets(device.device, &allocInfo, sets.data()));
}

Context::Impl::~Impl() {
    destroy();
}

void Context::Impl::destroy() {
    if (!device.device) return;
    const core::DeviceFunctions& vk = device.vk;
    textures::destroyTextureSet(device, textures);
    if (pipeline) vk.vkDestroyPipeline(device.device, pipeline, device.allocator);
    if (pipelineLayout) vk.vkDestroyPipelineLayout(device.device, pipelineLayout, device.allocator);
    if (pool) vk.vkDestroyDescriptorPool(device.device, pool, device.allocator); // frees the sets
    if (setLayout) vk.vkDestroyDescriptorSetLayout(device.device, setLayout, device.allocator);
    if (gbufferSampler) vk.vkDestroySampler(device.device, gbufferSampler, device.allocator);
    pipeline = VK_NULL_HANDLE;
    pipelineLayout = VK_NULL_HANDLE;
    pool = VK_NULL_HANDLE;
    setLayout = VK_NULL_HANDLE;
    gbufferSampler = VK_NULL_HANDLE;
    sets.clear();
}

void Context::Impl::checkFrame(const FrameInfo& frame) const {
    if (!frame.commandBuffer) throw Error("FrameInfo::commandBuffer is null");
    if (frame.extent.width == 0 || frame.extent.height == 0)
        throw Error("FrameInfo::extent is " + extentText(frame.extent) + ": both sides must be > 0");
    if (frame.extent.width > maxExtent.width || frame.extent.height > maxExtent.height)
        throw Error("FrameInfo::extent " + extentText(frame.extent) + " exceeds the context's maxExtent " +
                    extentText(maxExtent));
    passes::checkGBuffer(frame.gbuffer);
    passes::checkOutput(frame.output, outputFormat);
    if (std::string problem = validateParams(frame.params); !problem.empty())
        throw Error("FrameInfo::params: " + problem);
}

void Context::Impl::bindDescriptors(VkCommandBuffer cmd, uint32_t slot, const GBufferInput& g) {
    std::array<VkDescriptorImageInfo, shader::kBindingCount> images{};
    // Unused G-buffer bindings repeat image 0: every binding must hold a valid view, and the shader only
    // reads the ones the channel references name.
    for (uint32_t i = 0; i < shader::kMaxGBufferImages; ++i) {
        const InputImage& image = g.images[i < g.imageCount ? i : 0];
        images[shader::kBindingGBuffer0 + i] = {gbufferSampler, image.view,
                                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    }
    images[shader::kBindingDepth] =
        usesDepth(g) ? VkDescriptorImageInfo{gbufferSampler, g.depth.view, kDepthReadLayout}
                     : images[shader::kBindingGBuffer0];
    images[shader::kBindingRandomNoise] = {textures.repeatSampler, textures.randomNoise.view,
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    images[shader::kBindingContrastNoise] = {textures.contrastSampler, textures.contrastNoise.view,
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    images[shader::kBindingPaper] = {textures.repeatSampler, textures.paperNormals.view,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    std::array<VkWriteDescriptorSet, shader::kBindingCount> writes{};
    VkDescriptorSet set = pushDescriptors ? VK_NULL_HANDLE : sets[slot];
    for (uint32_t i = 0; i < writes.size(); ++i) {
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstSet = set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[i].pImageInfo = &images[i];
    }
    if (pushDescriptors) {
        device.vk.vkCmdPushDescriptorSetKHR(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 0,
                                            uint32_t(writes.size()), writes.data());
    } else {
        device.vk.vkUpdateDescriptorSets(device.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
        device.vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 0, 1, &set, 0,
                                          nullptr);
    }
}

// Library mode: from the caller's declared states into the pass's (before) and back out (after). An image
// that appears in several roles is transitioned once.
// Fixed storage: record() allocates nothing per frame.
void Context::Impl::recordBarriers(VkCommandBuffer cmd, const FrameInfo& frame, bool before) const {
    std::array<VkImageMemoryBarrier2, kMaxGBufferImages + 2> storage; // G-buffer images, depth, output
    size_t count = 0;
    auto push = [&](const VkImageMemoryBarrier2& barrier) { storage[count++] = barrier; };
    auto add = [&](const InputImage& image, const ImageState& working, VkImageAspectFlags aspects) {
        for (size_t i = 0; i < count; ++i)
            if (storage[i].image == image.image) return;
        push(before ? core::imageBarrier(image.image, image.before, working, aspects, 1)
                    : core::imageBarrier(image.image, working, image.after, aspects, 1));
    };
    const GBufferInput& g = frame.gbuffer;
    for (uint32_t i = 0; i < g.imageCount; ++i)
        add(g.images[i], imageStates::fragmentShaderSampled, VK_IMAGE_ASPECT_COLOR_BIT);
    if (usesDepth(g)) add(g.depth, kDepthSampled, passes::barrierAspects(g.depth.format));
    const OutputImage& out = frame.output;
    push(before ? core::imageBarrier(out.image, out.before, imageStates::colorAttachmentWritten,
                                     VK_IMAGE_ASPECT_COLOR_BIT, 1)
                : core::imageBarrier(out.image, imageStates::colorAttachmentWritten, out.after,
                                     VK_IMAGE_ASPECT_COLOR_BIT, 1));
    core::pipelineBarrier(device, cmd, std::span(storage.data(), count));
}

Context::Context(const ContextCreateInfo& info) : impl_(std::make_unique<Impl>(info)) {
}
Context::~Context() = default;
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;

PassRequirements Context::requirements() {
    return {imageStates::fragmentShaderSampled, kDepthSampled, imageStates::colorAttachmentWritten};
}

std::span<const VkFormat> Context::supportedOutputFormats() {
    return passes::outputFormats();
}

void Context::record(const FrameInfo& frame) {
    Impl& s = *impl_;
    s.checkFrame(frame);
    const core::DeviceFunctions& vk = s.device.vk;
    VkCommandBuffer cmd = frame.commandBuffer;
    uint32_t slot = frame.frameIndex % s.framesInFlight;

    textures::updateTextures(s.device, s.textures, cmd, slot, frame.params.seed, frame.params.alpha);
    if (s.barrierMode == BarrierMode::Library) s.recordBarriers(cmd, frame, true);

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = frame.output.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE; // the fullscreen triangle writes every pixel
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, frame.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    vk.vkCmdBeginRendering(cmd, &rendering);
    core::setViewportAndScissor(s.device, cmd, frame.extent);
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.pipeline);
    s.bindDescriptors(cmd, slot, frame.gbuffer);
    CharcoalPushConstants pc = packPushConstants(frame, passes::outputIsLinear(s.outputFormat));
    vk.vkCmdPushConstants(cmd, s.pipelineLayout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc), &pc);
    vk.vkCmdDraw(cmd, 3, 1, 0, 0);
    vk.vkCmdEndRendering(cmd);

    if (s.barrierMode == BarrierMode::Library) s.recordBarriers(cmd, frame, false);
}

} // namespace charcoal
