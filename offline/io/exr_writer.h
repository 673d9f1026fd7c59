// offline/io/exr_writer.h — writing named channels to a single-part scanline OpenEXR file, keeping another file's
// header attributes: how composite outputs carry a shot's metadata (camera, timecode, owner...) along.
#pragma once

#include "offline/io/exr_channels.h"

#include <ImfCompression.h>

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace charcoal::io {

// One channel to write: `sourceType` samples at base + x * xStride + y * yStride bytes for every pixel of
// the image, rows top-down; stored in the file as `fileType` (OpenEXR converts).
struct OutputChannel {
    std::string name;
    SampleType fileType = SampleType::Half;
    SampleType sourceType = SampleType::Float;
    const char* base = nullptr;
    size_t xStride = 0, yStride = 0;
};

// "none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab". Throws charcoal::Error
// listing them when `name` is none.
Imf::Compression parseCompression(const std::string& name);

// A header for a width x height image whose data window is its display window. With `keep`, the display
// window keeps keep's origin and every attribute of keep is copied except those that describe the pixel
// layout (channels, windows, compression, line order, tiles, part type and name, chunk count, version, deep
// sample count) and those named in `drop`.
Imf::Header outputHeader(int width, int height, Imf::Compression compression,
                         const Imf::Header* keep = nullptr, std::span<const std::string> drop = {});

// Writes exactly `path` (wrap in writeAtomically for a temporary file and rename). Throws charcoal::Error
// naming the file when OpenEXR fails (a full disk, a bad channel name).
void writeExr(const std::filesystem::path& path, const Imf::Header& header,
              std::span<const OutputChannel> channels, int threads);
// The same file's bytes, in memory (io/exr_memory.h); `name` stands for the path in messages.
std::vector<char> writeExrToMemory(const std::string& name, const Imf::Header& header,
                                   std::span<const OutputChannel> channels, int threads);

} // namespace charcoal::io
