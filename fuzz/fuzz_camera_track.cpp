// libFuzzer target: the camera track reader of `charcoal composite --camera-track`
// (offline/exr/camera_track.h). Any text is parsed; a track that is accepted must give a camera with both
// matrices for each frame it lists, and refuse (by charcoal::Error) the frames it does not.
#include "charcoal/error.h"
#include "offline/exr/camera_track.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const exr::CameraTrack track = exr::CameraTrack::parse(text, "fuzz.json");
        if (track.frameCount() == 0) __builtin_trap(); // an empty track is refused
        for (int frame : {-1, 0, 1, 2, 1000, exr::CameraTrack::kSingleFileFrame}) {
            try {
                const exr::CameraMatrices& camera = track.at(frame);
                if (!camera.worldToCamera || !camera.worldToNdc) __builtin_trap();
            } catch (const Error&) {
            }
        }
    } catch (const Error&) {
    }
    return 0;
}
