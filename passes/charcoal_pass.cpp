// The drop-in charcoal pass: charcoal::Context (include/charcoal/charcoal.h).
#include "charcoal/charcoal.h"

#include "core/barriers.h"
#include "core/device.h"
#include "core/fullscreen_pass.h"
#include "core/samplers.h"
#include "core/vk_check.h"
#include "passes/input_formats.h"
#include "textures/texture_set.h"

#include "shaders/charcoal.frag.h"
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
    VkSampler gbufferSampler = VK_NULL_HANDLE;
    core::FullscreenPass pass;
    VkPipeline pipeline = VK_NULL_HANDLE;
    textures::TextureSet textures;

    explicit Impl(const ContextCreateInfo& info);
    ~Impl();
    void destroy();
    void checkFrame(const FrameInfo& frame) const;
    std::array<VkDescriptorImageInfo, shader::kBindingCount> descriptors(const GBufferInput& gbuffer) const;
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

    try {
        gbufferSampler = core::createSampler(device, core::kPointClampSampler);
        pass = core::createFullscreenPass(
            device, {shader::kBindingCount, sizeof(CharcoalPushConstants), framesInFlight, info.pushDescriptors});
        pipeline = core::createFullscreenPipeline(device, pass, charcoal_frag_spirv, outputFormat);
        textures = textures::createTextureSet(device, framesInFlight);
    } catch (...) {
        destroy();
        throw;
    }
}

Context::Impl::~Impl() {
    destroy();
}

void Context::Impl::destroy() {
    if (!device.device) return;
    const core::DeviceFunctions& vk = device.vk;
    textures::destroyTextureSet(device, textures);
    if (pipeline) vk.vkDestroyPipeline(device.device, pipeline, device.allocator);
    core::destroyFullscreenPass(device, pass);
    if (gbufferSampler) vk.vkDestroySampler(device.device, gbufferSampler, device.allocator);
    pipeline = VK_NULL_HANDLE;
    gbufferSampler = VK_NULL_HANDLE;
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

std::array<VkDescriptorImageInfo, shader::kBindingCount> Context::Impl::descriptors(const GBufferInput& g) const {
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
    return images;
}

// Library mode: from the caller's declared states into the pass's (before) and back out (after). An image
// that appears in several roles is transitioned once.
// Fixed storage: record() allocates nothing per frame.
void Context::Impl::recordBarriers(VkCommandBuffer cmd, const FrameInfo& frame, bool before) const {
    core::ImageBarrierBatch<kMaxGBufferImages + 2> batch; // G-buffer images, depth, output
    auto add = [&](VkImage image, const ImageState& theirs, const ImageState& ours, VkImageAspectFlags aspects) {
        batch.add(before ? core::imageBarrier(image, theirs, ours, aspects, 1)
                         : core::imageBarrier(image, ours, theirs, aspects, 1));
    };
    const GBufferInput& g = frame.gbuffer;
    for (uint32_t i = 0; i < g.imageCount; ++i)
        add(g.images[i].image, before ? g.images[i].before : g.images[i].after,
            imageStates::fragmentShaderSampled, VK_IMAGE_ASPECT_COLOR_BIT);
    if (usesDepth(g))
        add(g.depth.image, before ? g.depth.before : g.depth.after, kDepthSampled,
            passes::barrierAspects(g.depth.format));
    const OutputImage& out = frame.output;
    add(out.image, before ? out.before : out.after, imageStates::colorAttachmentWritten, VK_IMAGE_ASPECT_COLOR_BIT);
    batch.record(device, cmd);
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
    VkCommandBuffer cmd = frame.commandBuffer;
    uint32_t slot = frame.frameIndex % s.framesInFlight;

    textures::updateTextures(s.device, s.textures, cmd, slot, frame.params.seed, frame.params.alpha);
    if (s.barrierMode == BarrierMode::Library) s.recordBarriers(cmd, frame, true);

    const std::array<VkDescriptorImageInfo, shader::kBindingCount> images = s.descriptors(frame.gbuffer);
    const CharcoalPushConstants pc = packPushConstants(frame, passes::outputIsLinear(s.outputFormat));
    core::recordFullscreenDraw(s.device, cmd, s.pass, {s.pipeline, frame.output.view, frame.extent, images, &pc, slot});

    if (s.barrierMode == BarrierMode::Library) s.recordBarriers(cmd, frame, false);
}

} // namespace charcoal
