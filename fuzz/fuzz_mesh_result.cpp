// libFuzzer target: the parent's reader of the importer child's result (offline/raster/mesh_stream.h). The
// child parsed an untrusted file, so whatever it sends is untrusted too: any bytes must end in a checked
// mesh or a refusal, with memory that follows the bytes that arrived.
#include "offline/raster/mesh_stream.h"

#include <cstdint>
#include <cstdlib>

#include <sys/mman.h>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal::raster;
    const int fd = ::memfd_create("mesh-result", MFD_CLOEXEC);
    if (fd < 0 || ::write(fd, data, size) != ssize_t(size)) std::abort();
    ::lseek(fd, 0, SEEK_SET);
    const StreamResult result =
        readMeshResult(fd, std::chrono::steady_clock::now() + std::chrono::seconds(5));
    ::close(fd);
    if (result.kind == StreamResult::Kind::Mesh)
        for (uint32_t index : result.mesh.indices)
            if (index >= result.mesh.vertices.size()) __builtin_trap(); // the reader promised this
    return 0;
}
