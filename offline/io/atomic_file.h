// offline/io/atomic_file.h — writing outputs so that no reader and no failed run ever sees or leaves half a file.
#pragma once

#include <filesystem>
#include <functional>

namespace charcoal::io {

// Writes an output so that readers never see a partial file and a failed run never clobbers an existing one:
// write(tempPath) is called with a temporary path in the same directory; on success the temp file is
// fsync'ed and renamed over `path`; on any exception the temp file is removed and the exception propagates.
//
// The temporary file is ".<name>.tmp-<pid>-<n>" beside `path`: hidden, unique within the process (n counts
// up) and across processes (pid), and never ending in the real extension, so nothing mistakes it for a
// finished output. It is created empty (exclusively, so a stale one is never reused) before write() runs;
// write() may truncate or replace it. Throws charcoal::Error when the temporary file cannot be created,
// synced or renamed.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tempPath)>& write);

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary files writeAtomically() is writing at that moment,
// then end the process by the same signal: a run killed by Ctrl-C or by a farm scheduler leaves neither a
// partial output nor a stray temporary file. For programs (the command line), not for the library: it
// installs process-wide handlers. A signal the process already ignores stays ignored.
void removeTemporariesOnSignal();

// Throws charcoal::Error naming the directory when the output's directory does not exist, is not a
// directory, or is not writable — so tools can fail before doing expensive work. Also throws when `path`
// itself is an existing directory.
void checkOutputWritable(const std::filesystem::path& path);

} // namespace charcoal::io
