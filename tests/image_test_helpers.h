// Small images with known contents for the charcoal diff, FLIP and heat-map tests, in memory and on disk.
#pragma once

#include "offline/imagediff/image.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace charcoal::testing {

// An in-memory image; `value(x, y, c)` gives every sample.
imagediff::Image makeImage(uint32_t width, uint32_t height, std::vector<std::string> channels,
                           const std::function<float(uint32_t, uint32_t, size_t)>& value,
                           imagediff::Encoding encoding = imagediff::Encoding::Srgb);

// A uniform sRGB image.
imagediff::Image uniformRgb(uint32_t width, uint32_t height, float r, float g, float b);

// 8-bit PNGs: RGBA through io::writePng; RGB and gray through libpng's simplified writer.
using Pixel8 = std::array<uint8_t, 4>;
void writeRgba8(const std::filesystem::path& path, uint32_t width, uint32_t height,
                const std::function<Pixel8(uint32_t, uint32_t)>& pixel);
void writeRgb8(const std::filesystem::path& path, uint32_t width, uint32_t height,
               const std::function<Pixel8(uint32_t, uint32_t)>& pixel);
void writeGray8(const std::filesystem::path& path, uint32_t width, uint32_t height,
                const std::function<uint8_t(uint32_t, uint32_t)>& value);

// A blank 1-bit grey PNG at deflate's best compression: a valid file of a few KB whose pixels decode to a
// thousand times more (a decompression bomb, docs/robustness.md).
void writeBlankBilevel(const std::filesystem::path& path, uint32_t width, uint32_t height);

// An OpenEXR file with the given channels, as half or float samples.
void writeExr(const std::filesystem::path& path, uint32_t width, uint32_t height,
              const std::vector<std::string>& channels, bool halfFloat,
              const std::function<float(uint32_t, uint32_t, size_t)>& value);

// A deterministic 8-bit test pattern that uses the whole range.
Pixel8 patternPixel(uint32_t x, uint32_t y);

} // namespace charcoal::testing
