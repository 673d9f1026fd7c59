// offline/io/apng.h — animated PNG (APNG) files from frames of one size: a preview of a sequence that
// browsers, GitHub and image viewers play, and that any PNG reader shows as its first frame.
//
// Encoded here with zlib (libpng has no APNG writer): each frame's rows filtered with Paeth, deflated at a
// fixed level; grey images whose alpha is opaque everywhere are stored as 8-bit grey, the rest as RGBA. The
// same frames always give the same bytes.
#pragma once

#include "offline/io/png.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace charcoal::io {

struct ApngOptions {
    double framesPerSecond = 12; // 1..1000, whole or not (23.976, 29.97)
    unsigned loops = 0;          // 0: forever
};

// A frame's display time as APNG stores it, numerator / denominator seconds, each 1..65535.
struct FrameDelay {
    uint16_t numerator = 1, denominator = 12;
    friend bool operator==(const FrameDelay&, const FrameDelay&) = default;
};

// The delay of `framesPerSecond` (1..1000): the simplest fraction within a float's precision of
// 1 / framesPerSecond, so whole rates are 1/N s and the video rates as typed are exact (23.976: 125/2997 s,
// 29.97: 100/2997 s), else the nearest fraction of 16-bit terms. Throws charcoal::Error out of range.
FrameDelay frameDelay(double framesPerSecond);

// Writes exactly `path` (wrap in writeAtomically for a temporary file). Throws charcoal::Error naming the
// path when there are no frames, their sizes differ, or the file cannot be written.
void writeApng(const std::filesystem::path& path, const std::vector<ImageRgba8>& frames,
               const ApngOptions& options);

} // namespace charcoal::io
