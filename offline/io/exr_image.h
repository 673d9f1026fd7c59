// Linear RGBA images in OpenEXR files: what the charcoal pass writes for compositing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace charcoal::io {

struct ImageRgbaFloat {
    uint32_t width = 0, height = 0;
    std::vector<float> pixels; // linear RGBA, rows top-down, width * height * 4 values
};

// Writes R, G, B, A as half floats, ZIP compression, display window = data window. Throws charcoal::Error
// naming the file on failure.
void writeExrRgba(const std::filesystem::path& path, const ImageRgbaFloat& image);

// Reads R, G, B, A (missing channels: 0, alpha 1). Throws charcoal::Error naming the file on failure.
ImageRgbaFloat readExrRgba(const std::filesystem::path& path);

} // namespace charcoal::io
