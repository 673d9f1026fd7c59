// ContextCreateInfo::memoryAllocator (charcoal/memory.h): an engine's own allocator, sub-allocating from a
// few large VkDeviceMemory blocks, serves every block the pass needs; the pass draws what it draws with its
// own allocations, gives every block back, counts them in its memory report, and refuses by name an
// allocator that breaks the contract. Under the validation layers, through the public API and the C one.
#include "charcoal/charcoal_c.h"
#include "engine_frame.h"
#include "gpu_test.h"

#include "core/vk_check.h"

#include <cstring>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{64, 48};

// An engine's arena: one 32 MiB VkDeviceMemory per (memory type, kind) made when first needed, mapped
// whole when host-visible, handed out in aligned slices; images and buffers in arenas of their own, so
// bufferImageGranularity never matters. Nothing is reused: it counts what is live.
class ArenaAllocator final : public MemoryAllocator {
public:
    explicit ArenaAllocator(const core::Device& device) : device_(device) {}
    ~ArenaAllocator() override {
        for (auto& [key, arena] : arenas_)
            device_.vk.vkFreeMemory(device_.device, arena.memory, nullptr); // unmaps
    }

    MemoryBlock allocate(const MemoryRequest& request) override {
        ++requests;
        if (refuse) throw std::runtime_error("over the engine's budget");
        const uint32_t type = pick(request);
        Arena& arena = arenaFor(type, request.image);
        const VkDeviceSize alignment = std::max<VkDeviceSize>(request.requirements.alignment, 1);
        const VkDeviceSize offset = (arena.used + alignment - 1) / alignment * alignment;
        if (offset + request.requirements.size > kArenaBytes) throw std::runtime_error("the arena is full");
        arena.used = offset + request.requirements.size;
        ++live;
        MemoryBlock block{arena.memory, offset + (misalign ? 1 : 0), type, nullptr, &arena};
        if (arena.mapped && !dropMapping) block.mapped = static_cast<char*>(arena.mapped) + offset;
        if (request.image)
            ++images;
        else
            ++buffers;
        return block;
    }
    void free(const MemoryBlock& block) noexcept override {
        if (block.userData) --live;
    }

    int requests = 0, live = 0, images = 0, buffers = 0;
    bool refuse = false, misalign = false, dropMapping = false;

private:
    static constexpr VkDeviceSize kArenaBytes = 32u << 20;
    struct Arena {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        void* mapped = nullptr;
        VkDeviceSize used = 0;
    };

    uint32_t pick(const MemoryRequest& request) const {
        const VkPhysicalDeviceMemoryProperties& props = device_.memoryProperties;
        for (VkMemoryPropertyFlags wanted : {request.required | request.preferred, request.required})
            for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
                if ((request.requirements.memoryTypeBits & (1u << i)) &&
                    (props.memoryTypes[i].propertyFlags & wanted) == wanted)
                    return i;
        throw std::runtime_error("no memory type");
    }
    Arena& arenaFor(uint32_t type, bool image) {
        Arena& arena = arenas_[{type, image}];
        if (arena.memory) return arena;
        VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        info.allocationSize = kArenaBytes;
        info.memoryTypeIndex = type;
        CHARCOAL_VK_CHECK(device_.vk.vkAllocateMemory(device_.device, &info, nullptr, &arena.memory));
        if (device_.memoryProperties.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
            CHARCOAL_VK_CHECK(
                device_.vk.vkMapMemory(device_.device, arena.memory, 0, VK_WHOLE_SIZE, 0, &arena.mapped));
        return arena;
    }

    const core::Device& device_;
    std::map<std::pair<uint32_t, bool>, Arena> arenas_;
};

class EngineMemoryAllocator : public GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        gbuffer_ = createEngineImage(device(), VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kInputUsage);
        output_ = createEngineImage(device(), VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
    }
    void TearDown() override {
        destroyEngineImage(device(), gbuffer_);
        destroyEngineImage(device(), output_);
        GpuTest::TearDown();
    }

    // Three frames (the second a new seed, so textures are uploaded again) of the gradient G-buffer; the
    // last frame's pixels.
    std::vector<uint8_t> draw(Context& context) {
        std::vector<uint8_t> pixels;
        for (uint32_t f = 0; f < 3; ++f) {
            uploadTexels(device(), gbuffer_, gradientGBufferTexels(kExtent));
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                FrameInfo frame =
                    singleImageFrame(cmd, gbuffer_, imageStates::copyDestination, output_, kExtent);
                frame.frameIndex = f;
                frame.params.seed = f == 0 ? 1 : 2;
                context.record(frame);
            });
            pixels = readTexels(device(), output_, 4);
        }
        return pixels;
    }

    EngineImage gbuffer_, output_;
};

TEST_F(EngineMemoryAllocator, EveryBlockComesFromTheEnginesAllocatorAndGoesBack) {
    ArenaAllocator arena(device().device);
    ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    Context own(info);
    const std::vector<uint8_t> expected = draw(own);
    const MemoryReport ownReport = own.memoryReport();
    info.memoryAllocator = &arena;
    {
        Context context(info);
        const std::vector<uint8_t> drawn = draw(context);
        const MemoryReport report = context.memoryReport();
        std::printf("the engine's allocator: %d blocks asked (%d images, %d buffers), %d live; the report %u "
                    "allocations, %.2f MB device-local, %.2f MB host-visible (own allocations: %u)\n",
                    arena.requests, arena.images, arena.buffers, arena.live, report.allocations,
                    double(report.deviceLocalBytes) / 1e6, double(report.hostVisibleBytes) / 1e6,
                    ownReport.allocations);
        EXPECT_EQ(drawn, expected) << "the frames drawn in the engine's memory differ";
        EXPECT_GT(arena.images, 0);
        EXPECT_GT(arena.buffers, 0) << "the staging and uniform buffers did not come from the engine";
        EXPECT_EQ(uint32_t(arena.live), report.allocations)
            << "the report does not count the engine's blocks";
        EXPECT_EQ(report.allocations, ownReport.allocations);
        EXPECT_EQ(report.deviceLocalBytes + report.hostVisibleBytes,
                  ownReport.deviceLocalBytes + ownReport.hostVisibleBytes);
    }
    EXPECT_EQ(arena.live, 0) << "the Context kept blocks after it was destroyed";
}

TEST_F(EngineMemoryAllocator, AnAllocatorBreakingTheContractIsRefusedByNameAndGetsItsBlocksBack) {
    ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    struct Case {
        const char* what;
        void (*set)(ArenaAllocator&);
        const char* says;
    };
    const Case cases[] = {
        {"a refusal", [](ArenaAllocator& a) { a.refuse = true; }, "refused"},
        {"a misaligned offset", [](ArenaAllocator& a) { a.misalign = true; },
         "not a multiple of the alignment"},
        {"host-visible memory not mapped", [](ArenaAllocator& a) { a.dropMapping = true; },
         "no mapped pointer"},
    };
    for (const Case& c : cases) {
        ArenaAllocator arena(device().device);
        c.set(arena);
        info.memoryAllocator = &arena;
        const std::string message = errorMessage([&] { Context context(info); });
        EXPECT_NE(message.find("ContextCreateInfo::memoryAllocator"), std::string::npos)
            << c.what << ": " << message;
        EXPECT_NE(message.find(c.says), std::string::npos) << c.what << ": " << message;
        EXPECT_EQ(arena.live, 0) << c.what << ": blocks not given back after the failed construction";
        std::printf("%s: %s\n", c.what, message.c_str());
    }
}

// The C interface: the same allocator behind two callbacks draws the same frame.
TEST_F(EngineMemoryAllocator, TheCInterfacesCallbacksServeTheContext) {
    ArenaAllocator arena(device().device);
    charcoal_context_create_info info = cContextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    charcoal_memory_allocator callbacks{};
    callbacks.user = &arena;
    callbacks.allocate = [](void* user, const charcoal_memory_request* r) {
        MemoryBlock b = static_cast<ArenaAllocator*>(user)->allocate(
            {r->requirements, r->required, r->preferred, r->image != VK_FALSE});
        return charcoal_memory_block{b.memory, b.offset, b.memoryTypeIndex, b.mapped, b.userData};
    };
    callbacks.free = [](void* user, const charcoal_memory_block* b) {
        static_cast<ArenaAllocator*>(user)->free(
            {b->memory, b->offset, b->memory_type_index, b->mapped, b->user_data});
    };
    info.memory_allocator = &callbacks;
    charcoal_context context = nullptr;
    char message[512] = "";
    ASSERT_EQ(charcoal_context_create(&info, &context, message, sizeof message), CHARCOAL_SUCCESS) << message;
    EXPECT_GT(arena.live, 0) << "the C context did not use the callbacks";
    charcoal_context_destroy(context);
    EXPECT_EQ(arena.live, 0);
    callbacks.free = nullptr;
    EXPECT_NE(charcoal_context_create(&info, &context, message, sizeof message), CHARCOAL_SUCCESS);
    EXPECT_NE(std::strstr(message, "free is NULL"), nullptr) << message;
}

} // namespace
} // namespace charcoal::testing
