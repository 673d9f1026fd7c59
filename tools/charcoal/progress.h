// tools/charcoal/progress.h — progress of a frame sequence, for people and for render farms.
//
// On a terminal: one bar redrawn in place on stdout, fitted to the terminal's width (TIOCGWINSZ, else
// $COLUMNS, else 80) so it never wraps: the bar shrinks, then the rate, the time left and the counts go,
//   [##########..........]  50%  120/240 frames  2.4 frames/s  0:50 left
//   [#####.....]  50%  120/240  0:50 left
// Otherwise (a farm's log, a pipe): one line per finished frame on stdout, in the order frames finish:
//   progress: 37% (89/240) frame 89 done out/shot.0089.png
//   progress: 38% (90/240) frame 90 skipped out/shot.0090.png
//   progress: 38% (91/240) frame 91 failed renders/shot.0091.exr
// and for a single file, which has no frame number: "progress: 100% (1/1) done drawing.png".
// The percentage is floor(100 * finished / total), finished counting done, skipped and failed frames, so a
// farm's "progress: (\d+)%" handler (Deadline, OpenCue log parsers) sees it rise to 100. Warnings and errors
// go to stderr; on a terminal the bar is cleared first and redrawn after. Thread-safe.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>

namespace charcoal::tools {

enum class ProgressStyle { Auto, Bar, Lines, None };

// "auto", "bar", "lines", "none"; throws UsageError otherwise.
ProgressStyle parseProgressStyle(const std::string& name);

// The bar's line for `finished` of `total` frames at `rate` frames per second, at most `columns` characters.
std::string progressBar(size_t finished, size_t total, double rate, int columns);

class Progress {
public:
    // Auto: a bar when stdout is a terminal, else lines.
    Progress(size_t total, ProgressStyle style);
    ~Progress();

    enum class Status { Done, Skipped, Failed };
    // `frame` is the frame number, none for a single file.
    void frame(std::optional<int> frame, Status status, const std::string& path);
    // One message on stderr ("charcoal composite: warning: ..." is the caller's text).
    void message(const std::string& text);
    // Ends the bar's line; further calls print nothing more on it.
    void finish();

private:
    size_t total_;
    size_t finished_ = 0;
    ProgressStyle style_;
    bool barShown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::mutex mutex_;

    void drawBar();
};

} // namespace charcoal::tools
