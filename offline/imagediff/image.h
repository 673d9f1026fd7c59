// offline/imagediff/image.h — the images `charcoal diff` compares: PNG (8/16-bit) or OpenEXR (half/float/uint)
// loaded into one float representation that keeps the file's channel names.
//
// Values are what the file stores, scaled to [0, 1] for PNG (v / (2^depth - 1), no gamma conversion) and
// as-is for EXR: the same numbers OpenImageIO's idiff compares, so both tools agree. Colour channels are
// held associated (premultiplied) by alpha, which is what EXR stores and what OpenImageIO makes of a PNG
// with alpha (on the file's integers: floor(v * a / max)): colour hidden under zero alpha is not a
// difference, a change of alpha is. (OpenImageIO applies a gamma to alpha for PNGs that carry a gAMA
// chunk without an sRGB one; charcoal diff does not.)
#pragma once

#include "charcoal/error.h"
#include "offline/io/png.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace charcoal::imagediff {

// PNG samples are display-referred (sRGB); EXR samples are scene-linear.
enum class Encoding { Srgb, Linear };

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<std::string> channels; // in comparison order, e.g. {"R","G","B","A"} or {"Y"}
    std::vector<float> pixels;         // interleaved, rows top-down, width * height * channels.size() values
    Encoding encoding = Encoding::Srgb;
    std::string format; // for messages: "8-bit PNG", "half EXR", ...

    size_t channelCount() const { return channels.size(); }
    int channelIndex(const std::string& name) const; // -1 when absent
    float at(uint32_t x, uint32_t y, size_t channel) const {
        return pixels[(size_t(y) * width + x) * channels.size() + channel];
    }
};

// The most one image may take once decoded (4 bytes per compared channel and pixel): 16384x16384 RGBA.
// EXR sides are limited to io::kMaxExrSide, as in composite; PNGs to 2^28 pixels (io/png.h).
inline constexpr uint64_t kMaxImageBytes = uint64_t(4) << 30;

// Loads a .png or .exr (chosen by content, not extension). `channels` selects and orders channels by
// name (EXR: any names, e.g. "ViewLayer.Combined.R"; PNG: R, G, B, A, or Y for gray). Empty: R, G, B, A
// where present (else every channel of an EXR, in file order; gray PNGs give Y and A).
// Throws charcoal::Error naming the file when it cannot be read, is neither PNG nor EXR, or lacks a
// requested channel (listing the channels it has). An EXR is refused before its pixels are allocated when
// its data window or the compared channels exceed the limits above, or its chunk table is incomplete; only
// the compared channels are read.
Image loadImage(const std::filesystem::path& path, const std::vector<std::string>& channels = {});

// "1920x1080" and "R,G,B,A": how messages name an image's shape.
// RGBA samples of 8 or 16 bits (8-bit ones held as v * 257, as io::readPng16 gives them) as a PNG of that
// layout reads: gray (R alone), with or without alpha, colour associated by alpha on the integers. How
// loadPng reads a PNG, and how the Python module's diff reads an integer array.
Image imageFromIntegers(const io::ImageRgba16& rgba, int bitDepth, bool gray, bool alpha, std::string format);
std::string sizeText(const Image& image);
std::string channelsText(const Image& image);

// Throws ImagesNotComparable, naming both files with their sizes (or channels, or encodings), unless the
// two images have the same size, the same channel names in the same order and the same encoding.
class ImagesNotComparable : public Error {
public:
    using Error::Error;
};
void checkComparable(const Image& actual, const std::filesystem::path& actualPath, const Image& golden,
                     const std::filesystem::path& goldenPath);

// "R,G,B" -> {"R","G","B"}; empty text gives an empty list. Throws charcoal::Error on an empty name.
std::vector<std::string> parseChannelList(const std::string& text);

} // namespace charcoal::imagediff
