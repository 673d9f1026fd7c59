// charcoal/memory.h — the engine's device-memory allocator, for ContextCreateInfo::memoryAllocator.
//
// By default a Context calls vkAllocateMemory once per image and buffer it owns (Context::memoryReport lists
// them). An engine that keeps its GPU memory in its own heaps (VMA, an arena per level, a budget it
// enforces) gives the Context a MemoryAllocator instead: every block of device memory the pass needs is
// asked of it, and the image or buffer is bound at the block's offset, so a sub-allocation of a larger
// VkDeviceMemory is what it expects. docs/integration.md, "Device memory", says how VMA fits it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace charcoal {

// What the pass needs a block for.
struct MemoryRequest {
    // As vkGetImageMemoryRequirements / vkGetBufferMemoryRequirements give them.
    VkMemoryRequirements requirements{};
    // Nothing for the pass's images, with DEVICE_LOCAL preferred (as its own allocations choose);
    // HOST_VISIBLE | HOST_COHERENT for the staging and uniform buffers it writes from the CPU (it never
    // flushes or invalidates a block it was given).
    VkMemoryPropertyFlags required = 0;
    VkMemoryPropertyFlags preferred = 0; // what would help but is not needed
    // An optimal-tiling image, else a buffer: keep bufferImageGranularity between the two kinds where they
    // share a VkDeviceMemory.
    bool image = false;
};

// One allocation, as the allocator made it.
struct MemoryBlock {
    VkDeviceMemory memory = VK_NULL_HANDLE; // null: refused (the pass throws charcoal::Error)
    VkDeviceSize offset = 0;                // into `memory`: a multiple of the requirements' alignment
    // The memory's type: one allowed by the requirements' memoryTypeBits, with every required flag.
    uint32_t memoryTypeIndex = 0;
    // For a request with HOST_VISIBLE required: the block's first byte, mapped for the block's lifetime
    // (VMA: VMA_ALLOCATION_CREATE_MAPPED_BIT's pMappedData). The pass never maps or unmaps memory it was
    // given.
    void* mapped = nullptr;
    void* userData = nullptr; // the allocator's own (a VmaAllocation), given back to free()
};

// Implemented by the engine; borrowed by the Context, so it must outlive it. Called from the Context's
// constructor, prepare() and record(), on whichever thread calls them (prepare() may run beside record():
// make allocate() and free() thread-safe if you do that).
class MemoryAllocator {
public:
    virtual ~MemoryAllocator() = default;
    // Return a null memory, or throw, to refuse: the call into the pass then throws charcoal::Error naming
    // the request, and nothing it was building is kept.
    virtual MemoryBlock allocate(const MemoryRequest& request) = 0;
    // Where the pass would have called vkFreeMemory: the image or buffer bound to the block is destroyed,
    // and the GPU no longer uses it (the Context's own lifetime rules: docs/integration.md).
    virtual void free(const MemoryBlock& block) noexcept = 0;
};

} // namespace charcoal
