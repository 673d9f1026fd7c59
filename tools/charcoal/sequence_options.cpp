#include "tools/charcoal/sequence_options.h"

#include "charcoal/error.h"
#include "offline/io/atomic_file.h"
#include "tools/charcoal/cli_common.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <set>
#include <thread>

namespace charcoal::tools {

void addSequenceOptions(CLI::App& app, SequenceOptions& options) {
    app.add_option("--frames", options.frames,
                   "frames to process: 7, 1-100, 1-100x4 (every 4th), lists 1,5,10-20, negative -5--1")
        // A farm's unset frame variable must not turn into "every frame on disk".
        ->check(CLI::Validator(
            [](std::string& text) {
                return text.empty()
                           ? std::string("an empty frame list; omit --frames to use the frames on disk")
                           : std::string();
            },
            "LIST"))
        ->option_text("LIST")
        ->group("Sequence");
    app.add_flag(
           "--skip-existing", options.skipExisting,
           "leave frames whose output exists (outputs are atomic, so an existing one is complete): resumes "
           "a partial run, removing the .NAME.tmp-PID-N files a killed run left (when PID is gone)")
        ->group("Sequence");
    app.add_flag("--keep-going", options.keepGoing,
                 "continue past a failed frame; the exit status is still 1 when any frame failed "
                 "(without it the run stops at the first failed frame: the frames before it are "
                 "written, none after it)")
        ->group("Sequence");
    app.add_option(
           "--progress", options.progress,
           "auto (a bar on a terminal, else lines), bar, lines ('progress: 37% (89/240) frame 89 done "
           "PATH', one per frame), none [default auto]")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}))
        ->option_text("STYLE")
        ->group("Sequence");
    app.add_option("--threads", options.threads,
                   "threads for EXR decoding and PNG/EXR encoding, 1..256 [default: the hardware threads]")
        ->check(CLI::Range(1, 256))
        ->option_text("N")
        ->group("Sequence");
    app.add_flag("-q,--quiet", options.quiet,
                 "print no progress and no summary (warnings and errors still go "
                 "to stderr)");
}

int threadCount(int requested) {
    if (requested < 0 || requested > 256)
        throw UsageError("--threads " + std::to_string(requested) + " is out of range, expected 1..256");
    if (requested > 0) return requested;
    return std::max(1, int(std::thread::hardware_concurrency()));
}

std::vector<PlannedFrame> planOutputs(const std::vector<int>& frames, const frames::FramePattern& output,
                                      bool skipExisting) {
    if (frames.size() > 1 && !output.hasPlaceholder())
        throw UsageError("output '" + output.text() + "' has no frame placeholder (####, %04d or @) but " +
                         std::to_string(frames.size()) + " frames would be written to it");
    std::vector<PlannedFrame> planned;
    for (int frame : frames) {
        PlannedFrame p{frame, output.path(frame), false};
        std::error_code error;
        // An empty file is a placeholder (touch, a copy that failed), not a finished frame: ours are
        // renamed into place only when complete, so they are never empty.
        p.skip = skipExisting && std::filesystem::exists(p.output, error) &&
                 std::filesystem::file_size(p.output, error) > 0 && !error;
        planned.push_back(p);
    }
    // A resume after a killed run: its temporaries (".NAME.tmp-PID-N") would otherwise stay for ever.
    if (skipExisting) {
        std::vector<std::filesystem::path> outputs;
        for (const PlannedFrame& p : planned)
            outputs.push_back(p.output);
        io::removeStaleTemporaries(outputs);
    }
    return planned;
}

std::vector<std::filesystem::path> prepareOutputDirectories(const std::vector<PlannedFrame>& plan) {
    std::vector<std::filesystem::path> created;
    std::set<std::filesystem::path> directories;
    for (const PlannedFrame& p : plan) {
        // Every output of a sequence usually shares one directory: each is prepared once.
        if (!directories.insert(p.output.parent_path()).second) continue;
        if (std::filesystem::path made = prepareOutputDirectory(p.output); !made.empty())
            created.push_back(made);
    }
    return created;
}

std::string createdNotes(const std::vector<std::filesystem::path>& created) {
    if (created.empty()) return {};
    std::string list;
    for (const std::filesystem::path& directory : created)
        list += (list.empty() ? "" : ", ") + directory.string() + "/";
    return " (created " + list + ")";
}

int SequenceResult::exitCode() const {
    return failed || notStarted ? kExitFailure : kExitOk;
}

std::string SequenceResult::summary() const {
    size_t total = done + skipped + failed + notStarted;
    std::string text = std::to_string(total) + (total == 1 ? " frame: " : " frames: ") +
                       std::to_string(done) + " done, " + std::to_string(skipped) + " skipped, " +
                       std::to_string(failed) + " failed";
    if (notStarted) text += ", " + std::to_string(notStarted) + " not started (stopped at the first failure)";
    return text;
}

SequenceRun::SequenceRun(std::string command, const std::vector<PlannedFrame>& plan,
                         const SequenceOptions& options, bool numbered)
    : command_(std::move(command)), keepGoing_(options.keepGoing), quiet_(options.quiet), numbered_(numbered),
      total_(plan.size()),
      progress_(plan.size(), options.quiet ? ProgressStyle::None : parseProgressStyle(options.progress)) {
    for (const PlannedFrame& p : plan)
        (p.skip ? skipped_ : todo_).push_back(p);
}

void SequenceRun::start() {
    std::lock_guard lock(mutex_);
    for (const PlannedFrame& p : skipped_) {
        progress_.frame(frameNumber(p.frame), Progress::Status::Skipped, p.output.string());
        ++result_.skipped;
    }
    skipped_.clear();
}

void SequenceRun::done(size_t index) {
    std::lock_guard lock(mutex_);
    ++result_.done;
    progress_.frame(frameNumber(todo_[index].frame), Progress::Status::Done, todo_[index].output.string());
}

bool SequenceRun::failed(size_t index, std::exception_ptr error, const std::string& path) {
    const std::string what = frameFailureMessage(error, path);
    std::lock_guard lock(mutex_);
    progress_.message(command_ + ": error: " + framePrefix(index) + what);
    ++result_.failed;
    progress_.frame(frameNumber(todo_[index].frame), Progress::Status::Failed, path);
    return keepGoing_;
}

void SequenceRun::warning(size_t index, const std::string& text) {
    progress_.message(command_ + ": warning: " + framePrefix(index) + text);
}

std::optional<int> SequenceRun::frameNumber(int frame) const {
    return numbered_ ? std::optional<int>(frame) : std::nullopt;
}

std::string SequenceRun::framePrefix(size_t index) const {
    return numbered_ ? "frame " + std::to_string(todo_[index].frame) + ": " : std::string();
}

int SequenceRun::finish() {
    start(); // a no-op when the command started the run
    progress_.finish();
    std::lock_guard lock(mutex_);
    result_.notStarted = total_ - result_.done - result_.skipped - result_.failed;
    if (!quiet_) std::printf("%s\n", result_.summary().c_str());
    return result_.exitCode();
}

} // namespace charcoal::tools
