// The drop-in charcoal pass: charcoal::Context (include/charcoal/charcoal.h).
#include "charcoal/charcoal.h"

#include "core/barriers.h"
#include "core/device.h"
#include "core/fullscreen_pass.h"
#include "core/samplers.h"
#include "core/vk_check.h"
#include "passes/charcoal_descriptors.h"
#include "passes/drawing_uniforms.h"
#include "passes/gbuffer_reads.h"
#include "passes/input_formats.h"
#include "passes/output_encoding.h"
#include "passes/paper_bake.h"
#include "passes/pipeline_variants.h"
#include "passes/push_constants.h"
#include "passes/tone_abstraction.h"
#include "passes/tone_key.h"
#include "textures/texture_set.h"

#include "shaders/shared/charcoal_params.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <future>
#include <optional>
#include <string>
#include <vector>

namespace charcoal {

namespace {

using shader::CharcoalPushConstants;

static_assert(shader::kMaxGBufferImages == kMaxGBufferImages);

constexpr uint32_t kMaxFramesInFlight = 8;
constexpr uint32_t kMaxViewsPerFrame = 8;
constexpr uint32_t kMaxSlots = kMaxFramesInFlight * kMaxViewsPerFrame;
// The state of passes::kDepthReadLayout.
constexpr ImageState kDepthSampled = imageStates::fragmentShaderSampled;

std::string extentText(VkExtent2D e) {
    return std::to_string(e.width) + "x" + std::to_string(e.height);
}

// The largest extent a Context is made for or resized to (`name`: the field or call, for the message):
// both sides > 0 and, once the device's `limit` is known, within it.
void checkMaxExtent(const std::string& name, VkExtent2D extent, uint32_t limit = UINT32_MAX) {
    if (extent.width == 0 || extent.height == 0)
        throw Error(name + " is " + extentText(extent) + ": both sides must be > 0");
    if (extent.width > limit || extent.height > limit)
        throw Error(name + " " + extentText(extent) + " exceeds the device's limit of " +
                    std::to_string(limit));
}

// A frame samples its grain model's textures only (shaders/charcoal.frag specializes on the model).
textures::TextureNeeds texturesFor(const Params& params) {
    return {params.grain == GrainModel::Classic, params.grain == GrainModel::Coherent, params.paperPattern};
}

// What prepare() covers and isPrepared() checks: every layout the Context draws (declared at creation, or
// seen since) and `more`.
std::vector<GBufferLayout> layoutsToPrepare(const passes::PipelineVariants& pipelines,
                                            std::span<const GBufferLayout> more) {
    std::vector<GBufferLayout> all = passes::compiledLayouts(pipelines);
    for (const GBufferLayout& layout : more)
        if (std::find(all.begin(), all.end(), layout) == all.end()) all.push_back(layout);
    return all;
}

// The charcoal pass's pipeline that `params` draw `layout` with, reading the G-buffer as storage images or
// through samplers.
passes::PipelineKey passKey(const GBufferLayout& layout, const Params& params, VkFormat gbufferStorage) {
    return {layout,       params.grain,  params.debugView, passes::abstractsTone(params),
            params.layer, gbufferStorage};
}
} // namespace

struct Context::Impl {
    core::MemoryLedger ledger; // before `device`, which points at it
    core::Device device;
    VkExtent2D maxExtent{};
    VkFormat outputFormat = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR outputColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    uint32_t framesInFlight = 0;
    uint32_t viewsPerFrame = 1;
    // The frameIndex each view last recorded, + 1 (0: nothing yet). The Context cannot see the caller's
    // fences, but it can see one frame recorded twice for a view: that second record() would overwrite the
    // staging texels and descriptors the first one's commands are still to read. Only the one just before
    // counts, so a slot-style index (frameIndex = f % framesInFlight, a common engine habit) coming round
    // is a new frame, as a counter is.
    std::array<uint64_t, kMaxViewsPerFrame> lastFrameOfView{};
    BarrierMode barrierMode = BarrierMode::Library;
    bool debugLabels = false;
    VkSampler gbufferSampler = VK_NULL_HANDLE;
    core::FullscreenPass pass;
    // ContextCreateInfo::gbufferStorageFormat (UNDEFINED: none), and the pass whose layout reads the
    // G-buffer as storage images, made only with one; the pipelines compiled ahead (creation, prepare) are its.
    VkFormat gbufferStorageFormat = VK_FORMAT_UNDEFINED;
    core::FullscreenPass storagePass;
    passes::PipelineVariants pipelines;
    passes::PaperBake paper;
    passes::ToneCurve toneCurve;
    passes::ToneAbstraction abstraction;
    passes::ToneKey toneKey;
    passes::DrawingBuffer drawingBuffer;
    textures::TextureSet textures;
    textures::TexelCache texels;    // prepare() fills it from any thread; record() uploads from it
    textures::TexelStaging staging; // prepare() stages the texels it made; record() copies out of them

    explicit Impl(const ContextCreateInfo& info);
    ~Impl();
    void destroy();
    void checkFrame(const FrameInfo& frame) const;
    void checkView(const FrameInfo& frame) const; // the view is one of the Context's (checkFrame's first)
    uint32_t slotOf(const FrameInfo& frame) const {
        return (frame.frameIndex % framesInFlight) * viewsPerFrame + frame.view;
    }
    // The format this frame's G-buffer is read as storage images of (passes/gbuffer_reads.h), or
    // VK_FORMAT_UNDEFINED: sampled.
    VkFormat storageFormatOf(const GBufferInput& gbuffer) const {
        return passes::readsAsStorage(gbufferStorageFormat, gbuffer) ? gbufferStorageFormat
                                                                     : VK_FORMAT_UNDEFINED;
    }
    const core::FullscreenPass& passFor(VkFormat storageFormat) const {
        return storageFormat != VK_FORMAT_UNDEFINED ? storagePass : pass;
    }
    // The pipeline `params` draw `layout` with, reading the G-buffer as storage images of `storageFormat`
    // (VK_FORMAT_UNDEFINED: sampled), compiled when new.
    VkPipeline pipelineFor(const GBufferLayout& layout, const Params& params, VkFormat storageFormat) {
        return passes::pipelineFor(device, passFor(storageFormat), pipelines,
                                   passKey(layout, params, storageFormat));
    }
    void recordBarriers(VkCommandBuffer cmd, const FrameInfo& frame, VkFormat storageFormat,
                        bool before) const;
    void beginLabel(VkCommandBuffer cmd, const FrameInfo& frame, const char* what) const;
    void endLabel(VkCommandBuffer cmd) const;
    void timestamp(VkCommandBuffer cmd, const FrameInfo& frame, bool first) const;

    // What the pass's draw needs once everything before it is recorded (recordSetup), kept for the
    // recordDraw() in the caller's rendering scope.
    struct Draw {
        VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
        uint32_t frameIndex = 0;
        VkPipeline pipeline = VK_NULL_HANDLE;
        VkFormat storageFormat = VK_FORMAT_UNDEFINED; // the G-buffer's, read as storage images; or sampled
        CharcoalPushConstants pc{};
        VkDescriptorBufferInfo drawing{};
        passes::CharcoalDescriptors images{};
        uint32_t slot = 0;
        VkExtent2D extent{};
        VkOffset2D outputOffset{};
        VkImageView output = VK_NULL_HANDLE;
    };
    // A recordSetup() whose recordDraw() is still to come, per view (empty: none).
    std::array<std::optional<Draw>, kMaxViewsPerFrame> pendingDraws;
    // Everything before the draw: the uploads and bakes of the pass's own images, the key and the
    // abstraction, and (Library mode) the barriers into the pass's states.
    // Begins the debug label `what` (left open) and writes the first timestamp.
    Draw recordSetup(const FrameInfo& frame, const char* what);
    // The draw, in the pass's own rendering scope or in the caller's; then (Library mode) the barriers back,
    // the second timestamp and the end of the open debug label. Claims the frame for its view.
    void recordDraw(const FrameInfo& frame, const Draw& draw, bool inCallersScope);
};

Context::Impl::Impl(const ContextCreateInfo& info) {
    checkMaxExtent("ContextCreateInfo::maxExtent", info.maxExtent); // before the device: the first refusal
    if (info.framesInFlight < 1 || info.framesInFlight > kMaxFramesInFlight)
        throw Error("ContextCreateInfo::framesInFlight is " + std::to_string(info.framesInFlight) +
                    ": expected 1 to " + std::to_string(kMaxFramesInFlight));
    if (info.viewsPerFrame < 1 || info.viewsPerFrame > kMaxViewsPerFrame)
        throw Error("ContextCreateInfo::viewsPerFrame is " + std::to_string(info.viewsPerFrame) +
                    ": expected 1 to " + std::to_string(kMaxViewsPerFrame) + " (the record()s of one frame)");
    std::span<const VkFormat> formats = passes::outputFormats();
    if (std::find(formats.begin(), formats.end(), info.outputFormat) == formats.end())
        throw Error(std::string("ContextCreateInfo::outputFormat ") + passes::formatName(info.outputFormat) +
                    " is not an output format of the pass (RGBA8/BGRA8 UNORM or SRGB, A2B10G10R10_UNORM, "
                    "RGBA16F)");
    const uint32_t encoding = passes::outputEncoding(info.outputFormat, info.outputColorSpace);
    device = core::makeDevice(info.instance, info.physicalDevice, info.device, info.queueFamilyIndex,
                              info.getInstanceProcAddr, info.getDeviceProcAddr, info.allocator,
                              info.pipelineCache);
    device.ledger = &ledger;
    device.memoryAllocator = info.memoryAllocator;
    checkMaxExtent("ContextCreateInfo::maxExtent", info.maxExtent, device.limits.maxImageDimension2D);
    VkFormatProperties formatProperties;
    device.vki.vkGetPhysicalDeviceFormatProperties(device.physicalDevice, info.outputFormat,
                                                   &formatProperties);
    if (!(formatProperties.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT))
        throw Error(std::string("ContextCreateInfo::outputFormat ") + passes::formatName(info.outputFormat) +
                    " cannot be a colour attachment on this device");
    if (info.gbufferStorageFormat != VK_FORMAT_UNDEFINED) {
        VkFormatProperties storage;
        device.vki.vkGetPhysicalDeviceFormatProperties(device.physicalDevice, info.gbufferStorageFormat,
                                                       &storage);
        passes::checkStorageFormat(info.gbufferStorageFormat, storage.optimalTilingFeatures);
    }
    if (info.debugLabels &&
        (!device.vk.vkCmdBeginDebugUtilsLabelEXT || !device.vk.vkCmdEndDebugUtilsLabelEXT))
        throw Error("ContextCreateInfo::debugLabels is set but vkCmdBeginDebugUtilsLabelEXT is not provided: "
                    "enable VK_EXT_debug_utils when creating the instance (VkInstanceCreateInfo::"
                    "ppEnabledExtensionNames), or clear the flag");
    if (info.pushDescriptors && !device.vk.vkCmdPushDescriptorSetKHR)
        throw Error("ContextCreateInfo::pushDescriptors is set but the device does not provide "
                    "vkCmdPushDescriptorSetKHR: enable VK_KHR_push_descriptor when creating it");
    if (std::string problem = validateParams(info.params); !problem.empty())
        throw Error("ContextCreateInfo::params: " + problem);
    for (size_t i = 0; i < info.layouts.size(); ++i)
        passes::checkLayout(info.layouts[i], "ContextCreateInfo::layouts[" + std::to_string(i) + "]");
    maxExtent = info.maxExtent;
    outputFormat = info.outputFormat;
    outputColorSpace = info.outputColorSpace;
    framesInFlight = info.framesInFlight;
    viewsPerFrame = info.viewsPerFrame;
    barrierMode = info.barrierMode;
    debugLabels = info.debugLabels;
    gbufferStorageFormat = info.gbufferStorageFormat;

    // Every per-frame resource (staging buffer, descriptor sets) exists once per (frame in flight, view).
    const uint32_t slots = framesInFlight * viewsPerFrame;
    try {
        // The first frame's textures are generated on a second thread while the pipelines below compile
        // (LLVM, milliseconds each on a CPU driver): a cold start pays the longer of the two, not their sum.
        // Joined before the constructor returns (get() rethrows its error); when this block throws, the
        // future's destructor joins it before destroy() runs.
        std::future<void> generating = std::async(std::launch::async, [this, &info] {
            texels.get(info.params.seed, info.params.alpha, texturesFor(info.params));
        });
        gbufferSampler = core::createSampler(device, core::kPointClampSampler);
        pass = core::createFullscreenPass(device, passes::charcoalPassDesc(slots, info.pushDescriptors));
        if (gbufferStorageFormat != VK_FORMAT_UNDEFINED)
            storagePass = core::createFullscreenPass(
                device, passes::charcoalPassDesc(slots, info.pushDescriptors, /*gbufferStorage=*/true));
        pipelines.outputFormat = outputFormat;
        pipelines.outputEncoding = encoding;
        const GBufferLayout defaultLayout;
        abstraction = passes::createToneAbstraction(device, maxExtent, slots, info.pushDescriptors);
        toneKey = passes::createToneKey(device, slots, info.pushDescriptors);
        drawingBuffer = passes::createDrawingBuffer(device, slots);
        const bool abstracts = passes::abstractsTone(info.params);
        const bool keys = passes::keysFromFrame(info.params);
        for (const GBufferLayout& layout :
             info.layouts.empty() ? std::span(&defaultLayout, 1) : info.layouts) {
            pipelineFor(layout, info.params, gbufferStorageFormat);
            if (abstracts) passes::prepareToneAbstraction(device, abstraction, layout);
            if (keys) passes::prepareToneKey(device, toneKey, layout);
        }
        paper = passes::createPaperBake(device, maxExtent, slots, info.pushDescriptors);
        toneCurve = passes::createToneCurve(device, slots);
        textures = textures::createTextureSet(device, slots);
        generating.get();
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
    staging.destroy(device);
    passes::destroyToneCurve(device, toneCurve);
    passes::destroyToneAbstraction(device, abstraction);
    passes::destroyToneKey(device, toneKey);
    passes::destroyDrawingBuffer(device, drawingBuffer);
    passes::destroyPaperBake(device, paper);
    passes::destroyPipelineVariants(device, pipelines);
    core::destroyFullscreenPass(device, storagePass);
    core::destroyFullscreenPass(device, pass);
    if (gbufferSampler) vk.vkDestroySampler(device.device, gbufferSampler, device.allocator);
    gbufferSampler = VK_NULL_HANDLE;
}

void Context::Impl::checkView(const FrameInfo& frame) const {
    if (frame.view >= viewsPerFrame)
        throw Error("FrameInfo::view is " + std::to_string(frame.view) +
                    " but the Context was created with "
                    "viewsPerFrame " +
                    std::to_string(viewsPerFrame) + ": views are numbered 0 to " +
                    std::to_string(viewsPerFrame - 1) + "; declare more in ContextCreateInfo::viewsPerFrame");
}

void Context::Impl::checkFrame(const FrameInfo& frame) const {
    if (!frame.commandBuffer) throw Error("FrameInfo::commandBuffer is null");
    if (frame.extent.width == 0 || frame.extent.height == 0)
        throw Error("FrameInfo::extent is " + extentText(frame.extent) + ": both sides must be > 0");
    if (frame.extent.width > maxExtent.width || frame.extent.height > maxExtent.height)
        throw Error("FrameInfo::extent " + extentText(frame.extent) + " exceeds the context's maxExtent " +
                    extentText(maxExtent));
    checkView(frame);
    if (lastFrameOfView[frame.view] == uint64_t(frame.frameIndex) + 1)
        throw Error(
            "FrameInfo::frameIndex " + std::to_string(frame.frameIndex) + " with view " +
            std::to_string(frame.view) +
            " was already recorded by this Context (its last record() for that view): its slot's staging "
            "buffer and descriptors belong to that recording until the GPU has run it. A second "
            "pass in the same frame (another eye or view) needs a view of its own: create the "
            "Context with viewsPerFrame = " +
            std::to_string(viewsPerFrame + 1) +
            " and give each record() a different FrameInfo::view; a new frame needs a new "
            "frameIndex (a counter, or the frame's slot f % framesInFlight)");
    passes::checkGBuffer(frame.gbuffer);
    passes::checkRectangles(frame);
    passes::checkPaperWhite(frame, outputFormat, outputColorSpace);
    passes::checkPaperMotion(frame.paperMotion);
    passes::checkOutput(frame.output, outputFormat);
    if (std::string problem = validateParams(frame.params); !problem.empty())
        throw Error("FrameInfo::params: " + problem);
}

// Library mode: from the caller's declared states into the pass's (before) and back out (after). An image
// that appears in several roles is transitioned once.
// Fixed storage: record() allocates nothing per frame.
void Context::Impl::recordBarriers(VkCommandBuffer cmd, const FrameInfo& frame, VkFormat storageFormat,
                                   bool before) const {
    core::ImageBarrierBatch<kMaxGBufferImages + 2> batch; // G-buffer images, depth, output
    auto add = [&](VkImage image, uint32_t layer, const ImageState& theirs, const ImageState& ours,
                   VkImageAspectFlags aspects) {
        batch.add(before ? core::imageBarrier(image, theirs, ours, aspects, 1, layer)
                         : core::imageBarrier(image, ours, theirs, aspects, 1, layer));
    };
    const GBufferInput& g = frame.gbuffer;
    for (uint32_t i = 0; i < g.imageCount; ++i)
        add(g.images[i].image, g.images[i].layer, before ? g.images[i].before : g.images[i].after,
            passes::gbufferReadState(storageFormat), VK_IMAGE_ASPECT_COLOR_BIT);
    if (passes::usesDepth(g))
        add(g.depth.image, g.depth.layer, before ? g.depth.before : g.depth.after, kDepthSampled,
            passes::barrierAspects(g.depth.format));
    const OutputImage& out = frame.output;
    add(out.image, out.layer, before ? out.before : out.after, imageStates::colorAttachmentWritten,
        VK_IMAGE_ASPECT_COLOR_BIT);
    batch.record(device, cmd);
}

// The debug label and the timestamps, when asked for: what a GPU debugger or profiler sees of the pass.
void Context::Impl::beginLabel(VkCommandBuffer cmd, const FrameInfo& frame, const char* what) const {
    if (!debugLabels) return;
    // One name per view, so two eyes are told apart: "charcoal", "charcoal view 1" (and "charcoal setup"
    // for a recordSetup()).
    char name[48];
    if (frame.view > 0)
        std::snprintf(name, sizeof(name), "%s view %u", what, frame.view);
    else
        std::snprintf(name, sizeof(name), "%s", what);
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name;
    label.color[0] = label.color[1] = label.color[2] = 0.25f; // charcoal grey
    label.color[3] = 1.0f;
    device.vk.vkCmdBeginDebugUtilsLabelEXT(cmd, &label);
}

void Context::Impl::endLabel(VkCommandBuffer cmd) const {
    if (debugLabels) device.vk.vkCmdEndDebugUtilsLabelEXT(cmd);
}

// The first of the pass's two timestamps (with the reset, which must be outside any rendering scope), or
// the second.
void Context::Impl::timestamp(VkCommandBuffer cmd, const FrameInfo& frame, bool first) const {
    if (!frame.timestampQueryPool) return;
    if (first) device.vk.vkCmdResetQueryPool(cmd, frame.timestampQueryPool, frame.firstTimestampQuery, 2);
    device.vk.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, frame.timestampQueryPool,
                                   frame.firstTimestampQuery + (first ? 0 : 1));
}

Context::Context(const ContextCreateInfo& info) : impl_(std::make_unique<Impl>(info)) {
}
Context::~Context() = default;
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;

Context::Impl& Context::impl(const char* call) const {
    if (!impl_) throw Error(std::string("Context::") + call + ": this Context was moved from");
    return *impl_;
}

void Context::prepare(const Params& params) {
    prepare(params, {});
}

void Context::prepare(const Params& params, std::span<const GBufferLayout> layouts) {
    Impl& s = impl("prepare");
    if (std::string problem = validateParams(params); !problem.empty()) throw Error("prepare: " + problem);
    for (size_t i = 0; i < layouts.size(); ++i)
        passes::checkLayout(layouts[i], "prepare: layouts[" + std::to_string(i) + "]");
    const textures::TextureNeeds needs = texturesFor(params);
    // The textures, generated and staged in a buffer of their own: the record() that first draws them
    // only copies (textures/staged_texels.h). Staged already, nothing is generated, even where the texel
    // cache has let them go.
    if (!s.staging.has(params.seed, params.alpha, needs))
        s.staging.stage(s.device, params.seed, params.alpha, needs,
                        s.texels.get(params.seed, params.alpha, needs));
    // The pipelines these Params draw with, for every layout the Context draws (declared at creation,
    // seen since, or given here): a look or layout change then compiles nothing on the render thread.
    const bool abstracts = passes::abstractsTone(params);
    const bool keys = passes::keysFromFrame(params);
    for (const GBufferLayout& layout : layoutsToPrepare(s.pipelines, layouts)) {
        s.pipelineFor(layout, params, s.gbufferStorageFormat);
        if (abstracts) passes::prepareToneAbstraction(s.device, s.abstraction, layout);
        if (keys) passes::prepareToneKey(s.device, s.toneKey, layout);
    }
    // And the moving page's bake (any Params: dynamic paper is the frame's, not theirs), so a page that
    // starts to turn or zoom compiles nothing in record() either.
    passes::prepareMovingPage(s.device, s.paper);
}

bool Context::isPrepared(const Params& params, std::span<const GBufferLayout> layouts) const {
    const Impl& s = impl("isPrepared");
    if (std::string problem = validateParams(params); !problem.empty()) throw Error("isPrepared: " + problem);
    if (!s.staging.has(params.seed, params.alpha, texturesFor(params))) return false;
    const bool abstracts = passes::abstractsTone(params);
    const bool keys = passes::keysFromFrame(params);
    for (const GBufferLayout& layout : layoutsToPrepare(s.pipelines, layouts)) {
        if (!passes::hasPipeline(s.pipelines, passKey(layout, params, s.gbufferStorageFormat))) return false;
        if (abstracts && !passes::isToneAbstractionPrepared(s.abstraction, layout)) return false;
        if (keys && !passes::isToneKeyPrepared(s.toneKey, layout)) return false;
    }
    return passes::isMovingPagePrepared(s.paper);
}

void Context::discardRecorded() {
    Impl& s = impl("discardRecorded");
    textures::forgetContents(s.textures);
    s.paper.baked.reset();
    s.toneCurve.baked.reset();
    for (core::BakedImage* bake :
         {&s.paper.bake, &s.toneCurve.bake, &s.abstraction.rows, &s.abstraction.columns, &s.toneKey.bake})
        bake->written = false;
    s.lastFrameOfView = {};
    s.pendingDraws = {};
}

void Context::setMaxExtent(VkExtent2D extent) {
    Impl& s = impl("setMaxExtent");
    checkMaxExtent("setMaxExtent: the extent", extent, s.device.limits.maxImageDimension2D);
    // The images sized by maxExtent, made again; their pipelines stay. Nothing else depends on it.
    core::resizeBakedImage(s.device, s.paper.bake, extent);
    s.paper.baked.reset();
    const VkExtent2D reduced = passes::abstractionExtent(extent);
    core::resizeBakedImage(s.device, s.abstraction.rows, reduced);
    core::resizeBakedImage(s.device, s.abstraction.columns, reduced);
    s.maxExtent = extent;
    s.pendingDraws = {}; // a recordSetup() before the resize drew into the old images
}

MemoryReport Context::memoryReport() const {
    const core::MemoryLedger::Totals totals = impl("memoryReport").ledger.totals();
    return {totals.deviceLocalBytes, totals.hostVisibleBytes, totals.allocations};
}

PassRequirements Context::requirements() {
    return {imageStates::fragmentShaderSampled, kDepthSampled, imageStates::colorAttachmentWritten};
}

PassRequirements Context::requirements(const GBufferInput& gbuffer) const {
    const Impl& s = impl("requirements");
    return {passes::gbufferReadState(s.storageFormatOf(gbuffer)), kDepthSampled,
            imageStates::colorAttachmentWritten};
}

std::span<const VkFormat> Context::supportedOutputFormats() {
    return passes::outputFormats();
}

Context::Impl::Draw Context::Impl::recordSetup(const FrameInfo& frame, const char* what) {
    VkCommandBuffer cmd = frame.commandBuffer;
    const uint32_t slot = slotOf(frame);

    // Everything that can fail before the first command, so a throw leaves the command buffer as it was
    // given and the Context's account of its images untouched: the textures for (seed, alpha) generated
    // (a cache hit when prepared), and every pipeline this frame draws with compiled when it is new.
    const textures::TextureNeeds needs = texturesFor(frame.params);
    texels.get(frame.params.seed, frame.params.alpha, needs);
    const bool abstracts = passes::abstractsTone(frame.params);
    Draw draw;
    draw.storageFormat = storageFormatOf(frame.gbuffer);
    draw.pipeline = pipelineFor(frame.gbuffer, frame.params, draw.storageFormat);
    if (abstracts) passes::prepareToneAbstraction(device, abstraction, frame.gbuffer);
    const bool keys = passes::keysFromFrame(frame.params);
    if (keys) passes::prepareToneKey(device, toneKey, frame.gbuffer);
    const passes::PaperBakeKey paperKey = passes::paperBakeKey(frame.params, frame.extent, frame.paperMotion);
    passes::preparePaperBake(device, paper, paperKey);
    draw.pc = passes::packPushConstants(frame);

    beginLabel(cmd, frame, what);
    timestamp(cmd, frame, true);
    // The pass's own images: its textures, the paper for the extent and paper parameters, the tone curve.
    // Each records only when stale.
    textures::updateTextures(device, textures, cmd, slot, texels, staging, frame.params.seed,
                             frame.params.alpha, needs);
    passes::updatePaperBake(device, paper, cmd, slot, paperKey, textures);
    passes::updateToneCurve(device, toneCurve, cmd, slot, frame.params);
    draw.drawing =
        passes::writeDrawingUniforms(device, drawingBuffer, slot, passes::packDrawingUniforms(frame));
    if (barrierMode == BarrierMode::Library) recordBarriers(cmd, frame, draw.storageFormat, true);

    // The G-buffer is read by the key, the abstraction's rows pass and the charcoal pass, in that order.
    const VkImageView key = keys ? toneKey.bake.views[0] : VK_NULL_HANDLE;
    const ImageState& gbufferState = passes::gbufferReadState(draw.storageFormat);
    if (keys) {
        const passes::CharcoalDescriptors gbuffer =
            passes::charcoalDescriptors(frame.gbuffer, gbufferState, gbufferSampler, textures, paper,
                                        toneCurve, VK_NULL_HANDLE, VK_NULL_HANDLE);
        passes::recordToneKey(device, toneKey, cmd, slot, frame.gbuffer, gbuffer, draw.drawing, draw.pc);
    }
    if (abstracts) {
        const passes::CharcoalDescriptors gbuffer = passes::charcoalDescriptors(
            frame.gbuffer, gbufferState, gbufferSampler, textures, paper, toneCurve, VK_NULL_HANDLE, key);
        passes::recordToneAbstraction(device, abstraction, cmd, slot, frame.gbuffer, frame.extent, gbuffer,
                                      draw.drawing, draw.pc);
    }
    draw.images =
        passes::charcoalDescriptors(frame.gbuffer, gbufferState, gbufferSampler, textures, paper, toneCurve,
                                    abstracts ? abstraction.columns.views[0] : VK_NULL_HANDLE, key);
    draw.commandBuffer = cmd;
    draw.frameIndex = frame.frameIndex;
    draw.slot = slot;
    draw.extent = frame.extent;
    draw.outputOffset = frame.outputOffset;
    draw.output = frame.output.view;
    return draw;
}

void Context::Impl::recordDraw(const FrameInfo& frame, const Draw& draw, bool inCallersScope) {
    VkCommandBuffer cmd = draw.commandBuffer;
    core::FullscreenDraw fullscreen{draw.pipeline, {&draw.output, 1}, draw.extent,       draw.images,
                                    &draw.pc,      draw.slot,         draw.outputOffset, {&draw.drawing, 1}};
    fullscreen.inCallersScope = inCallersScope;
    core::recordFullscreenDraw(device, cmd, passFor(draw.storageFormat), fullscreen);
    if (barrierMode == BarrierMode::Library) recordBarriers(cmd, frame, draw.storageFormat, false);
    timestamp(cmd, frame, false);
    endLabel(cmd);
    pendingDraws[frame.view].reset();
    lastFrameOfView[frame.view] =
        uint64_t(frame.frameIndex) + 1; // only now: a refused record() claims nothing
}

void Context::record(const FrameInfo& frame) {
    Impl& s = impl("record");
    s.checkFrame(frame);
    s.recordDraw(frame, s.recordSetup(frame, "charcoal"), false);
}

void Context::recordSetup(const FrameInfo& frame) {
    Impl& s = impl("recordSetup");
    if (s.barrierMode != BarrierMode::Caller)
        throw Error(
            "recordSetup: drawing inside the caller's rendering scope needs "
            "ContextCreateInfo::barrierMode = BarrierMode::Caller (the scope, and the output's state in "
            "it, are the caller's); this Context was created with BarrierMode::Library");
    s.checkFrame(frame);
    Impl::Draw draw = s.recordSetup(frame, "charcoal setup");
    s.endLabel(frame.commandBuffer);
    s.pendingDraws[frame.view] = draw;
}

void Context::recordDraw(const FrameInfo& frame) {
    Impl& s = impl("recordDraw");
    s.checkView(frame);
    const std::optional<Impl::Draw>& pending = s.pendingDraws[frame.view];
    if (!pending || pending->frameIndex != frame.frameIndex || pending->commandBuffer != frame.commandBuffer)
        throw Error(
            "recordDraw: no recordSetup() of frameIndex " + std::to_string(frame.frameIndex) + " for view " +
            std::to_string(frame.view) +
            " into this command buffer before it: record the setup outside the rendering scope first");
    if (pending->extent.width != frame.extent.width || pending->extent.height != frame.extent.height ||
        pending->outputOffset.x != frame.outputOffset.x || pending->outputOffset.y != frame.outputOffset.y)
        throw Error("recordDraw: FrameInfo::extent " + extentText(frame.extent) +
                    " or outputOffset differs from its recordSetup()'s (" + extentText(pending->extent) +
                    "): give both the same FrameInfo");
    const Impl::Draw draw = *pending;
    s.beginLabel(frame.commandBuffer, frame, "charcoal");
    s.recordDraw(frame, draw, true);
}

} // namespace charcoal
