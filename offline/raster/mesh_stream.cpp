#include "offline/raster/mesh_stream.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include <poll.h>
#include <unistd.h>

namespace charcoal::raster {
namespace {

constexpr char kMagic[4] = {'C', 'M', 'S', '1'};
constexpr char kTrailer[4] = {'E', 'N', 'D', '1'};
enum Tag : uint8_t { kTagMesh = 1, kTagError = 2, kTagOutOfMemory = 3 };
constexpr uint32_t kMaxMessageBytes = 64 * 1024;

bool writeAll(int fd, const void* data, size_t size) {
    const char* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t written = ::write(fd, bytes, size);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0) return false;
        bytes += written;
        size -= size_t(written);
    }
    return true;
}

bool writeHeader(int fd, Tag tag) {
    return writeAll(fd, kMagic, sizeof kMagic) && writeAll(fd, &tag, 1);
}

// Reads with a deadline: poll before every read, so a child that stops writing cannot block the tool.
class DeadlineReader {
public:
    enum class Status { Ok, End, Timeout };
    DeadlineReader(int fd, std::chrono::steady_clock::time_point deadline) : fd_(fd), deadline_(deadline) {}

    Status read(void* data, size_t size) {
        char* bytes = static_cast<char*>(data);
        while (size > 0) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline_ - std::chrono::steady_clock::now());
            if (left.count() <= 0) return Status::Timeout;
            pollfd p{fd_, POLLIN, 0};
            const int ready = ::poll(&p, 1, int(std::min<int64_t>(left.count() + 1, 1 << 30)));
            if (ready < 0 && errno == EINTR) continue;
            if (ready < 0) return Status::End;
            if (ready == 0) continue; // the loop's check reports the timeout
            const ssize_t got = ::read(fd_, bytes, size);
            if (got < 0 && (errno == EINTR || errno == EAGAIN)) continue;
            if (got <= 0) return Status::End;
            bytes += got;
            size -= size_t(got);
        }
        return Status::Ok;
    }

    // Appends `count` elements to `out` in slices of at most 1 MiB, so memory follows the bytes that came.
    template <class T> Status readArray(std::vector<T>& out, uint64_t count) {
        const uint64_t slice = std::max<uint64_t>(1, (1u << 20) / sizeof(T));
        while (count > 0) {
            const size_t now = size_t(std::min(count, slice));
            const size_t before = out.size();
            out.resize(before + now);
            if (Status status = read(out.data() + before, now * sizeof(T)); status != Status::Ok)
                return status;
            count -= now;
        }
        return Status::Ok;
    }

private:
    int fd_;
    std::chrono::steady_clock::time_point deadline_;
};

StreamResult ended(DeadlineReader::Status status) {
    StreamResult result;
    result.kind = status == DeadlineReader::Status::Timeout ? StreamResult::Kind::Timeout
                                                            : StreamResult::Kind::Incomplete;
    return result;
}

StreamResult malformed(const std::string& what) {
    StreamResult result;
    result.kind = StreamResult::Kind::Malformed;
    result.message = what;
    return result;
}

StreamResult readMesh(DeadlineReader& reader) {
    using Status = DeadlineReader::Status;
    uint64_t counts[2] = {};
    uint8_t artistUvs = 0;
    if (Status s = reader.read(counts, sizeof counts); s != Status::Ok) return ended(s);
    if (Status s = reader.read(&artistUvs, 1); s != Status::Ok) return ended(s);
    const uint64_t vertexCount = counts[0], indexCount = counts[1];
    // Every vertex is used by a triangle, so there are never more vertices than indices.
    if (indexCount % 3 != 0 || vertexCount > indexCount || vertexCount > UINT32_MAX || artistUvs > 1)
        return malformed("inconsistent mesh sizes");
    StreamResult result;
    result.mesh.hasArtistUvs = artistUvs == 1;
    if (Status s = reader.readArray(result.mesh.vertices, vertexCount); s != Status::Ok) return ended(s);
    if (Status s = reader.readArray(result.mesh.indices, indexCount); s != Status::Ok) return ended(s);
    char trailer[4] = {};
    if (Status s = reader.read(trailer, sizeof trailer); s != Status::Ok) return ended(s);
    if (std::memcmp(trailer, kTrailer, 4) != 0) return malformed("no trailer after the mesh");
    for (uint32_t index : result.mesh.indices)
        if (index >= vertexCount) return malformed("a triangle names a vertex the mesh does not have");
    result.kind = StreamResult::Kind::Mesh;
    return result;
}

StreamResult readError(DeadlineReader& reader) {
    using Status = DeadlineReader::Status;
    uint32_t length = 0;
    if (Status s = reader.read(&length, sizeof length); s != Status::Ok) return ended(s);
    if (length > kMaxMessageBytes) return malformed("an oversized error message");
    StreamResult result;
    result.message.resize(length);
    if (Status s = reader.read(result.message.data(), length); s != Status::Ok) return ended(s);
    result.kind = StreamResult::Kind::Error;
    return result;
}

} // namespace

bool writeMeshResult(int fd, const Mesh& mesh) {
    const uint64_t counts[2] = {mesh.vertices.size(), mesh.indices.size()};
    const uint8_t artistUvs = mesh.hasArtistUvs ? 1 : 0;
    return writeHeader(fd, kTagMesh) && writeAll(fd, counts, sizeof counts) && writeAll(fd, &artistUvs, 1) &&
           writeAll(fd, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex)) &&
           writeAll(fd, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t)) &&
           writeAll(fd, kTrailer, sizeof kTrailer);
}

bool writeErrorResult(int fd, const std::string& message) {
    const uint32_t length = uint32_t(std::min<size_t>(message.size(), kMaxMessageBytes));
    return writeHeader(fd, kTagError) && writeAll(fd, &length, sizeof length) &&
           writeAll(fd, message.data(), length);
}

bool writeOutOfMemoryResult(int fd) {
    return writeHeader(fd, kTagOutOfMemory);
}

StreamResult readMeshResult(int fd, std::chrono::steady_clock::time_point deadline) {
    using Status = DeadlineReader::Status;
    DeadlineReader reader(fd, deadline);
    char magic[4] = {};
    uint8_t tag = 0;
    if (Status s = reader.read(magic, sizeof magic); s != Status::Ok) return ended(s);
    if (std::memcmp(magic, kMagic, 4) != 0) return malformed("no magic number");
    if (Status s = reader.read(&tag, 1); s != Status::Ok) return ended(s);
    switch (tag) {
    case kTagMesh:
        return readMesh(reader);
    case kTagError:
        return readError(reader);
    case kTagOutOfMemory: {
        StreamResult result;
        result.kind = StreamResult::Kind::OutOfMemory;
        return result;
    }
    default:
        return malformed("an unknown result tag");
    }
}

} // namespace charcoal::raster
