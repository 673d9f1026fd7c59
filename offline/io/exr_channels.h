// offline/io/exr_channels.h — reading any channels of any OpenEXR file: scanline or tiled, single- or multi-part,
// half, float or uint samples, any compression OpenEXR decodes.
//
// Everything is addressed in the display window: the image a compositor shows, whose size the outputs take.
// Pixel (0, 0) is the display window's top-left corner and rows go down (EXR's increasing y). Pixels of the
// display window outside a part's data window are background and get the caller's fill value; data outside
// the display window (overscan) is ignored. Tiled parts are read at their full-resolution level. Channels of
// every part share the display window of part 0 (the file's), as the OpenEXR multi-part rules require.
//
// Decoding runs on OpenEXR's global thread pool (Imf::setGlobalThreadCount, set by the caller) with up to
// `threads` chunks in flight per file. Deep parts and subsampled channels are refused: the G-buffer contract
// has one flat sample per pixel.
#pragma once

#include <ImfHeader.h>
#include <ImfIO.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace charcoal::io {

// The largest display window side accepted: the same limit as the renderer's output (charcoal render --size).
inline constexpr int kMaxExrSide = 16384;
// Data windows may overscan the display window, but a side beyond this is refused before any allocation.
inline constexpr int kMaxExrDataSide = 65536;
// composite draws the whole display window: beyond 4096x4096 it may be at most 64 times the data window
// the file holds (a 417-byte file with an 8192x8192 display window round one pixel cost 75 s and 7.5 GB).
inline constexpr int64_t kFreeExrDisplayPixels = int64_t(4096) * 4096;
inline constexpr int64_t kMaxExrDisplayOverData = 64;

enum class SampleType { Uint, Half, Float };

size_t sampleBytes(SampleType type);
const char* sampleTypeName(SampleType type); // "uint", "half", "float"

struct ExrChannel {
    std::string name; // the full channel name, e.g. "ViewLayer.Normal.X"
    int part = 0;     // index of the part that holds it
    SampleType type = SampleType::Half;
};

// Where read() puts one channel: a sample of `type` for every pixel of the display window, pixel (x, y) at
// base + x * xStride + y * yStride bytes.
struct ChannelTarget {
    const ExrChannel* channel = nullptr; // one of ExrFile::channels()
    SampleType type = SampleType::Float; // converted by OpenEXR from the file's type
    char* base = nullptr;
    size_t xStride = 0, yStride = 0;
    double fill = 0; // value of the pixels outside the part's data window
};

class ExrFile {
public:
    // Opens the file and reads every part's header. Throws charcoal::Error naming the file when it does not
    // exist, is not an OpenEXR file (no magic number), has a damaged or truncated header, an empty or
    // oversized data window, a display window above kMaxExrSide a side, a deep part, a subsampled channel,
    // or a part whose chunk table is incomplete (pixel data missing): all before any pixel memory exists.
    ExrFile(const std::filesystem::path& path, int threads);
    // An EXR this program wrote into memory (io/exr_memory.h: arrays handed to the Python module), read
    // by the same code; `name` stands for the path in messages. Not prechecked: the header is our own.
    ExrFile(const std::string& name, std::vector<char> bytes, int threads);
    ~ExrFile();
    ExrFile(ExrFile&&) noexcept;
    ExrFile& operator=(ExrFile&&) noexcept;

    const std::filesystem::path& path() const { return path_; }
    int partCount() const;
    const Imf::Header& header(int part) const;
    std::string partName(int part) const; // empty when the part has no name (single-part files)
    // Every channel of every part, part by part, each part's in name order.
    const std::vector<ExrChannel>& channels() const { return channels_; }
    // Display window size: the output image's size.
    int width() const { return width_; }
    int height() const { return height_; }

    // Reads the targets' channels, each part once. Throws charcoal::Error naming the file, the part and the
    // channels when the pixel data is missing or damaged (a truncated file, an unfinished render).
    void read(std::span<const ChannelTarget> targets) const;

private:
    std::filesystem::path path_;
    std::unique_ptr<Imf::IStream> memory_; // the in-memory file's stream, which file_ reads
    std::unique_ptr<Imf::MultiPartInputFile> file_;
    std::vector<ExrChannel> channels_;
    int width_ = 0, height_ = 0;

    void readLayout(); // the display window and the channels of every part, checked
    void readPart(int part, std::span<const ChannelTarget> targets) const;
};

} // namespace charcoal::io
