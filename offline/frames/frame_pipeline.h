// offline/frames/frame_pipeline.h — a bounded three-stage pipeline over a sequence of frames: decode on worker threads,
// render on the calling thread (the one that owns the GPU device), encode on worker threads.
//
// Frame i+1 decodes while frame i renders and frame i-1 encodes, so the slowest stage sets the pace rather
// than the sum of the three. Queues between stages hold at most `queueDepth` frames each, so memory is
// bounded by decodeThreads + queueDepth + 1 + queueDepth + encodeThreads frames whatever the sequence length.
// Frames leave the pipeline in any order; each is either encoded or reported to `failed`, exactly once.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace charcoal::frames {

// A blocking queue of bounded capacity; close() wakes every waiter and ends pop() once the queue drains.
template <typename T> class BoundedQueue {
public:
    explicit BoundedQueue(size_t capacity) : capacity_(capacity ? capacity : 1) {}

    void push(T item) {
        std::unique_lock lock(mutex_);
        notFull_.wait(lock, [&] { return items_.size() < capacity_; });
        items_.push_back(std::move(item));
        notEmpty_.notify_one();
    }

    // Empty once the queue is closed and drained.
    std::optional<T> pop() {
        std::unique_lock lock(mutex_);
        notEmpty_.wait(lock, [&] { return !items_.empty() || closed_; });
        if (items_.empty()) return std::nullopt;
        T item = std::move(items_.front());
        items_.pop_front();
        notFull_.notify_one();
        return item;
    }

    void close() {
        std::lock_guard lock(mutex_);
        closed_ = true;
        notEmpty_.notify_all();
    }

private:
    size_t capacity_;
    std::mutex mutex_;
    std::condition_variable notFull_, notEmpty_;
    std::deque<T> items_;
    bool closed_ = false;
};

struct PipelineOptions {
    int decodeThreads = 1;
    int encodeThreads = 1;
    size_t queueDepth = 1;
};

template <typename Decoded, typename Rendered> struct PipelineStages {
    std::function<Decoded(size_t index)> decode;            // on a decode thread
    std::function<Rendered(size_t index, Decoded&)> render; // on the thread that called runPipeline
    std::function<void(size_t index, Rendered&)> encode;    // on an encode thread
    // A stage threw for this frame. Called on encode threads, one call at a time. Return false to stop
    // starting new frames (frames already started still finish).
    std::function<bool(size_t index, std::exception_ptr error)> failed;
};

template <typename Decoded, typename Rendered>
void runPipeline(size_t count, const PipelineStages<Decoded, Rendered>& stages,
                 const PipelineOptions& options) {
    struct DecodedItem {
        size_t index;
        std::unique_ptr<Decoded> value; // a pointer, so a frame moves between queues without copying
        std::exception_ptr error;
    };
    struct RenderedItem {
        size_t index;
        std::unique_ptr<Rendered> value;
        std::exception_ptr error;
    };
    BoundedQueue<DecodedItem> decoded(options.queueDepth);
    BoundedQueue<RenderedItem> rendered(options.queueDepth);
    std::atomic<size_t> next{0};
    std::atomic<bool> stop{false};
    std::atomic<int> decodersLeft{std::max(options.decodeThreads, 1)};
    std::mutex failMutex;

    auto decodeLoop = [&] {
        for (size_t i; !stop && (i = next++) < count;) {
            DecodedItem item{i, nullptr, nullptr};
            try {
                item.value = std::make_unique<Decoded>(stages.decode(i));
            } catch (...) {
                item.error = std::current_exception();
            }
            decoded.push(std::move(item));
        }
        if (--decodersLeft == 0) decoded.close();
    };
    auto encodeLoop = [&] {
        while (std::optional<RenderedItem> item = rendered.pop()) {
            const size_t index = item->index;
            std::exception_ptr error = item->error;
            if (!error) {
                try {
                    stages.encode(index, *item->value);
                } catch (...) {
                    error = std::current_exception();
                }
            }
            item.reset(); // free the frame before reporting, so memory stays bounded
            if (error) {
                std::lock_guard lock(failMutex);
                if (!stages.failed(index, error)) stop = true;
            }
        }
    };
    std::vector<std::thread> decoders, encoders;
    for (int i = 0; i < std::max(options.decodeThreads, 1); ++i)
        decoders.emplace_back(decodeLoop);
    for (int i = 0; i < std::max(options.encodeThreads, 1); ++i)
        encoders.emplace_back(encodeLoop);
    while (std::optional<DecodedItem> item = decoded.pop()) {
        RenderedItem out{item->index, nullptr, item->error};
        if (!out.error) {
            try {
                out.value = std::make_unique<Rendered>(stages.render(item->index, *item->value));
            } catch (...) {
                out.error = std::current_exception();
            }
        }
        item.reset();
        rendered.push(std::move(out));
    }
    rendered.close();
    for (std::thread& t : encoders)
        t.join();
    for (std::thread& t : decoders)
        t.join();
}

} // namespace charcoal::frames
