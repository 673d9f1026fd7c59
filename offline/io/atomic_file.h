// offline/io/atomic_file.h — writing outputs so that no reader and no failed run ever sees or leaves half a file.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

namespace charcoal::io {

// Writes an output so that readers never see a partial file and a failed run never clobbers an existing one:
// write(tempPath) is called with a temporary path in the same directory; on success the temp file is
// fsync'ed and renamed over `path`; on any exception the temp file is removed and the exception propagates.
//
// The temporary file is ".<name>.tmp-<pid>-<n>" beside `path`: hidden, unique within the process (n counts
// up) and across processes (pid), and never ending in the real extension, so nothing mistakes it for a
// finished output. It is created empty (exclusively, so a stale one is never reused) before write() runs;
// write() may truncate or replace it. Throws charcoal::Error when the temporary file cannot be created,
// synced or renamed; a charcoal::Error from write() is passed on with the temporary path replaced by
// `path`, so messages name the file the user asked for.
//
// A symlink at `path` is written through: the temporary is made beside the file the link leads to and
// renamed over that file, so the link stays a link (to the new output). An existing FIFO, device or
// socket at `path` (or where its links lead) is refused by name: the rename would replace it by a file.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tempPath)>& write);

struct AtomicWrite {
    std::filesystem::path path;
    std::function<void(const std::filesystem::path& tempPath)> write;
};

// All or nothing for several outputs: every file is written and synced to its temporary first, and only
// then are they renamed into place, so a failed write (a full disk) leaves none of them. Only a failing
// rename, after all writes succeeded, could leave the earlier ones renamed.
void writeAllAtomically(const std::vector<AtomicWrite>& writes);

// Removes the temporaries writeAtomically() would create for `outputs` (".NAME.tmp-PID-N" beside each)
// whose process is gone: what a killed run leaves, found again by a resumed one. A temporary whose PID is
// alive belongs to a run still writing it (or to a process that reused the PID) and is kept. Returns how
// many were removed.
size_t removeStaleTemporaries(const std::vector<std::filesystem::path>& outputs);

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary files writeAtomically() is writing at that moment,
// then end the process by the same signal: a run killed by Ctrl-C or by a farm scheduler leaves neither a
// partial output nor a stray temporary file. For programs (the command line), not for the library: it
// installs process-wide handlers. A signal the process already ignores stays ignored.
void removeTemporariesOnSignal();

// Whether two paths name one file however they are spelled: relative or absolute, through symlinks or
// hard links; for paths that do not exist yet, by their canonical form.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws charcoal::Error "output 'O' would overwrite its own input 'I'" when `output` is one of `inputs`
// (sameFile): every command checks this before it writes anything.
void checkNotAnInput(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

// Throws charcoal::Error naming the directory when the output's directory does not exist, is not a
// directory, or is not writable — so tools can fail before doing expensive work. Also throws when `path`
// itself is an existing directory, or a FIFO, device or socket (through its links, as writeAtomically).
void checkOutputWritable(const std::filesystem::path& path);

} // namespace charcoal::io
