// What one owner's resources hold of device memory, as allocated (core/resources.h counts every
// vkAllocateMemory and vkFreeMemory made through a Device whose `ledger` points here): bytes by where they
// live, and the allocations alive. Thread-safe: a Context allocates from prepare() on any thread.
#pragma once

#include <atomic>
#include <cstdint>

namespace charcoal::core {

class MemoryLedger {
public:
    struct Totals {
        uint64_t deviceLocalBytes = 0;
        uint64_t hostVisibleBytes = 0;
        uint32_t allocations = 0;
    };
    void allocated(uint64_t bytes, bool hostVisible) {
        (hostVisible ? hostVisible_ : deviceLocal_) += bytes;
        ++allocations_;
    }
    void freed(uint64_t bytes, bool hostVisible) {
        (hostVisible ? hostVisible_ : deviceLocal_) -= bytes;
        --allocations_;
    }
    Totals totals() const { return {deviceLocal_.load(), hostVisible_.load(), allocations_.load()}; }

private:
    std::atomic<uint64_t> deviceLocal_{0}, hostVisible_{0};
    std::atomic<uint32_t> allocations_{0};
};

} // namespace charcoal::core
