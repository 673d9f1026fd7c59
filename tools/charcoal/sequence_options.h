// tools/charcoal/sequence_options.h — what `charcoal composite` and `charcoal gbuffer` share about frame sequences:
// the --frames / --skip-existing / --keep-going / --progress / --threads flags, planning which frames to
// write, and running them with the farm-friendly exit status.
#pragma once

#include "offline/frames/frame_sequence.h"
#include "tools/charcoal/progress.h"

#include "tools/charcoal/cli_fwd.h"

#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::tools {

struct SequenceOptions {
    std::string frames; // --frames LIST; empty: the command's default
    bool skipExisting = false;
    bool keepGoing = false;
    std::string progress = "auto";
    int threads = 0; // 0: the machine's hardware threads
    bool quiet = false;
};

void addSequenceOptions(CLI::App& app, SequenceOptions& options);

// Hardware threads when `requested` is 0; throws UsageError when negative or above 256.
int threadCount(int requested);

struct PlannedFrame {
    int frame = 0;
    std::filesystem::path output;
    bool skip = false; // --skip-existing and the output exists
};

// The outputs of `frames` under the output pattern. Throws UsageError when several frames would share one
// output (no placeholder). With skipExisting, also removes the stale temporaries of those outputs
// (io::removeStaleTemporaries).
std::vector<PlannedFrame> planOutputs(const std::vector<int>& frames, const frames::FramePattern& output,
                                      bool skipExisting);

// Creates the outputs' missing directories (prepareOutputDirectory, once per directory) and returns the
// outermost ones created. Throws Error when one cannot be created or written.
std::vector<std::filesystem::path> prepareOutputDirectories(const std::vector<PlannedFrame>& plan);
// " (created out/)" for the log line, empty when nothing was created.
std::string createdNotes(const std::vector<std::filesystem::path>& created);

// How a sequence ended: the exit code is kExitOk only when every frame was written or skipped.
struct SequenceResult {
    size_t done = 0, skipped = 0, failed = 0, notStarted = 0;
    int exitCode() const;
    std::string summary() const; // "240 frames: 238 done, 1 skipped, 1 failed"
};

// The bookkeeping of one run over planned frames: progress, counts, error messages. Thread-safe: the
// pipeline's stages report from their own threads.
class SequenceRun {
public:
    // `command` prefixes messages: "charcoal composite". Messages name the frame ("frame 7: ...") when
    // `numbered`, i.e. for sequences rather than single files.
    SequenceRun(std::string command, const std::vector<PlannedFrame>& plan, const SequenceOptions& options,
                bool numbered);
    // Reports the skipped frames: called once the command's own first line is out, so the progress comes
    // after it.
    void start();

    const std::vector<PlannedFrame>& todo() const { return todo_; } // the frames not skipped
    void done(size_t index);                                        // todo()[index] was written
    // todo()[index] failed: prints "COMMAND: error: frame N: what" and returns whether to go on. `path` is
    // the frame's own file (composite's input, gbuffer's output): named in front of a message that does
    // not name it already (out of memory, a Vulkan call's failure).
    bool failed(size_t index, std::exception_ptr error, const std::string& path);
    void warning(size_t index, const std::string& text);
    // Ends the progress, prints the summary (unless quiet) and returns the exit code.
    int finish();

private:
    std::string command_;
    std::vector<PlannedFrame> todo_, skipped_;
    bool keepGoing_, quiet_, numbered_;
    size_t total_;
    Progress progress_;
    SequenceResult result_;
    std::mutex mutex_;

    std::string framePrefix(size_t index) const;
    // The number progress shows: none for a single file, which has no frame number.
    std::optional<int> frameNumber(int frame) const;
};

} // namespace charcoal::tools
