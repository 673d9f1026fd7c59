// offline/io/exr_precheck.h — an OpenEXR file checked against its own size before anything allocates for it.
//
// OpenEXR's C++ library believes the sizes a header states: fuzzing found a 2 KB file whose string
// attribute made it allocate 1.8 GB while reading the header, and a chunk table can claim chunks the file
// does not hold. So every reader first opens the file with OpenEXR's core library, which parses headers
// against the file's size, and walks each flat part's chunk table: every chunk must lie inside the file
// and none may overlap another, and a chunk table's own size must fit in the file. Deep parts are not
// walked (the readers refuse them).
#pragma once

#include <cstdint>
#include <filesystem>

namespace charcoal::io {

struct ExrLimits {
    int64_t maxDisplaySide = 0; // of part 0's display window, the file's
    int64_t maxDataSide = 0;    // of every part's data window
    // For a reader that works at the display window's size (composite): a display window larger than
    // `freeDisplayPixels` may be at most `maxDisplayOverData` times part 0's data window, which is all the
    // file holds (the rest is blank paper, at the display window's cost). 0: no such bound.
    int64_t freeDisplayPixels = 0, maxDisplayOverData = 0;
};

// Throws charcoal::Error naming the file when the headers are damaged, a window exceeds `limits`, or a
// chunk is missing, outside the file or overlaps another (a truncated file or an unfinished render).
void precheckExr(const std::filesystem::path& path, const ExrLimits& limits);

} // namespace charcoal::io
