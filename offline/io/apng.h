// offline/io/apng.h — animated PNG (APNG) files from frames of one size: a preview of a sequence that
// browsers, GitHub and image viewers play, and that any PNG reader shows as its first frame.
//
// Encoded here with zlib (libpng has no APNG writer): each frame's rows filtered with Paeth, deflated at a
// fixed level; grey images whose alpha is opaque everywhere are stored as 8-bit grey, the rest as RGBA. The
// same frames always give the same bytes.
#pragma once

#include "offline/io/png.h"

#include <filesystem>
#include <vector>

namespace charcoal::io {

struct ApngOptions {
    unsigned framesPerSecond = 12; // 1..1000
    unsigned loops = 0;            // 0: forever
};

// Writes exactly `path` (wrap in writeAtomically for a temporary file). Throws charcoal::Error naming the
// path when there are no frames, their sizes differ, or the file cannot be written.
void writeApng(const std::filesystem::path& path, const std::vector<ImageRgba8>& frames,
               const ApngOptions& options);

} // namespace charcoal::io
