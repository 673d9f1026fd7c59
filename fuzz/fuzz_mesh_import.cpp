// libFuzzer target: the mesh-import boundary (offline/raster loadMesh). The first byte picks the format by
// file extension, the rest is the file. assimp runs in loadMesh's child process, so assimp's own crashes and
// hangs must come back as charcoal::Error; anything that takes this process down is a finding. The child's
// coverage does not reach libFuzzer (it lives in another process): this target guards the boundary and
// the parent's side of it, not assimp.
#include "input_file.h"

#include "charcoal/error.h"
#include "offline/raster/mesh.h"

#include <chrono>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal;
    if (size == 0) return 0;
    static const char* const extensions[] = {"ply", "obj", "stl", "off"};
    const std::filesystem::path path =
        fuzz::writeNamedFile(std::string("model.") + extensions[data[0] % 4], data + 1, size - 1);
    try {
        // A short deadline: ASCII PLY files that make assimp loop would otherwise cost 10 s each.
        raster::loadMesh(path, raster::UpAxis::Y, {std::chrono::milliseconds(1000), 0});
    } catch (const Error&) {
    }
    return 0;
}
