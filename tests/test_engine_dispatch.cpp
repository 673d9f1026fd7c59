// The pass through an engine's own dispatch (ContextCreateInfo::getDeviceProcAddr): it needs no queue,
// fence or command-pool entry point; a driver failure inside record() leaves the command buffer as it was
// given; a look change prepare()d on a loading thread compiles nothing in record(); a moved-from Context
// says so. All under synchronization validation, through the public API.
#include "engine_frame.h"
#include "gpu_test.h"

#include "core/vk_functions.h"
#include "textures/staged_texels.h"

#include <cstdio>
#include <functional>
#include <initializer_list>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kMaxExtent{64, 48};

class EngineDispatch : public GpuTest {};

// An engine's dispatch that resolves only what a borrowed device must provide: no queue, fence, semaphore or
// command-pool entry point reaches the pass, and it still creates, records and draws.
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr; // set by the test before use

PFN_vkVoidFunction VKAPI_CALL withoutOwnerFunctions(VkDevice device, const char* name) {
#define CHARCOAL_HIDE(entry)                                                                                 \
    if (std::string_view(name) == #entry) return nullptr;
    CHARCOAL_OWNER_DEVICE_FUNCTIONS(CHARCOAL_HIDE)
#undef CHARCOAL_HIDE
    return realGetDeviceProcAddr(device, name);
}

TEST_F(EngineDispatch, ThePassNeedsNoQueueFenceOrCommandPoolEntryPoint) {
    realGetDeviceProcAddr = device().device.vki.vkGetDeviceProcAddr;
    ContextCreateInfo info = contextInfoFor(device(), {64, 48}, VK_FORMAT_R8G8B8A8_UNORM);
    info.getDeviceProcAddr = withoutOwnerFunctions;
    EngineImage normal = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, {64, 48}, kInputUsage);
    EngineImage output = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, {64, 48}, kOutputUsage);
    {
        Context context(info);
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            context.record(singleImageFrame(cmd, normal, imageStates::discard, output, {64, 48}));
        });
    }
    destroyEngineImage(device(), normal);
    destroyEngineImage(device(), output);
}

// A driver that runs out of memory compiling pipelines, on demand, and counts the commands recorded into
// command buffers: what a record() that throws leaves behind.
struct FailingDriver {
    static inline bool failPipelines = false;
    static inline int commands = 0;
    static inline PFN_vkCreateGraphicsPipelines createGraphicsPipelines = nullptr;
    // The host writes the Context makes visible to the GPU: one per record() for its uniforms, one more
    // when it writes texels into a staging buffer.
    static inline int flushes = 0;
    static inline PFN_vkFlushMappedMemoryRanges flushMappedMemoryRanges = nullptr;
    // The device memory the Context holds, as the driver sees it: each allocation alive and its size.
    static inline std::mutex allocationsMutex;
    static inline std::map<VkDeviceMemory, VkDeviceSize> allocations;
    static inline PFN_vkAllocateMemory allocateMemory = nullptr;
    static inline PFN_vkFreeMemory freeMemory = nullptr;
    static VkResult VKAPI_CALL countingAllocate(VkDevice d, const VkMemoryAllocateInfo* info,
                                                const VkAllocationCallbacks* a, VkDeviceMemory* memory) {
        const VkResult result = allocateMemory(d, info, a, memory);
        std::lock_guard lock(allocationsMutex);
        if (result == VK_SUCCESS) allocations[*memory] = info->allocationSize;
        return result;
    }
    static void VKAPI_CALL countingFree(VkDevice d, VkDeviceMemory memory, const VkAllocationCallbacks* a) {
        {
            std::lock_guard lock(allocationsMutex);
            allocations.erase(memory);
        }
        freeMemory(d, memory, a);
    }
    static VkDeviceSize allocatedBytes() {
        std::lock_guard lock(allocationsMutex);
        VkDeviceSize bytes = 0;
        for (const auto& [memory, size] : allocations)
            bytes += size;
        return bytes;
    }
    static size_t allocationCount() {
        std::lock_guard lock(allocationsMutex);
        return allocations.size();
    }
// The commands counted: enough to see any of record()'s barriers, uploads, passes and draws.
#define CHARCOAL_COUNTED_COMMANDS(X)                                                                         \
    X(vkCmdPipelineBarrier2)                                                                                 \
    X(vkCmdCopyBufferToImage)                                                                                \
    X(vkCmdBeginRendering)                                                                                   \
    X(vkCmdBindPipeline)                                                                                     \
    X(vkCmdPushConstants)                                                                                    \
    X(vkCmdDraw)
#define CHARCOAL_DRIVERS(command) static inline PFN_##command command = nullptr;
    CHARCOAL_COUNTED_COMMANDS(CHARCOAL_DRIVERS)
#undef CHARCOAL_DRIVERS

    static VkResult VKAPI_CALL failingCreate(VkDevice d, VkPipelineCache c, uint32_t n,
                                             const VkGraphicsPipelineCreateInfo* infos,
                                             const VkAllocationCallbacks* a, VkPipeline* out) {
        if (failPipelines) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
        return createGraphicsPipelines(d, c, n, infos, a, out);
    }
    static VkResult VKAPI_CALL countingFlush(VkDevice d, uint32_t n, const VkMappedMemoryRange* ranges) {
        ++flushes;
        return flushMappedMemoryRanges(d, n, ranges);
    }
    // A command that counts itself, then runs the driver's (*real): one per counted entry point.
    template <auto* real, typename... Args> static PFN_vkVoidFunction counting(void(VKAPI_PTR*)(Args...)) {
        return reinterpret_cast<PFN_vkVoidFunction>(+[](Args... args) {
            ++commands;
            (*real)(args...);
        });
    }

    static PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
        const std::string_view entry(name);
        PFN_vkVoidFunction real = realGetDeviceProcAddr(device, name);
        if (entry == "vkCreateGraphicsPipelines") {
            createGraphicsPipelines = reinterpret_cast<PFN_vkCreateGraphicsPipelines>(real);
            return reinterpret_cast<PFN_vkVoidFunction>(failingCreate);
        }
        if (entry == "vkAllocateMemory") {
            allocateMemory = reinterpret_cast<PFN_vkAllocateMemory>(real);
            return reinterpret_cast<PFN_vkVoidFunction>(countingAllocate);
        }
        if (entry == "vkFreeMemory") {
            freeMemory = reinterpret_cast<PFN_vkFreeMemory>(real);
            return reinterpret_cast<PFN_vkVoidFunction>(countingFree);
        }
        if (entry == "vkFlushMappedMemoryRanges") {
            flushMappedMemoryRanges = reinterpret_cast<PFN_vkFlushMappedMemoryRanges>(real);
            return reinterpret_cast<PFN_vkVoidFunction>(countingFlush);
        }
        // Each counted command: the driver's kept, one that counts and forwards handed out.
#define CHARCOAL_COUNT(command)                                                                              \
    if (entry == #command) {                                                                                 \
        FailingDriver::command = reinterpret_cast<PFN_##command>(real);                                      \
        return counting<&FailingDriver::command>(FailingDriver::command);                                    \
    }
        CHARCOAL_COUNTED_COMMANDS(CHARCOAL_COUNT)
#undef CHARCOAL_COUNT
#undef CHARCOAL_COUNTED_COMMANDS
        return real;
    }
};

// What the failing driver's tests draw with: the Context's description on that driver, the one G-buffer
// image and the output. Declare the Context after it, so the Context goes first.
struct OnFailingDriver {
    explicit OnFailingDriver(offline::HeadlessDevice& d)
        : device(d), info(contextInfoFor(d, kMaxExtent, VK_FORMAT_R8G8B8A8_UNORM)),
          normal(createEngineImage(d, VK_FORMAT_R16G16B16A16_SFLOAT, kMaxExtent, kInputUsage)),
          output(createEngineImage(d, VK_FORMAT_R8G8B8A8_UNORM, kMaxExtent, kOutputUsage)) {
        realGetDeviceProcAddr = d.device.vki.vkGetDeviceProcAddr;
        info.getDeviceProcAddr = FailingDriver::getDeviceProcAddr;
    }
    ~OnFailingDriver() {
        destroyEngineImage(device, normal);
        destroyEngineImage(device, output);
    }
    FrameInfo frame(VkCommandBuffer cmd, uint32_t frameIndex) const {
        FrameInfo f = singleImageFrame(cmd, normal, imageStates::discard, output, kMaxExtent);
        f.frameIndex = frameIndex;
        return f;
    }
    offline::HeadlessDevice& device;
    ContextCreateInfo info;
    EngineImage normal, output;
};

// record()'s promise: when it throws, nothing was recorded, and the Context draws on as if the call never
// happened. Here the throw comes from the driver, in the middle of what record() must prepare: textures
// for a new seed to upload, a pipeline never compiled (a debug view), a page that starts to zoom (the
// moving page's own pipeline).
TEST_F(EngineDispatch, ARecordThatThrowsRecordsNothing) {
    OnFailingDriver on(device());
    Context context(on.info);
    uint32_t frameIndex = 0;
    auto frameWith = [&](VkCommandBuffer cmd, const std::function<void(FrameInfo&)>& change) {
        FrameInfo frame = on.frame(cmd, frameIndex);
        if (change) change(frame);
        return frame;
    };
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) { context.record(frameWith(cmd, {})); });
    ++frameIndex;
    const std::pair<const char*, std::function<void(FrameInfo&)>> changes[] = {
        {"a new seed and a debug view",
         [](FrameInfo& f) {
             f.params.seed = 7;
             f.params.debugView = DebugView::Normal;
         }},
        {"a new seed and a zooming page",
         [](FrameInfo& f) {
             f.params.seed = 8;
             f.paperMotion.zoom = 1.5f;
         }},
    };
    for (const auto& entry : changes) {
        // Named, not a structured binding: a lambda cannot capture those before Clang 16.
        const char* what = entry.first;
        const std::function<void(FrameInfo&)>& change = entry.second;
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FailingDriver::failPipelines = true;
            FailingDriver::commands = 0;
            EXPECT_THROW(context.record(frameWith(cmd, change)), Error) << what;
            EXPECT_EQ(FailingDriver::commands, 0) << what << ": commands recorded before the throw";
            FailingDriver::failPipelines = false;
            // The same frame again, the driver recovered: it draws, under validation, from where it was.
            context.record(frameWith(cmd, change));
            EXPECT_GT(FailingDriver::commands, 0) << what;
        });
        ++frameIndex;
    }
}

// prepare()'s promise: a look change prepared on a loading thread (while the render thread records on)
// compiles nothing inside record(), nor does a page that starts to zoom (dynamic paper). The driver
// refuses every compile once the looks are prepared: each prepared look still records, and one that was
// not prepared fails, which proves the refusal bites.
TEST_F(EngineDispatch, APreparedLookChangeCompilesNothingInRecord) {
    OnFailingDriver on(device());
    Context context(on.info);
    uint32_t frameIndex = 0;
    auto draw = [&](const Params& params, float pageZoom = 1.0f) {
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame = on.frame(cmd, frameIndex++);
            frame.params = params;
            frame.paperMotion.zoom = pageZoom;
            context.record(frame);
        });
    };
    std::vector<std::pair<const char*, Params>> looks(4);
    looks[0].first = "the classic grain";
    looks[0].second.grain = GrainModel::Classic;
    looks[1].first = "a debug view";
    looks[1].second.debugView = DebugView::Normal;
    looks[2].first = "the ink layer";
    looks[2].second.layer = OutputLayer::Ink;
    looks[3].first = "the abstraction off, a new seed";
    looks[3].second.abstraction = 0.0f;
    looks[3].second.seed = 11;
    // isPrepared() says which looks a record() would compile for: none of them yet, nor the creation's
    // own look, whose moving page prepare() also makes.
    for (const auto& look : looks)
        EXPECT_FALSE(context.isPrepared(look.second)) << look.first;
    EXPECT_FALSE(context.isPrepared(Params{})) << "the moving page is not made until prepare()";
    std::thread loading([&] {
        for (const auto& look : looks)
            context.prepare(look.second);
    });
    for (int i = 0; i < 3; ++i)
        draw(Params{}); // the render thread draws on meanwhile
    loading.join();
    for (const auto& look : looks)
        EXPECT_TRUE(context.isPrepared(look.second)) << look.first;
    EXPECT_TRUE(context.isPrepared(Params{}));
    FailingDriver::failPipelines = true;
    for (const auto& look : looks)
        EXPECT_NO_THROW(draw(look.second)) << look.first << " was prepared but record() compiled";
    EXPECT_NO_THROW(draw(Params{}, 1.5f)) << "the moving page's bake was compiled in record()";
    Params unprepared;
    unprepared.debugView = DebugView::Coverage;
    EXPECT_FALSE(context.isPrepared(unprepared));
    EXPECT_THROW(draw(unprepared), Error) << "the driver did not refuse the unprepared look's compile";
    FailingDriver::failPipelines = false;
}

// prepare()'s promise for the textures: a seed change prepared on a loading thread writes no texel in
// record() - prepare() staged them in a buffer of their own, and record() only records the copy out of it
// - and draws what a Context that never prepared draws. Seen in the mapped-memory flushes record() makes:
// a steady frame's (its uniforms), and one more where it writes texels, as for a seed not prepared.
TEST_F(EngineDispatch, APreparedSeedChangeWritesNoTexelInRecord) {
    OnFailingDriver on(device());
    const std::vector<uint8_t> gbuffer = gradientGBufferTexels(kMaxExtent);
    struct Drawn {
        int flushes = 0;
        std::vector<uint8_t> pixels;
    };
    auto draw = [&](Context& context, uint32_t seed, uint32_t frameIndex) {
        uploadTexels(device(), on.normal, gbuffer);
        const int before = FailingDriver::flushes;
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame =
                singleImageFrame(cmd, on.normal, imageStates::copyDestination, on.output, kMaxExtent);
            frame.frameIndex = frameIndex;
            frame.params.seed = seed;
            context.record(frame);
        });
        return Drawn{FailingDriver::flushes - before, readTexels(device(), on.output, 4)};
    };
    Context context(on.info);
    draw(context, 1, 0);
    const Drawn steady = draw(context, 1, 1);
    const Drawn unprepared = draw(context, 2, 2);
    std::printf("mapped-memory flushes in record(): a steady frame %d, a seed not prepared %d\n",
                steady.flushes, unprepared.flushes);
    EXPECT_GT(unprepared.flushes, steady.flushes) << "the count does not see texels written in record()";
    Params next;
    next.seed = 3;
    EXPECT_FALSE(context.isPrepared(next));
    std::thread loading([&] { context.prepare(next); });
    loading.join();
    EXPECT_TRUE(context.isPrepared(next));
    const Drawn prepared = draw(context, 3, 3);
    std::printf("after prepare() of seed 3: %d\n", prepared.flushes);
    EXPECT_EQ(prepared.flushes, steady.flushes) << "record() wrote texels prepare() had staged";
    // What it drew: the seed's own picture, as a fresh Context draws it.
    Context fresh(on.info);
    const Drawn reference = draw(fresh, 3, 0);
    EXPECT_EQ(prepared.pixels, reference.pixels) << "the staged textures drew another picture";
    EXPECT_NE(prepared.pixels, unprepared.pixels) << "the seed did not change the picture";
}

// memoryReport() tells what the Context holds as the driver sees it: every allocation it made and has not
// freed, their bytes, after creation, after frames, after a prepare() that stages a look's textures, and
// none once it is destroyed.
TEST_F(EngineDispatch, TheMemoryReportIsWhatTheDriverAllocated) {
    OnFailingDriver on(device());
    // Nothing allocates between the report and these reads: no record() or prepare() runs meanwhile.
    auto expectTheDriversFigures = [](const MemoryReport& report, const char* when) {
        EXPECT_EQ(report.deviceLocalBytes + report.hostVisibleBytes, FailingDriver::allocatedBytes()) << when;
        EXPECT_EQ(report.allocations, FailingDriver::allocationCount()) << when;
    };
    {
        Context context(on.info);
        const MemoryReport created = context.memoryReport();
        std::printf("memory after creation: %.2f MB device-local, %.2f MB host-visible, %u allocations\n",
                    double(created.deviceLocalBytes) / 1e6, double(created.hostVisibleBytes) / 1e6,
                    created.allocations);
        EXPECT_GT(created.deviceLocalBytes, 0u);
        EXPECT_GT(created.hostVisibleBytes, 0u);
        expectTheDriversFigures(created, "after creation");
        for (uint32_t frameIndex = 0; frameIndex < 3; ++frameIndex)
            offline::submitAndWait(device(),
                                   [&](VkCommandBuffer cmd) { context.record(on.frame(cmd, frameIndex)); });
        expectTheDriversFigures(context.memoryReport(), "after three frames");
        Params next;
        next.seed = 5;
        context.prepare(next);
        const MemoryReport prepared = context.memoryReport();
        std::printf("after prepare() of a new seed: %.2f MB host-visible (+%.2f MB staged)\n",
                    double(prepared.hostVisibleBytes) / 1e6,
                    double(prepared.hostVisibleBytes - created.hostVisibleBytes) / 1e6);
        EXPECT_GT(prepared.hostVisibleBytes, created.hostVisibleBytes)
            << "the staged textures are not counted";
        expectTheDriversFigures(prepared, "after prepare()");
    }
    EXPECT_EQ(FailingDriver::allocatedBytes(), 0u) << "the Context left memory allocated";
}

// prepare(params, layouts)'s promise: a G-buffer layout the Context has not drawn, prepared on a loading
// thread, compiles nothing inside the record() that first draws it. As above, the driver refuses every
// compile once it is prepared; a layout that was not prepared fails.
TEST_F(EngineDispatch, APreparedLayoutCompilesNothingInRecord) {
    OnFailingDriver on(device());
    Context context(on.info); // the default layout only
    uint32_t frameIndex = 0;
    // The layout set with a plain assignment (no cast): the images the frame already holds are kept.
    auto draw = [&](const GBufferLayout& layout) {
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame = on.frame(cmd, frameIndex++);
            frame.gbuffer = layout;
            context.record(frame);
        });
    };
    std::vector<GBufferLayout> layouts(2);
    layouts[0].normalEncoding = NormalEncoding::SignedOctahedral; // the same image read another way
    layouts[1].hasIntensity = false;                              // lit from the normal
    EXPECT_FALSE(context.isPrepared(Params{}, layouts));
    std::thread loading([&] { context.prepare(Params{}, layouts); });
    for (int i = 0; i < 3; ++i)
        draw(GBufferLayout{}); // the render thread draws on meanwhile
    loading.join();
    EXPECT_TRUE(context.isPrepared(Params{}, layouts));
    EXPECT_TRUE(context.isPrepared(Params{})) << "the layouts prepared are the Context's now";
    FailingDriver::failPipelines = true;
    for (const GBufferLayout& layout : layouts)
        EXPECT_NO_THROW(draw(layout)) << "a prepared layout compiled in record()";
    GBufferLayout unprepared;
    unprepared.coverage = {0, 2};
    EXPECT_FALSE(context.isPrepared(Params{}, std::span(&unprepared, 1)));
    EXPECT_THROW(draw(unprepared), Error) << "the driver did not refuse the unprepared layout's compile";
    FailingDriver::failPipelines = false;
}

// A layout that could describe no G-buffer is refused where it is given, naming the field: at creation,
// in prepare() (before anything is generated or compiled) and in a frame.
TEST_F(EngineDispatch, AnImpossibleLayoutIsRefusedWhereItIsGiven) {
    GBufferLayout layouts[2];
    layouts[1].normal = {7, 0};
    ContextCreateInfo info = contextInfoFor(device(), kMaxExtent, VK_FORMAT_R8G8B8A8_UNORM);
    info.layouts = layouts;
    EXPECT_EQ(errorMessage([&] { Context refused(info); }),
              "ContextCreateInfo::layouts[1].normal refers to image 7: expected 0 to 3");
    info.layouts = {};
    Context context(info);
    GBufferLayout badChannel;
    badChannel.uv = {1, 3}; // two channels from the last
    EXPECT_EQ(
        errorMessage([&] { context.prepare(Params{}, std::span(&badChannel, 1)); }),
        "prepare: layouts[0].uv needs 2 channel(s) from channel 3: an image has at most 4 (channels 0 to 3)");
    GBufferLayout badEnum;
    badEnum.anchor = GrainAnchor(5);
    EXPECT_EQ(errorMessage([&] { context.prepare(Params{}, std::span(&badEnum, 1)); }),
              "prepare: layouts[0].anchor is 5: expected a GrainAnchor, 0 (UV) or 1 (position)");
    OnFailingDriver on(device()); // for its images; the driver refuses nothing here
    Context drawing(on.info);
    offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
        FrameInfo frame = on.frame(cmd, 0);
        frame.gbuffer.normal = {7, 0};
        EXPECT_EQ(errorMessage([&] { drawing.record(frame); }),
                  "gbuffer.normal refers to image 7: expected 0 to 3");
    });
}

// A Context moved from says so, as every other misuse is reported, instead of dereferencing nothing.
TEST_F(EngineDispatch, AMovedFromContextThrowsInsteadOfCrashing) {
    Context from(contextInfoFor(device(), kMaxExtent, VK_FORMAT_R8G8B8A8_UNORM));
    Context to(std::move(from));
    for (const auto& call : std::initializer_list<std::function<void()>>{[&] { from.record(FrameInfo{}); },
                                                                         [&] { from.prepare(Params{}); }}) {
        try {
            call();
            ADD_FAILURE() << "a moved-from Context was used without an error";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("this Context was moved from"), std::string::npos)
                << e.what();
        }
    }
    to.prepare(Params{}); // the Context it moved to works
}

// The texels prepare() stages (textures/staged_texels.h): a buffer a frame in flight may still copy out of
// outlives newer ones, and goes once its slot has been recorded again (the caller's rule: a slot is
// recorded again only when the GPU has finished its previous recording).
TEST_F(EngineDispatch, AStagedBufferAFrameInFlightCopiesFromOutlivesNewerOnes) {
    const core::Device& d = device().device;
    textures::TexelCache cache;
    textures::TexelStaging staging;
    const textures::TextureNeeds needs{false, true, PaperPattern::Wove}; // the coherent grain's
    const float alpha = 1.6f;
    auto stage = [&](uint32_t seed) { staging.stage(d, seed, alpha, needs, cache.get(seed, alpha, needs)); };
    stage(1);
    staging.beginRecord(0);
    ASSERT_NE(staging.copyFrom(0, 1, alpha, needs), nullptr) << "seed 1 was staged";
    EXPECT_EQ(staging.copyFrom(0, 9, alpha, needs), nullptr) << "seed 9 was not";
    // Five newer ones: one past the four kept.
    for (uint32_t seed = 2; seed <= 6; ++seed)
        stage(seed);
    EXPECT_TRUE(staging.has(1, alpha, needs)) << "destroyed while slot 0's frame may still copy out of it";
    EXPECT_FALSE(staging.has(2, alpha, needs)) << "the oldest that no frame in flight copies from goes";
    for (uint32_t seed = 3; seed <= 6; ++seed)
        EXPECT_TRUE(staging.has(seed, alpha, needs)) << seed;
    // Slot 0 recorded again: its previous frame is finished, and seed 1's buffer goes with the next stage.
    staging.beginRecord(0);
    stage(7);
    EXPECT_FALSE(staging.has(1, alpha, needs)) << "kept past its frame";
    EXPECT_TRUE(staging.has(7, alpha, needs));
    staging.destroy(d);
}

} // namespace
} // namespace charcoal::testing
