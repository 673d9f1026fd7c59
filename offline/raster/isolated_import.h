// offline/raster/isolated_import.h — running the model importer where it cannot take the tool down.
//
// Assimp 5.2.5 crashed (SIGSEGV) on 18 of 200 mutated binary PLY files and looped for ever on 19 of 200
// ASCII ones (zzuf, docs/robustness.md); no setting avoids it. So the import runs in a forked child process with
// an address-space limit (RLIMIT_AS) and a CPU-time limit, and the tool waits for it with a wall-clock
// deadline. The mesh comes back over a pipe (mesh_stream.h). A crash, a hang or an exhausted limit becomes
// a charcoal::Error naming the file; the tool's own memory holds only the mesh that arrived.
//
// fork() without exec: the child runs the code of this process, so no helper executable has to be found,
// and glibc makes malloc safe to use in a child of a multi-threaded process. The child only imports,
// writes to the pipe and leaves with _exit (no atexit handlers, no flushing of the parent's stdio buffers).
#pragma once

#include "offline/raster/mesh.h"

#include <filesystem>
#include <functional>

namespace charcoal::raster {

// The child's address-space budget for `path` when ImportLimits::memoryBytes is 0: 2 GiB plus 16 bytes
// per byte of the file, on top of what the process had mapped before the import. Generous on purpose:
// it is there to stop a runaway import, not to judge an honest one.
uint64_t defaultImportMemory(const std::filesystem::path& path);

// Whether the child's address space is limited in this build: not under AddressSanitizer, whose shadow
// memory alone exceeds any limit (there the deadline bounds the import).
bool importMemoryLimited();

// Runs `import` in a child process under `limits` and returns its mesh (indices checked against the
// vertices). Throws charcoal::Error "cannot read model 'PATH': ..." when the child crashed (naming the
// signal), did not finish in time, ran out of memory, or threw (its message, passed on as it was).
Mesh importIsolated(const std::filesystem::path& path, const std::function<Mesh()>& import,
                    const ImportLimits& limits);

} // namespace charcoal::raster
