#include "tools/charcoal/progress.h"

#include "charcoal/error.h"

#include <cstdio>

#include <unistd.h>

namespace charcoal::tools {
namespace {

constexpr int kBarWidth = 30;

const char* statusName(Progress::Status status) {
    switch (status) {
    case Progress::Status::Done:
        return "done";
    case Progress::Status::Skipped:
        return "skipped";
    default:
        return "failed";
    }
}

} // namespace

ProgressStyle parseProgressStyle(const std::string& name) {
    if (name == "auto") return ProgressStyle::Auto;
    if (name == "bar") return ProgressStyle::Bar;
    if (name == "lines") return ProgressStyle::Lines;
    if (name == "none") return ProgressStyle::None;
    throw Error("--progress '" + name + "': expected auto, bar, lines or none");
}

Progress::Progress(size_t total, ProgressStyle style) : total_(total ? total : 1), style_(style) {
    if (style_ == ProgressStyle::Auto)
        style_ = ::isatty(STDOUT_FILENO) ? ProgressStyle::Bar : ProgressStyle::Lines;
}

Progress::~Progress() {
    finish();
}

void Progress::frame(int frame, Status status, const std::string& path) {
    std::lock_guard lock(mutex_);
    ++finished_;
    if (style_ == ProgressStyle::Lines) {
        std::printf("progress: %zu%% (%zu/%zu) frame %d %s %s\n", finished_ * 100 / total_, finished_, total_,
                    frame, statusName(status), path.c_str());
        std::fflush(stdout);
    } else if (style_ == ProgressStyle::Bar) {
        drawBar();
    }
}

void Progress::message(const std::string& text) {
    std::lock_guard lock(mutex_);
    if (barShown_) std::printf("\r\033[K");
    std::fflush(stdout);
    std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
    if (barShown_) drawBar();
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    if (barShown_) std::printf("\n");
    std::fflush(stdout);
    barShown_ = false;
    if (style_ == ProgressStyle::Bar) style_ = ProgressStyle::None;
}

void Progress::drawBar() {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = seconds > 0 ? double(finished_) / seconds : 0;
    const int filled = int(finished_ * kBarWidth / total_);
    std::string bar(size_t(filled), '#');
    bar.append(size_t(kBarWidth - filled), '.');
    const long left = rate > 0 ? long(double(total_ - finished_) / rate + 0.5) : 0;
    std::printf("\r[%s] %3zu%%  %zu/%zu frames  %.1f frames/s  %ld:%02ld left\033[K", bar.c_str(),
                finished_ * 100 / total_, finished_, total_, rate, left / 60, left % 60);
    std::fflush(stdout);
    barShown_ = true;
}

} // namespace charcoal::tools
