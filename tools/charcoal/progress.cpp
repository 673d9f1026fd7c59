#include "tools/charcoal/progress.h"

#include "tools/charcoal/cli_common.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <sys/ioctl.h>
#include <unistd.h>

namespace charcoal::tools {
namespace {

constexpr int kBarWidth = 30;    // at most
constexpr int kMinBarWidth = 10; // narrower, the figures go first

// The terminal's width in columns, less one: writing into the last column wraps on some terminals.
int terminalColumns() {
    winsize size{};
    int columns = 0;
    if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
        columns = size.ws_col;
    else if (const char* env = std::getenv("COLUMNS"); env && std::atoi(env) > 0)
        columns = std::atoi(env);
    else
        columns = 80;
    return std::max(1, columns - 1);
}

std::string format(const char* pattern, auto... values) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, values...);
    return text;
}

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
    throw UsageError("--progress '" + name + "': expected auto, bar, lines or none");
}

std::string progressBar(size_t finished, size_t total, double rate, int columns) {
    total = std::max<size_t>(total, 1);
    const unsigned percent = unsigned(finished * 100 / total);
    const long left = rate > 0 ? long(double(total - finished) / rate + 0.5) : 0;
    // The figures, richest first; the first that leaves room for a bar of kMinBarWidth is shown.
    const std::string tails[] = {
        format(" %3u%%  %zu/%zu frames  %.1f frames/s  %ld:%02ld left", percent, finished, total, rate,
               left / 60, left % 60),
        format(" %3u%%  %zu/%zu  %ld:%02ld left", percent, finished, total, left / 60, left % 60),
        format(" %3u%%  %zu/%zu", percent, finished, total),
        format(" %3u%%", percent),
    };
    for (const std::string& tail : tails) {
        const int width = std::min(kBarWidth, columns - 2 - int(tail.size()));
        if (width < kMinBarWidth) continue;
        const int filled = int(finished * size_t(width) / total);
        return "[" + std::string(size_t(filled), '#') + std::string(size_t(width - filled), '.') + "]" + tail;
    }
    return format("%u%%", percent).substr(0, size_t(std::max(columns, 0)));
}

Progress::Progress(size_t total, ProgressStyle style) : total_(total ? total : 1), style_(style) {
    if (style_ == ProgressStyle::Auto)
        style_ = ::isatty(STDOUT_FILENO) ? ProgressStyle::Bar : ProgressStyle::Lines;
}

Progress::~Progress() {
    finish();
}

void Progress::frame(std::optional<int> frame, Status status, const std::string& path) {
    std::lock_guard lock(mutex_);
    ++finished_;
    if (style_ == ProgressStyle::Lines) {
        std::string number = frame ? "frame " + std::to_string(*frame) + " " : std::string();
        std::printf("progress: %zu%% (%zu/%zu) %s%s %s\n", finished_ * 100 / total_, finished_, total_,
                    number.c_str(), statusName(status), path.c_str());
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
    std::printf("\r%s\033[K", progressBar(finished_, total_, rate, terminalColumns()).c_str());
    std::fflush(stdout);
    barShown_ = true;
}

} // namespace charcoal::tools
