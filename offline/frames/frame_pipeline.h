// offline/frames/frame_pipeline.h — a bounded three-stage pipeline over a sequence of frames: decode on worker threads,
// render on the calling thread (the one that owns the GPU device), encode on worker threads.
//
// Frame i+1 decodes while frame i renders and frame i-1 encodes, so the slowest stage sets the pace rather
// than the sum of the three. Queues between stages hold at most `queueDepth` frames each, so memory is
// bounded by decodeThreads + queueDepth + 1 + queueDepth + encodeThreads frames whatever the sequence length.
// Frames leave the pipeline in any order; each is either encoded or reported to `failed`, exactly once.
//
// With PipelineOptions::commits (a run that stops at its first failure) frames are rendered in index order
// and the encode stage calls CommitOrder::waitForTurn() before its output is renamed into place: outputs
// appear in index order, and none after a failed frame (those are abandoned, neither encoded nor reported).
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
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

// Thrown by an encode stage whose CommitOrder::waitForTurn() said no: the frame is abandoned, not failed.
struct FrameAbandoned {};

// The order in which frames may commit their outputs, for a run that stops at its first failed frame: a
// frame commits only once every frame before it is written, so what a failed run leaves is exactly the
// frames before the failure, each complete, whatever order the stages finished them in.
class CommitOrder {
public:
    explicit CommitOrder(size_t count) : state_(count, State::Pending) {}

    // Blocks until every frame before `index` is written (true: commit) or one of them failed (false: the
    // frame must not be written). Only deadlock-free when frames reach the encoders in index order, which
    // runPipeline ensures when it is given this object.
    bool waitForTurn(size_t index) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return written_ >= index || failedAt_ < index; });
        return failedAt_ > index;
    }
    // Whether a frame before `index` failed: `index` would only be abandoned, so need not be worked on.
    bool failedBefore(size_t index) {
        std::lock_guard lock(mutex_);
        return failedAt_ < index;
    }
    void finished(size_t index, bool written) {
        std::lock_guard lock(mutex_);
        state_[index] = written ? State::Written : State::Failed;
        if (!written) failedAt_ = std::min(failedAt_, index);
        while (written_ < state_.size() && state_[written_] == State::Written)
            ++written_;
        changed_.notify_all();
    }

private:
    enum class State { Pending, Written, Failed };
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<State> state_;
    size_t written_ = 0; // frames 0 .. written_ - 1 are all written
    size_t failedAt_ = SIZE_MAX;
};

struct PipelineOptions {
    int decodeThreads = 1;
    int encodeThreads = 1;
    size_t queueDepth = 1;
    // When given, frames render in index order, the first failure stops the run, and the frames after it
    // are abandoned: `failed` is called for the failed frame only (see CommitOrder).
    CommitOrder* commits = nullptr;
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

    CommitOrder* commits = options.commits;
    const int decodeThreads = std::max(options.decodeThreads, 1);
    // In order, the render thread holds frames that decoded ahead of the one it waits for; a decoder starts
    // a frame only this far ahead of it, so memory stays bounded as without ordering.
    const size_t window = size_t(decodeThreads) + options.queueDepth;
    std::mutex renderMutex;
    std::condition_variable renderAdvanced;
    size_t renderNext = 0; // ordered: the next frame the render thread takes

    auto decodeLoop = [&] {
        for (size_t i; !stop && (i = next++) < count;) {
            if (commits) {
                std::unique_lock lock(renderMutex);
                renderAdvanced.wait(lock, [&] { return i < renderNext + window; });
            }
            DecodedItem item{i, nullptr, nullptr};
            if (!commits || !commits->failedBefore(i)) {
                try {
                    item.value = std::make_unique<Decoded>(stages.decode(i));
                } catch (...) {
                    item.error = std::current_exception();
                }
            }
            decoded.push(std::move(item));
        }
        if (--decodersLeft == 0) decoded.close();
    };
    auto encodeLoop = [&] {
        while (std::optional<RenderedItem> item = rendered.pop()) {
            const size_t index = item->index;
            std::exception_ptr error = item->error;
            bool abandoned = commits && commits->failedBefore(index);
            // A failure waits for its turn too, so only the first frame to fail in index order is
            // reported, however the stages' timing falls.
            if (error && commits && !abandoned) abandoned = !commits->waitForTurn(index);
            if (!error && !abandoned) {
                try {
                    stages.encode(index, *item->value);
                } catch (const FrameAbandoned&) {
                    abandoned = true;
                } catch (...) {
                    error = std::current_exception();
                }
            }
            item.reset(); // free the frame before reporting, so memory stays bounded
            if (abandoned) {
                stop = true;
                if (commits) commits->finished(index, false);
            } else if (error) {
                std::lock_guard lock(failMutex);
                if (!stages.failed(index, error) || commits) stop = true;
                if (commits) commits->finished(index, false);
            } else if (commits) {
                commits->finished(index, true);
            }
        }
    };
    std::vector<std::thread> decoders, encoders;
    for (int i = 0; i < decodeThreads; ++i)
        decoders.emplace_back(decodeLoop);
    for (int i = 0; i < std::max(options.encodeThreads, 1); ++i)
        encoders.emplace_back(encodeLoop);
    auto renderOne = [&](DecodedItem& item) {
        RenderedItem out{item.index, nullptr, item.error};
        // A frame after a failure in an ordered run is abandoned: not worth the GPU's time.
        if (!out.error && item.value && !(commits && commits->failedBefore(item.index))) {
            try {
                out.value = std::make_unique<Rendered>(stages.render(item.index, *item.value));
            } catch (...) {
                out.error = std::current_exception();
            }
        }
        item.value.reset();
        rendered.push(std::move(out));
    };
    std::vector<DecodedItem> ahead; // ordered: decoded before their turn, at most `window` of them
    while (std::optional<DecodedItem> item = decoded.pop()) {
        if (!commits) {
            renderOne(*item);
            continue;
        }
        ahead.push_back(std::move(*item));
        item.reset();
        for (auto it = ahead.begin(); it != ahead.end();) {
            if (it->index != renderNext) {
                ++it;
                continue;
            }
            renderOne(*it);
            ahead.erase(it);
            {
                std::lock_guard lock(renderMutex);
                ++renderNext;
            }
            renderAdvanced.notify_all();
            it = ahead.begin();
        }
    }
    rendered.close();
    for (std::thread& t : encoders)
        t.join();
    for (std::thread& t : decoders)
        t.join();
}

} // namespace charcoal::frames
