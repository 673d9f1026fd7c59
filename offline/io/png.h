// offline/io/png.h — reading and writing PNG images with libpng.
//
// Writers store exactly the samples given, as 8- or 16-bit RGBA, non-interlaced, with an sRGB chunk
// (perceptual intent) and the gAMA/cHRM chunks the PNG specification recommends alongside it, unless the
// image says its samples are not sRGB (a display's code values from OpenColorIO). They write no
// time chunk and use fixed zlib settings, so the same image always gives the same bytes. Readers convert any
// PNG (gray, palette, 1 to 16 bits, with or without alpha or tRNS, interlaced or not) to RGBA with opaque
// alpha where the file has none; samples are not gamma-converted. Every failure throws charcoal::Error
// naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace charcoal::io {

struct ImageRgba8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> pixels; // RGBA8 rows top-down, width * height * 4 values
    bool srgb = true;            // false: no colour chunks (only the writer knows what the samples mean)
};

struct ImageRgba16 {
    uint32_t width = 0, height = 0;
    std::vector<uint16_t> pixels; // RGBA16 rows top-down, host byte order, width * height * 4 values
    bool srgb = true;             // as ImageRgba8's
};

// Write exactly `path` (no temporary file: wrap in writeAtomically for that). The image must be 1 to 2^20
// pixels a side and hold exactly width * height * 4 samples.
void writePng(const std::filesystem::path& path, const ImageRgba8& image);
void writePng16(const std::filesystem::path& path, const ImageRgba16& image);

// 16-bit files are rounded to 8 bits; images above 2^28 pixels are refused rather than allocated.
ImageRgba8 readPng(const std::filesystem::path& path);
// Files under 16 bits are scaled exactly (v * 65535 / (2^depth - 1)).
ImageRgba16 readPng16(const std::filesystem::path& path);

} // namespace charcoal::io
