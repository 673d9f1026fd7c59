#include "offline/io/atomic_file.h"

#include "charcoal/error.h"
#include "offline/io/quoted.h"
#include "offline/io/regular_file.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

namespace charcoal::io {
namespace {

std::filesystem::path directoryOf(const std::filesystem::path& path) {
    const std::filesystem::path parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    if (from.empty()) return text;
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

void requireFileName(const std::filesystem::path& path) {
    const std::filesystem::path name = path.filename();
    if (name.empty() || name == "." || name == "..")
        throw Error("cannot write " + quoted(path) + ": it names a directory, expected a file path");
}

// The file an output path writes: `path` itself, or, through symlinks (however many, relative or
// absolute, dangling too), the file they lead to, so a link to an output is kept and its target
// replaced. An existing FIFO, device or socket there is refused by name: the rename would silently turn
// it into a plain file.
std::filesystem::path outputTarget(const std::filesystem::path& path) {
    std::filesystem::path target = path;
    std::error_code error;
    for (int links = 0; std::filesystem::is_symlink(std::filesystem::symlink_status(target, error));
         ++links) {
        if (links == 40) throw Error("cannot write " + quoted(path) + ": too many levels of symbolic links");
        const std::filesystem::path next = std::filesystem::read_symlink(target, error);
        if (error) throw Error("cannot write " + quoted(path) + ": cannot read the link: " + error.message());
        target = next.is_absolute() ? next : directoryOf(target) / next;
    }
    const auto status = std::filesystem::status(target, error);
    // A directory there is the rename's own error, which names it.
    const char* special =
        status.type() == std::filesystem::file_type::directory ? nullptr : specialFileKind(status.type());
    if (special)
        throw Error("cannot write " + quoted(path) + ": " + (target == path ? "it" : quoted(target)) +
                    " is " + special +
                    ", not a file; charcoal writes files (remove it or choose another output)");
    return target;
}

// ".NAME.tmp-": what every temporary of `path` starts with, the PID and a number follow. The name is cut to
// stay under the 255-byte file-name limit however long the output's name is.
std::string temporaryPrefix(const std::filesystem::path& path) {
    std::string prefix =
        "."; // appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "." + s + "..."
    prefix += path.filename().string().substr(0, 200);
    prefix += ".tmp-";
    return prefix;
}

// "PID-N" -> PID, or 0 when `rest` is not of that form.
pid_t temporaryOwner(const std::string& rest) {
    const size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size() || dash > 9) return 0;
    for (size_t i = 0; i < rest.size(); ++i)
        if (i != dash && !std::isdigit(static_cast<unsigned char>(rest[i]))) return 0;
    return pid_t(std::stol(rest.substr(0, dash)));
}

bool processGone(pid_t pid) {
    return ::kill(pid, 0) != 0 && errno == ESRCH;
}

// Creates the temporary file exclusively, so two writers (or a stale file left by a crashed process whose
// pid was reused) never share one; on a clash the next number is tried.
std::filesystem::path reserveTemporary(const std::filesystem::path& path) {
    // Process-wide on purpose: uniqueness must hold across every caller in the process, and an atomic
    // counter is the smallest state that guarantees it.
    static std::atomic<uint64_t> counter{0};
    const std::filesystem::path directory = directoryOf(path);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::filesystem::path temporary =
            directory /
            (temporaryPrefix(path) + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return temporary;
        }
        if (errno != EEXIST)
            throw Error("cannot write " + quoted(path) + ": cannot create a temporary file in directory " +
                        quoted(directory) + ": " + std::strerror(errno));
    }
    throw Error("cannot write " + quoted(path) + ": no free temporary file name in directory " +
                quoted(directory));
}

// Without this a crash right after the rename could leave the new name pointing at unwritten blocks.
void syncFile(const std::filesystem::path& path, const std::filesystem::path& temporary) {
    const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw Error("cannot write " + quoted(path) + ": the temporary file " + quoted(temporary) +
                    " is gone: " + std::strerror(errno));
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (result != 0) throw Error("cannot write " + quoted(path) + ": fsync failed: " + std::strerror(error));
}

// Makes the rename itself durable. Best effort: some file systems refuse fsync on directories, and the
// output is already complete and in place.
void syncDirectory(const std::filesystem::path& directory) {
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

// The temporary files being written, for the signal handler of removeTemporariesOnSignal(): a handler can
// reach no other state, so this is the one process-wide table in the project. Fixed slots of fixed-size
// paths claimed with atomics: the handler only reads them and calls unlink(), which is async-signal-safe.
// Zero-initialised at load time, so it exists before any handler can run.
struct PendingTemporaries {
    static constexpr size_t kSlots = 64;
    static constexpr size_t kPathBytes = 4096;
    enum : int { kFree = 0, kClaimed = 1, kReady = 2 };
    std::atomic<int> state[kSlots];
    char path[kSlots][kPathBytes];
};
PendingTemporaries pendingTemporaries;

// Registers a temporary file for the lifetime of the object. Best effort: a path too long for a slot, or
// more concurrent writes than slots, just goes unregistered (a signal would then leave that file).
class PendingTemporary {
public:
    explicit PendingTemporary(const std::filesystem::path& path) {
        const std::string& text = path.native();
        if (text.size() >= PendingTemporaries::kPathBytes) return;
        for (size_t i = 0; i < PendingTemporaries::kSlots; ++i) {
            int expected = PendingTemporaries::kFree;
            if (!pendingTemporaries.state[i].compare_exchange_strong(expected, PendingTemporaries::kClaimed))
                continue;
            std::memcpy(pendingTemporaries.path[i], text.c_str(), text.size() + 1);
            pendingTemporaries.state[i].store(PendingTemporaries::kReady, std::memory_order_release);
            slot_ = int(i);
            return;
        }
    }
    ~PendingTemporary() {
        if (slot_ >= 0) pendingTemporaries.state[slot_].store(PendingTemporaries::kFree);
    }
    PendingTemporary(const PendingTemporary&) = delete;
    PendingTemporary& operator=(const PendingTemporary&) = delete;

private:
    int slot_ = -1;
};

extern "C" void removeTemporariesAndDie(int signal) {
    for (size_t i = 0; i < PendingTemporaries::kSlots; ++i)
        if (pendingTemporaries.state[i].load(std::memory_order_acquire) == PendingTemporaries::kReady)
            ::unlink(pendingTemporaries.path[i]);
    // Die of the signal itself, so the parent (a shell, a farm scheduler) sees how the run ended.
    ::signal(signal, SIG_DFL);
    ::raise(signal);
}

} // namespace

void removeTemporariesOnSignal() {
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction current {};
        // A signal the parent chose to ignore (nohup's SIGHUP) stays ignored.
        if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
        struct sigaction action {};
        action.sa_handler = removeTemporariesAndDie;
        sigemptyset(&action.sa_mask);
        ::sigaction(signal, &action, nullptr);
    }
}

void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tempPath)>& write) {
    writeAllAtomically({{path, write}});
}

void writeAllAtomically(const std::vector<AtomicWrite>& writes) {
    for (const AtomicWrite& w : writes)
        requireFileName(w.path);
    std::vector<std::filesystem::path> targets;
    for (const AtomicWrite& w : writes)
        targets.push_back(outputTarget(w.path));
    std::vector<std::filesystem::path> temporaries;
    std::vector<std::unique_ptr<PendingTemporary>> pending;
    size_t renamed = 0;
    try {
        for (size_t i = 0; i < writes.size(); ++i) {
            const AtomicWrite& w = writes[i];
            temporaries.push_back(reserveTemporary(targets[i]));
            pending.push_back(std::make_unique<PendingTemporary>(temporaries.back()));
            try {
                w.write(temporaries.back());
                syncFile(w.path, temporaries.back());
            } catch (const Error& e) {
                // The user asked for the final path: the hidden temporary means nothing to them.
                throw Error(replaced(e.what(), temporaries.back().string(), w.path.string()));
            }
        }
        // Every file is complete and synced before the first rename: a failure above leaves nothing.
        for (; renamed < writes.size(); ++renamed)
            if (std::rename(temporaries[renamed].c_str(), targets[renamed].c_str()) != 0)
                throw Error("cannot write " + quoted(writes[renamed].path) +
                            ": renaming the temporary file over it failed: " + std::strerror(errno));
    } catch (...) {
        std::error_code ignored;
        for (size_t i = renamed; i < temporaries.size(); ++i)
            std::filesystem::remove(temporaries[i], ignored);
        throw;
    }
    std::set<std::filesystem::path> directories;
    for (const std::filesystem::path& target : targets)
        if (directories.insert(directoryOf(target)).second) syncDirectory(directoryOf(target));
}

size_t removeStaleTemporaries(const std::vector<std::filesystem::path>& outputs) {
    // One listing per directory, not one per output: a sequence has thousands of outputs in one place.
    std::map<std::filesystem::path, std::set<std::string>> prefixes;
    for (const std::filesystem::path& output : outputs) {
        std::filesystem::path target = output;
        try {
            target = outputTarget(output);
        } catch (const Error&) {
            // Not a file to write (a FIFO there): the run will refuse it by name; no temporary of it exists.
        }
        prefixes[directoryOf(target)].insert(temporaryPrefix(target));
    }
    size_t removed = 0;
    for (const auto& [directory, wanted] : prefixes) {
        std::error_code error;
        for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
            const std::string name = entry.path().filename().string();
            const size_t mark = name.rfind(".tmp-");
            if (name.empty() || name[0] != '.' || mark == std::string::npos) continue;
            if (!wanted.contains(name.substr(0, mark + 5))) continue;
            const pid_t owner = temporaryOwner(name.substr(mark + 5));
            if (owner <= 0 || !processGone(owner)) continue;
            std::error_code ignored;
            if (std::filesystem::remove(entry.path(), ignored)) ++removed;
        }
    }
    return removed;
}

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code error, errorA, errorB;
    if (std::filesystem::equivalent(a, b, error)) return true; // both exist
    const std::filesystem::path canonicalA = std::filesystem::weakly_canonical(a, errorA);
    const std::filesystem::path canonicalB = std::filesystem::weakly_canonical(b, errorB);
    return !errorA && !errorB && canonicalA == canonicalB;
}

void checkNotAnInput(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs) {
    for (const std::filesystem::path& input : inputs)
        if (sameFile(output, input))
            throw Error("output " + quoted(output) + " would overwrite its own input " + quoted(input));
}

void checkOutputWritable(const std::filesystem::path& path) {
    requireFileName(path);
    const std::filesystem::path directory = directoryOf(outputTarget(path));
    std::error_code error;
    const auto status = std::filesystem::status(directory, error);
    if (status.type() == std::filesystem::file_type::not_found)
        throw Error("cannot write " + quoted(path) + ": directory " + quoted(directory) + " does not exist");
    if (error)
        throw Error("cannot write " + quoted(path) + ": directory " + quoted(directory) +
                    " cannot be examined: " + error.message());
    if (!std::filesystem::is_directory(status))
        throw Error("cannot write " + quoted(path) + ": " + quoted(directory) +
                    " is not a directory, expected the output's directory");
    if (::access(directory.c_str(), W_OK | X_OK) != 0)
        throw Error("cannot write " + quoted(path) + ": directory " + quoted(directory) +
                    " is not writable: " + std::strerror(errno));
    if (std::filesystem::is_directory(path, error))
        throw Error("cannot write " + quoted(path) + ": it is an existing directory, expected a file path");
}

} // namespace charcoal::io
