// The pass inside an engine's frame loop: two frames in flight, changing extents, both barrier modes,
// several contexts, refusals, and create/record/destroy cycles that must not leak. All under
// synchronization validation, all through the public API.
#include "engine_frame.h"
#include "gpu_test.h"
#include "passes/input_formats.h"
#include "reference_charcoal.h"

#include "core/barriers.h"
#include "core/transfer.h"
#include "core/vk_check.h"
#include "core/vk_functions.h"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kMaxExtent{64, 48};
constexpr uint32_t kFramesInFlight = 2;

// How the engine records the pass: record(), or recordSetup() and recordDraw() inside a rendering scope of
// its own on the output, where it then draws its "UI" (a clear of kUiRect).
enum class Recording { Record, InTheEnginesScope };
constexpr VkRect2D kUiRect{{0, 0}, {6, 4}};

// A small engine: a G-buffer it rewrites every frame (a copy, standing in for its G-buffer pass), one
// output per frame in flight, its own command buffers and fences.
class Engine {
public:
    Engine(offline::HeadlessDevice& device, BarrierMode mode, Recording recording = Recording::Record)
        : device_(device), mode_(mode), recording_(recording) {
        const core::Device& d = device.device;
        Params params;
        render::HostGBuffer g = syntheticGBuffer(kMaxExtent.width, params, true, 3);
        // The synthetic G-buffer is square; the engine's images are kMaxExtent, filled row by row from it.
        for (int i = 0; i < 2; ++i) {
            gbuffer_[i] = createEngineImage(device, VK_FORMAT_R32G32B32A32_SFLOAT, kMaxExtent, kInputUsage);
            const std::vector<float>& source = i == 0 ? g.normalCoverage : g.intensityUv;
            size_t bytes = size_t(kMaxExtent.width) * kMaxExtent.height * 16;
            staging_[i] =
                core::createBuffer(d, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryUse::Upload);
            std::memcpy(staging_[i].mapped, source.data(), bytes);
        }
        for (uint32_t s = 0; s < kFramesInFlight; ++s)
            outputs_[s] = createEngineImage(device, VK_FORMAT_R8G8B8A8_UNORM, kMaxExtent, kOutputUsage);
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT; // each slot's buffer is re-recorded
        poolInfo.queueFamilyIndex = d.queueFamily;
        CHARCOAL_VK_CHECK(d.vk.vkCreateCommandPool(d.device, &poolInfo, nullptr, &pool_));
        VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        allocInfo.commandPool = pool_;
        allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        allocInfo.commandBufferCount = kFramesInFlight;
        CHARCOAL_VK_CHECK(d.vk.vkAllocateCommandBuffers(d.device, &allocInfo, commands_));
        for (VkFence& fence : fences_) {
            VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
            CHARCOAL_VK_CHECK(d.vk.vkCreateFence(d.device, &info, nullptr, &fence));
        }
        ContextCreateInfo info = contextInfoFor(device, kMaxExtent, VK_FORMAT_R8G8B8A8_UNORM);
        info.framesInFlight = kFramesInFlight;
        info.barrierMode = mode;
        context_ = std::make_unique<Context>(info);
    }

    ~Engine() {
        const core::Device& d = device_.device;
        d.vk.vkDeviceWaitIdle(d.device);
        context_.reset();
        for (VkFence fence : fences_)
            d.vk.vkDestroyFence(d.device, fence, nullptr);
        d.vk.vkDestroyCommandPool(d.device, pool_, nullptr); // frees the command buffers
        for (int i = 0; i < 2; ++i)
            destroyEngineImage(device_, gbuffer_[i]), core::destroyBuffer(d, staging_[i]);
        for (EngineImage& output : outputs_)
            destroyEngineImage(device_, output);
    }

    // Records and submits one frame; waits only for the frame that used the same slot before.
    void frame(uint32_t index, VkExtent2D extent, const Params& params) {
        const core::Device& d = device_.device;
        uint32_t slot = index % kFramesInFlight;
        CHARCOAL_VK_CHECK(d.vk.vkWaitForFences(d.device, 1, &fences_[slot], VK_TRUE, UINT64_MAX));
        CHARCOAL_VK_CHECK(d.vk.vkResetFences(d.device, 1, &fences_[slot]));
        VkCommandBuffer cmd = commands_[slot];
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        CHARCOAL_VK_CHECK(d.vk.vkBeginCommandBuffer(cmd, &begin));

        // The engine's "G-buffer pass": rewrite both images. Last frame left them where `after` said.
        ImageState previous = index == 0 ? imageStates::discard : kGBufferAfter;
        VkImageMemoryBarrier2 toCopy[2];
        for (int i = 0; i < 2; ++i)
            toCopy[i] = core::imageBarrier(gbuffer_[i].image.image, previous, imageStates::copyDestination);
        core::pipelineBarrier(d, cmd, toCopy);
        for (int i = 0; i < 2; ++i)
            core::copyBufferToImage(d, cmd, staging_[i].buffer, 0, gbuffer_[i].image.image, kMaxExtent);

        FrameInfo info;
        info.commandBuffer = cmd;
        info.gbuffer.imageCount = 2;
        for (int i = 0; i < 2; ++i) {
            info.gbuffer.images[i] = asInput(gbuffer_[i], imageStates::copyDestination);
            info.gbuffer.images[i].after = kGBufferAfter;
        }
        const EngineImage& output = outputs_[slot];
        info.output = asReadbackOutput(output);
        info.extent = extent;
        info.frameIndex = index;
        info.params = params;

        PassRequirements needs = Context::requirements();
        if (mode_ == BarrierMode::Caller) { // the render graph's job
            VkImageMemoryBarrier2 in[3] = {
                core::imageBarrier(gbuffer_[0].image.image, imageStates::copyDestination, needs.gbuffer),
                core::imageBarrier(gbuffer_[1].image.image, imageStates::copyDestination, needs.gbuffer),
                core::imageBarrier(output.image.image, imageStates::discard, needs.output)};
            core::pipelineBarrier(d, cmd, in);
        }
        if (recording_ == Recording::Record) {
            context_->record(info);
        } else {
            // Outside any scope: what the pass records before its draw. Then the engine's scope on the
            // output, the pass's draw in it, and the engine's own drawing after it in the same scope.
            context_->recordSetup(info);
            VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            color.imageView = output.image.view;
            color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
            color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
            rendering.renderArea = {{0, 0}, extent};
            rendering.layerCount = 1;
            rendering.colorAttachmentCount = 1;
            rendering.pColorAttachments = &color;
            d.vk.vkCmdBeginRendering(cmd, &rendering);
            context_->recordDraw(info);
            auto clearAttachments = reinterpret_cast<PFN_vkCmdClearAttachments>(
                d.vki.vkGetDeviceProcAddr(d.device, "vkCmdClearAttachments"));
            VkClearAttachment ui{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
            ui.clearValue.color = {{1.0f, 0.0f, 0.0f, 1.0f}};
            VkClearRect rect{kUiRect, 0, 1};
            clearAttachments(cmd, 1, &ui, 1, &rect);
            d.vk.vkCmdEndRendering(cmd);
        }
        if (mode_ == BarrierMode::Caller) {
            VkImageMemoryBarrier2 out[3] = {
                core::imageBarrier(gbuffer_[0].image.image, needs.gbuffer, kGBufferAfter),
                core::imageBarrier(gbuffer_[1].image.image, needs.gbuffer, kGBufferAfter),
                core::imageBarrier(output.image.image, needs.output, imageStates::copySource)};
            core::pipelineBarrier(d, cmd, out);
        }
        CHARCOAL_VK_CHECK(d.vk.vkEndCommandBuffer(cmd));
        VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmdInfo.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmdInfo;
        CHARCOAL_VK_CHECK(d.vk.vkQueueSubmit2(device_.queue, 1, &submit, fences_[slot]));
        lastSlot_ = slot;
    }

    // Waits for everything, then proves each image is in the layout it was declared to be left in: the
    // validation layers check a barrier's old layout against the image's real one at submit.
    std::vector<uint8_t> finish() {
        const core::Device& d = device_.device;
        d.vk.vkDeviceWaitIdle(d.device);
        offline::submitAndWait(device_, [&](VkCommandBuffer cmd) {
            VkImageMemoryBarrier2 check[2 + kFramesInFlight];
            for (int i = 0; i < 2; ++i)
                check[i] =
                    core::imageBarrier(gbuffer_[i].image.image, kGBufferAfter, imageStates::copyDestination);
            for (uint32_t s = 0; s < kFramesInFlight; ++s)
                check[2 + s] = core::imageBarrier(outputs_[s].image.image, imageStates::copySource,
                                                  imageStates::copySource);
            core::pipelineBarrier(d, cmd, check);
        });
        return readTexels(device_, outputs_[lastSlot_], 4);
    }

private:
    // Where the engine wants its G-buffer after the pass: a layout other than the pass's own, to see it kept.
    static constexpr ImageState kGBufferAfter{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                              VK_IMAGE_LAYOUT_GENERAL};
    offline::HeadlessDevice& device_;
    BarrierMode mode_;
    Recording recording_;
    std::unique_ptr<Context> context_;
    EngineImage gbuffer_[2];
    core::Buffer staging_[2];
    EngineImage outputs_[kFramesInFlight];
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer commands_[kFramesInFlight]{};
    VkFence fences_[kFramesInFlight]{};
    uint32_t lastSlot_ = 0;
};

VkExtent2D extentOfFrame(uint32_t i) {
    return {8 + (i * 7) % (kMaxExtent.width - 7), 8 + (i * 5) % (kMaxExtent.height - 7)};
}

class EngineFrames : public GpuTest {};

TEST_F(EngineFrames, HundredFramesInBothBarrierModesWithChangingExtents) {
    std::vector<uint8_t> last[2];
    for (BarrierMode mode : {BarrierMode::Library, BarrierMode::Caller}) {
        SCOPED_TRACE(mode == BarrierMode::Library ? "library barriers" : "caller barriers");
        Engine engine(device(), mode);
        for (uint32_t i = 0; i < 100; ++i) {
            Params params;
            params.alpha = 1.5f + 0.01f * float(i % 10); // texture uploads mid-run, with frames in flight
            engine.frame(i, i == 99 ? kMaxExtent : extentOfFrame(i), params);
        }
        last[mode == BarrierMode::Caller] = engine.finish();
    }
    EXPECT_EQ(last[0], last[1]) << "caller mode must draw exactly what library mode draws";
}

// The pass drawn inside the engine's own rendering scope (recordSetup() outside it, recordDraw() in it,
// the engine's UI after it in the same scope) draws what record() draws, frame after frame with the
// extents changing, under synchronization validation; the UI's pixels are the UI's.
TEST_F(EngineFrames, DrawnInTheEnginesRenderingScopeItDrawsWhatRecordDraws) {
    std::vector<uint8_t> last[2];
    for (Recording recording : {Recording::Record, Recording::InTheEnginesScope}) {
        Engine engine(device(), BarrierMode::Caller, recording);
        for (uint32_t i = 0; i < 12; ++i) {
            Params params;
            params.seed = 1 + i / 4; // texture uploads in the setup, with frames in flight
            engine.frame(i, i == 11 ? kMaxExtent : extentOfFrame(i), params);
        }
        last[recording == Recording::InTheEnginesScope] = engine.finish();
    }
    ASSERT_EQ(last[0].size(), last[1].size());
    size_t differing = 0, ui = 0;
    for (uint32_t y = 0; y < kMaxExtent.height; ++y)
        for (uint32_t x = 0; x < kMaxExtent.width; ++x) {
            const size_t i = (size_t(y) * kMaxExtent.width + x) * 4;
            const bool inUi = x < kUiRect.extent.width && y < kUiRect.extent.height;
            if (inUi)
                ui += last[1][i] == 255 && last[1][i + 1] == 0 && last[1][i + 2] == 0;
            else
                differing += std::memcmp(&last[0][i], &last[1][i], 4) != 0;
        }
    EXPECT_EQ(differing, 0u) << "drawn in the engine's scope, the pass must draw what record() draws";
    EXPECT_EQ(ui, size_t(kUiRect.extent.width) * kUiRect.extent.height) << "the engine's UI after the pass";
}

// recordSetup() and recordDraw() refuse by name what cannot work: a Context that owns the barriers, and a
// draw with no setup before it (or another frame's).
TEST_F(EngineFrames, DrawingInTheCallersScopeRefusesWhatCannotWork) {
    ContextCreateInfo info = contextInfoFor(device(), kMaxExtent, VK_FORMAT_R8G8B8A8_UNORM);
    Context library(info);
    FrameInfo frame;
    EXPECT_NE(errorMessage([&] { library.recordSetup(frame); })
                  .find("needs ContextCreateInfo::barrierMode = "
                        "BarrierMode::Caller"),
              std::string::npos);
    info.barrierMode = BarrierMode::Caller;
    Context caller(info);
    frame.frameIndex = 3;
    EXPECT_NE(errorMessage([&] {
                  caller.recordDraw(frame);
              }).find("recordDraw: no recordSetup() of frameIndex 3 for view 0"),
              std::string::npos);
    frame.view = 5;
    EXPECT_NE(errorMessage([&] { caller.recordDraw(frame); }).find("FrameInfo::view is 5"),
              std::string::npos);
}

TEST_F(EngineFrames, ContextsOnTwoDevicesInterleavedDrawWhatEachDrawsAlone) {
    offline::HeadlessDeviceOptions options;
    options.validation = true;
    offline::HeadlessDevice second = offline::createHeadlessDevice(options);
    Params a, b;
    b.seed = 9, b.ratio = 0.3f, b.alpha = 3.0f;
    std::vector<uint8_t> alone[2], interleaved[2];
    {
        Engine one(device(), BarrierMode::Library);
        one.frame(0, kMaxExtent, a);
        alone[0] = one.finish();
        Engine two(second, BarrierMode::Library);
        two.frame(0, kMaxExtent, b);
        alone[1] = two.finish();
    }
    {
        Engine one(device(), BarrierMode::Library), two(second, BarrierMode::Library);
        for (uint32_t i = 0; i < 6; ++i) {
            one.frame(i, i == 5 ? kMaxExtent : extentOfFrame(i), i % 2 ? a : b);
            two.frame(i, i == 5 ? kMaxExtent : extentOfFrame(i + 3), i % 2 ? b : a);
        }
        interleaved[0] = one.finish();
        interleaved[1] = two.finish();
    }
    EXPECT_EQ(interleaved[0], alone[0]);
    EXPECT_EQ(interleaved[1], alone[1]);
    EXPECT_NE(alone[0], alone[1]);
    offline::destroyHeadlessDevice(second);
    for (const std::string& message : second.validationLog->messages())
        ADD_FAILURE() << message;
}

// Records a frame that is wrong in one way and returns the error's message ("" when nothing was thrown).
std::string refusal(offline::HeadlessDevice& device, const std::function<void(FrameInfo&)>& spoil) {
    EngineImage normal = createEngineImage(device, VK_FORMAT_R16G16B16A16_SFLOAT, kMaxExtent, kInputUsage);
    EngineImage output = createEngineImage(device, VK_FORMAT_R8G8B8A8_UNORM, kMaxExtent, kOutputUsage);
    Context context(contextInfoFor(device, kMaxExtent, VK_FORMAT_R8G8B8A8_UNORM));
    std::string message;
    offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
        FrameInfo frame = singleImageFrame(cmd, normal, imageStates::discard, output, kMaxExtent);
        spoil(frame);
        message = errorMessage([&] { context.record(frame); });
    });
    destroyEngineImage(device, normal);
    destroyEngineImage(device, output);
    return message;
}

TEST_F(EngineFrames, RefusalsNameTheImageAndWhatIsMissing) {
    EXPECT_EQ(refusal(device(), [](FrameInfo&) {}), "") << "the unspoilt frame must be accepted";
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.output.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT; })
                  .find("output lacks VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT"),
              std::string::npos);
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.gbuffer.images[1].format = VK_FORMAT_R8G8B8A8_SRGB; })
                  .find("gbuffer.images[1] has format VK_FORMAT_R8G8B8A8_SRGB, which is not a G-buffer "
                        "colour format"),
              std::string::npos);
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.gbuffer.images[0].format = VK_FORMAT_R32G32B32_SFLOAT; })
                  .find("gbuffer.images[0] has format VK_FORMAT_R32G32B32_SFLOAT"),
              std::string::npos);
    EXPECT_NE(refusal(device(),
                      [](FrameInfo& f) {
                          f.extent = {65, 48};
                      })
                  .find("FrameInfo::extent 65x48 exceeds the context's maxExtent 64x48"),
              std::string::npos);
    EXPECT_NE(
        refusal(device(), [](FrameInfo& f) { f.gbuffer.images[0].usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT; })
            .find("gbuffer.images[0] (VK_FORMAT_R16G16B16A16_SFLOAT) lacks VK_IMAGE_USAGE_SAMPLED_BIT"),
        std::string::npos);
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.gbuffer.normalEncoding = NormalEncoding::UnormXyz; })
                  .find("gbuffer.normal is declared unorm"),
              std::string::npos);
    EXPECT_NE(refusal(device(),
                      [](FrameInfo& f) {
                          f.gbuffer.uv = {1, 3};
                      })
                  .find("gbuffer.uv needs 2 channel(s) from channel 3"),
              std::string::npos);
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.output.after = imageStates::fragmentShaderSampled; })
                  .find("output.after has layout VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, which needs "
                        "VK_IMAGE_USAGE_SAMPLED_BIT"),
              std::string::npos);
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.params.ratio = 2; }).find("ratio = 2 is out of range"),
              std::string::npos);
    const std::pair<std::function<void(FrameInfo&)>, const char*> more[] = {
        {[](FrameInfo& f) { f.commandBuffer = VK_NULL_HANDLE; }, "FrameInfo::commandBuffer is null"},
        {[](FrameInfo& f) {
             f.extent = {0, 48};
         },
         "FrameInfo::extent is 0x48: both sides must be > 0"},
        {[](FrameInfo& f) { f.gbuffer.imageCount = 0; }, "gbuffer.imageCount is 0"},
        {[](FrameInfo& f) { f.gbuffer.images[1].view = VK_NULL_HANDLE; },
         "gbuffer.images[1] needs both an image and a view"},
        {[](FrameInfo& f) {
             f.gbuffer.uv = {2, 0};
         },
         "gbuffer.uv refers to image 2"},
        {[](FrameInfo& f) { f.output.view = VK_NULL_HANDLE; }, "output needs both an image and a view"},
        {[](FrameInfo& f) { f.gbuffer.images[0].before = imageStates::depthAttachmentWritten; },
         "gbuffer.images[0].before has layout"},
        // A channel number so large that channel + count wraps around.
        {[](FrameInfo& f) {
             f.gbuffer.intensity = {0, 0xFFFFFFFFu};
         },
         "gbuffer.intensity needs 1 channel(s) from channel 4294967295"},
        {[](FrameInfo& f) { f.gbuffer.normalEncoding = NormalEncoding(7); }, "gbuffer.normalEncoding is 7"},
        {[](FrameInfo& f) { f.gbuffer.normalSpace = NormalSpace(7); }, "gbuffer.normalSpace is 7"},
        {[](FrameInfo& f) { f.gbuffer.coverageSource = CoverageSource(5); }, "gbuffer.coverageSource is 5"},
        {[](FrameInfo& f) { f.gbuffer.anchor = GrainAnchor(5); }, "gbuffer.anchor is 5"},
        {[](FrameInfo& f) {
             f.gbuffer.normalSpace = NormalSpace::View;
             std::memset(f.gbuffer.worldToView, 0, sizeof(f.gbuffer.worldToView));
         },
         "gbuffer.worldToView's rotation part has determinant 0"},
        {[](FrameInfo& f) {
             f.gbuffer.normalSpace = NormalSpace::View;
             f.gbuffer.worldToView[5] = std::numeric_limits<float>::quiet_NaN();
         },
         "gbuffer.worldToView[5] is nan"},
        // A light grazing the page by less than 1e-3 of its length would make bare paper's factor infinite.
        {[](FrameInfo& f) {
             f.params.paperLight = {1000.0f, 0.0f, 1e-45f};
         },
         "paper-light = 1000,0,"},
    };
    for (const auto& [spoil, message] : more) {
        std::string got = refusal(device(), spoil);
        EXPECT_NE(got.find(message), std::string::npos)
            << "expected \"" << message << "\", got \"" << got << "\"";
    }
    // The swapchain mix-up: a UNORM view given to a Context made for another format.
    EXPECT_NE(refusal(device(), [](FrameInfo& f) { f.output.format = VK_FORMAT_B8G8R8A8_UNORM; })
                  .find("output has format VK_FORMAT_B8G8R8A8_UNORM, but the Context was created with "
                        "outputFormat VK_FORMAT_R8G8B8A8_UNORM"),
              std::string::npos);
    EXPECT_NE(refusal(device(),
                      [](FrameInfo& f) {
                          f.gbuffer.coverageSource = CoverageSource::Depth;
                          f.gbuffer.depth = {};
                      })
                  .find("gbuffer.depth needs both an image and a view"),
              std::string::npos);
    ContextCreateInfo bad = contextInfoFor(device(), kMaxExtent, VK_FORMAT_R8G8B8_UNORM);
    try {
        Context context(bad);
        ADD_FAILURE() << "an RGB8 output was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("outputFormat VK_FORMAT_R8G8B8_UNORM is not an output format"),
                  std::string::npos)
            << e.what();
    }
}

// What the Context constructor refuses, each with the field and the value in the message.
std::string createRefusal(offline::HeadlessDevice& device,
                          const std::function<void(ContextCreateInfo&)>& spoil) {
    ContextCreateInfo info = contextInfoFor(device, {64, 48}, VK_FORMAT_R8G8B8A8_UNORM);
    spoil(info);
    return errorMessage([&] { Context context(info); });
}

TEST_F(EngineFrames, CreateRefusalsNameTheFieldAndValue) {
    EXPECT_EQ(createRefusal(device(), [](ContextCreateInfo&) {}), "") << "the unspoilt description";
    const std::pair<std::function<void(ContextCreateInfo&)>, const char*> cases[] = {
        {[](ContextCreateInfo& i) {
             i.maxExtent = {0, 48};
         },
         "ContextCreateInfo::maxExtent is 0x48"},
        {[](ContextCreateInfo& i) {
             i.maxExtent = {1u << 20, 48};
         },
         "ContextCreateInfo::maxExtent 1048576x48 exceeds the device's limit of"},
        {[](ContextCreateInfo& i) { i.framesInFlight = 9; },
         "ContextCreateInfo::framesInFlight is 9: expected 1 to 8"},
        {[](ContextCreateInfo& i) { i.framesInFlight = 0; }, "ContextCreateInfo::framesInFlight is 0"},
        {[](ContextCreateInfo& i) { i.device = VK_NULL_HANDLE; },
         "a Vulkan instance, physical device and device are all required"},
        {[](ContextCreateInfo& i) { i.getInstanceProcAddr = nullptr; }, "vkGetInstanceProcAddr is null"},
    };
    for (const auto& [spoil, message] : cases) {
        std::string got = createRefusal(device(), spoil);
        EXPECT_NE(got.find(message), std::string::npos)
            << "expected \"" << message << "\", got \"" << got << "\"";
    }
}

// Counts the host allocations the driver and layers make through our callbacks.
struct AllocationCounter {
    std::atomic<long> live{0};
    static void* VKAPI_CALL allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
        void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
        if (p) static_cast<AllocationCounter*>(user)->live++;
        return p;
    }
    static void* VKAPI_CALL reallocate(void* user, void* original, size_t size, size_t alignment,
                                       VkSystemAllocationScope scope) {
        if (!original) return allocate(user, size, alignment, scope);
        if (size == 0) return free(user, original), nullptr;
        void* p = allocate(user, size, alignment, scope);
        if (p) std::memcpy(p, original, size), free(user, original); // copies at most `size` of the old block
        return p;
    }
    static void VKAPI_CALL free(void* user, void* memory) {
        if (!memory) return;
        static_cast<AllocationCounter*>(user)->live--;
        std::free(memory);
    }
    VkAllocationCallbacks callbacks() { return {this, allocate, reallocate, free, nullptr, nullptr}; }
};

long residentKilobytes() {
    std::ifstream status("/proc/self/statm");
    long pages = 0, resident = 0;
    status >> pages >> resident;
    return resident * 4;
}

TEST_F(EngineFrames, HundredsOfCreateRecordDestroyCyclesLeakNothing) {
    AllocationCounter counter;
    VkAllocationCallbacks callbacks = counter.callbacks();
    EngineImage normal = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, {16, 16}, kInputUsage);
    EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, {16, 16}, kOutputUsage);
    uploadTexels(device(), normal, std::vector<uint8_t>(16 * 16 * 8, 0));
    // Resident memory is measured from cycle kWarmUpCycles on: the first cycles grow malloc's per-thread
    // arenas (one per llvmpipe worker) to their working size, which is not a leak and varies with machine
    // load. Each cycle compiles the context's pipelines, about 0.15 s on lavapipe, so 300 cycles is what the
    // suite's time allows: a leak of 20 KiB a cycle adds 4 MiB over the 200 measured (this machine grows by
    // about 1 MiB over them). The Vulkan host allocations are counted exactly in every cycle, and smaller
    // leaks of the library's own memory are LeakSanitizer's (scripts/sanitize.sh).
    constexpr int kCycles = 300, kWarmUpCycles = 100;
    long residentAfterWarmUp = 0;
    for (int cycle = 0; cycle < kCycles; ++cycle) {
        ContextCreateInfo info = contextInfoFor(device(), {16, 16}, VK_FORMAT_R8G8B8A8_UNORM);
        info.allocator = &callbacks;
        {
            Context context(info);
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                const ImageState before =
                    cycle == 0 ? imageStates::copyDestination : imageStates::fragmentShaderSampled;
                context.record(singleImageFrame(cmd, normal, before, output, {16, 16}));
            });
        }
        ASSERT_EQ(counter.live.load(), 0)
            << "Vulkan host allocations outstanding after destroy, cycle " << cycle;
        if (cycle == kWarmUpCycles - 1) residentAfterWarmUp = residentKilobytes();
    }
    const long grown = residentKilobytes() - residentAfterWarmUp;
    std::printf("resident memory after %d cycles: %+ld KiB\n", kCycles - kWarmUpCycles, grown);
    EXPECT_LT(grown, 4 * 1024) << "resident memory grew by over 4 MiB in " << kCycles - kWarmUpCycles
                               << " cycles";
    destroyEngineImage(device(), normal);
    destroyEngineImage(device(), output);
}

} // namespace
} // namespace charcoal::testing
