// offline/io/buffer_pool.h — recycling the large per-frame float buffers of a sequence.
//
// A 1080p frame needs ~100 MB of G-buffer and scratch planes. Allocated afresh, every frame maps new pages
// and the kernel zero-fills them on first touch: at 1080p that page-fault work costs as much as decoding.
// Buffers handed back keep their size and contents, so a recycled buffer must be overwritten entirely.
#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

namespace charcoal::io {

class BufferPool {
public:
    // At most `keep` buffers wait for reuse; more given back are freed, so memory stays bounded.
    explicit BufferPool(size_t keep) : keep_(keep) {}

    // A buffer of exactly `size` floats: a recycled one (with stale contents) when one fits, else zeros.
    std::vector<float> take(size_t size) {
        std::lock_guard lock(mutex_);
        for (size_t i = 0; i < free_.size(); ++i)
            if (free_[i].size() == size) {
                std::vector<float> buffer = std::move(free_[i]);
                free_.erase(free_.begin() + std::ptrdiff_t(i));
                return buffer;
            }
        return std::vector<float>(size);
    }

    void give(std::vector<float>&& buffer) {
        if (buffer.empty()) return;
        std::lock_guard lock(mutex_);
        if (free_.size() < keep_) free_.push_back(std::move(buffer));
    }

private:
    size_t keep_;
    std::mutex mutex_;
    std::vector<std::vector<float>> free_;
};

} // namespace charcoal::io
