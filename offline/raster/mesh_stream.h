// offline/raster/mesh_stream.h — how the importer's child process hands its result to the tool: a mesh or an
// error message, written to a pipe and read back with a deadline.
//
// The reader trusts nothing it reads (the child may have been corrupted by the file it parsed): sizes are
// checked against the bytes that really arrive (buffers grow as data comes, never from a header's claim),
// every index must name a vertex, and the stream must end with its trailer.
#pragma once

#include "offline/raster/mesh.h"

#include <chrono>
#include <cstdint>
#include <string>

namespace charcoal::raster {

// Child side. Return false when the pipe is gone (the parent gave up).
bool writeMeshResult(int fd, const Mesh& mesh);
bool writeErrorResult(int fd, const std::string& message);
bool writeOutOfMemoryResult(int fd);

struct StreamResult {
    enum class Kind {
        Mesh,        // mesh holds the result
        Error,       // the importer refused the file: message says why
        OutOfMemory, // the importer hit the memory limit
        Timeout,     // the deadline passed before the stream ended
        Incomplete,  // the stream ended early (the child died)
        Malformed,   // the stream is not one the child writes: message says what was wrong
    };
    Kind kind = Kind::Incomplete;
    Mesh mesh;
    std::string message;
};

// Parent side: reads one result from `fd` until `deadline`. Never throws on what it reads.
StreamResult readMeshResult(int fd, std::chrono::steady_clock::time_point deadline);

} // namespace charcoal::raster
