// offline/exr/camera_track.h — a shot's camera, frame by frame, for EXRs whose headers carry none
// (`charcoal composite --camera-track FILE`; docs/composite.md, "Camera tracks").
//
// Blender 3.4 writes no camera matrix into its multilayer EXRs, only the camera's name; the Blender add-on
// (tools/blender) writes this file beside the G-buffers instead, and any other pipeline can write it from
// its own camera. Per frame, the two matrices OpenEXR's standard attributes hold, in their conventions:
//
//   {
//     "charcoal_camera_track": 1,
//     "source": "Blender 3.4.1, scene 'Scene', camera 'Camera'",        (optional, for people)
//     "frames": [
//       {"frame": 1, "worldToCamera": [16 numbers], "worldToNDC": [16 numbers]},
//       ...
//     ]
//   }
//
// Matrices row by row, for row vectors (p' = p * M), as ImfStandardAttributes stores them: camera space
// +x right, +y up, +z the view direction; NDC (0, 0) the display window's top-left corner and (1, 1) its
// bottom-right after the divide by w. A frame's matrices win over its file's attributes, as --camera wins
// over worldToCamera. Every value is checked: a missing key, a wrong count, a value that is not a finite
// number, a frame listed twice or a matrix with no inverse is refused with the file, the frame and the key.
#pragma once

#include "offline/exr/surface_position.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace charcoal::exr {

// A track file larger than this is refused before it is read: 64 bytes a number is ample, so it holds
// more than a million frames.
inline constexpr std::uintmax_t kMaxCameraTrackBytes = 256u << 20;

class CameraTrack {
public:
    // Throws charcoal::Error naming the file (and the frame and key) when it cannot be read or is not a
    // valid track.
    static CameraTrack load(const std::filesystem::path& path);
    // The same from text; `source` names it in messages.
    static CameraTrack parse(const std::string& json, const std::string& source);

    // The frame's camera. Throws charcoal::Error naming the track and the frame when it has none. `frame`
    // is the sequence's frame number; a single input file (no frame placeholder) is given
    // kSingleFileFrame, which takes the track's only frame and is refused when it has several.
    const CameraMatrices& at(int frame) const;
    static constexpr int kSingleFileFrame = INT32_MIN;

    const std::string& source() const { return source_; }
    size_t frameCount() const { return frames_.size(); }

private:
    std::string source_; // the file, for messages
    std::map<int, CameraMatrices> frames_;
};

} // namespace charcoal::exr
