#include "offline/io/apng.h"

#include "charcoal/error.h"

#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace charcoal::io {
namespace {

using Bytes = std::vector<uint8_t>;

void put32(Bytes& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(uint8_t(v >> shift));
}

void put16(Bytes& out, uint16_t v) {
    out.push_back(uint8_t(v >> 8));
    out.push_back(uint8_t(v));
}

// One chunk: length, type, data, CRC of type and data.
void chunk(Bytes& out, const char type[4], const Bytes& data) {
    put32(out, uint32_t(data.size()));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32(out, uint32_t(crc32(0, out.data() + start, uInt(out.size() - start))));
}

bool allGrey(const std::vector<ImageRgba8>& frames) {
    for (const ImageRgba8& frame : frames)
        for (size_t i = 0; i < frame.pixels.size(); i += 4)
            if (frame.pixels[i] != frame.pixels[i + 1] || frame.pixels[i] != frame.pixels[i + 2] ||
                frame.pixels[i + 3] != 255)
                return false;
    return true;
}

uint8_t paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// The frame's scanlines, each a Paeth filter byte and its filtered samples, deflated.
Bytes compressedImage(const ImageRgba8& frame, bool grey, const std::string& where) {
    const size_t channels = grey ? 1 : 4, stride = size_t(frame.width) * channels;
    Bytes raw;
    raw.reserve((stride + 1) * frame.height);
    Bytes previous(stride, 0), line(stride);
    for (uint32_t y = 0; y < frame.height; ++y) {
        const uint8_t* row = &frame.pixels[size_t(y) * frame.width * 4];
        for (uint32_t x = 0; x < frame.width; ++x)
            for (size_t c = 0; c < channels; ++c)
                line[x * channels + c] = row[x * 4 + c];
        raw.push_back(4); // Paeth
        for (size_t i = 0; i < stride; ++i) {
            const int left = i >= channels ? line[i - channels] : 0;
            const int upLeft = i >= channels ? previous[i - channels] : 0;
            raw.push_back(uint8_t(line[i] - paeth(left, previous[i], upLeft)));
        }
        previous.swap(line);
    }
    uLongf size = compressBound(uLong(raw.size()));
    Bytes out(size);
    if (compress2(out.data(), &size, raw.data(), uLong(raw.size()), 6) != Z_OK)
        throw Error("cannot write animation " + where + ": zlib could not compress a frame");
    out.resize(size);
    return out;
}

} // namespace

FrameDelay frameDelay(double framesPerSecond) {
    if (!(framesPerSecond >= 1 && framesPerSecond <= 1000))
        throw Error("an animation at " + std::to_string(framesPerSecond) +
                    " frames per second: expected 1 to 1000");
    // The convergents h/k of the continued fraction of x = 1 / fps, simplest first; the first within a
    // float's precision of x is the fraction meant (a rate typed as 23.976 is 2997/125 exactly), and the
    // last with 16-bit terms the nearest one there is.
    const double x = 1.0 / framesPerSecond;
    uint64_t h0 = 0, h1 = 1, k0 = 1, k1 = 0; // the two convergents before the first: 0/1 and 1/0
    double rest = x;
    FrameDelay best{1, uint16_t(std::lround(framesPerSecond))};
    for (int term = 0; term < 64; ++term) {
        const double a = std::floor(rest);
        const uint64_t h = uint64_t(a) * h1 + h0, k = uint64_t(a) * k1 + k0;
        if (h > 65535 || k > 65535) break;
        h0 = h1, h1 = h, k0 = k1, k1 = k;
        if (h > 0) best = {uint16_t(h), uint16_t(k)};
        if (h > 0 && std::abs(double(h) / double(k) - x) <= 1e-7 * x) break;
        const double fraction = rest - a;
        if (fraction <= 0) break;
        rest = 1.0 / fraction;
    }
    return best;
}

void writeApng(const std::filesystem::path& path, const std::vector<ImageRgba8>& frames,
               const ApngOptions& options) {
    std::string where = "'"; // appended: GCC 12 warns falsely (-Wrestrict) about "'" + string
    where += path.string();
    where += "'";
    if (frames.empty()) throw Error("cannot write animation " + where + ": no frames");
    if (!(options.framesPerSecond >= 1 && options.framesPerSecond <= 1000))
        throw Error("cannot write animation " + where + ": " + std::to_string(options.framesPerSecond) +
                    " frames per second, expected 1 to 1000");
    const FrameDelay delay = frameDelay(options.framesPerSecond);
    const uint32_t width = frames[0].width, height = frames[0].height;
    for (size_t i = 0; i < frames.size(); ++i)
        if (frames[i].width != width || frames[i].height != height ||
            frames[i].pixels.size() != size_t(width) * height * 4 || width == 0 || height == 0)
            throw Error("cannot write animation " + where + ": frame " + std::to_string(i + 1) + " is " +
                        std::to_string(frames[i].width) + "x" + std::to_string(frames[i].height) +
                        ", frame 1 " + std::to_string(width) + "x" + std::to_string(height) +
                        ": every frame must have one size");
    const bool grey = allGrey(frames);

    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes header;
    put32(header, width);
    put32(header, height);
    header.insert(header.end(), {8, uint8_t(grey ? 0 : 6), 0, 0, 0}); // 8 bits, grey or RGBA, no interlace
    chunk(out, "IHDR", header);
    chunk(out, "sRGB", {0}); // the frames are sRGB-encoded, as every PNG this project writes
    Bytes control;
    put32(control, uint32_t(frames.size()));
    put32(control, options.loops);
    chunk(out, "acTL", control);
    uint32_t sequence = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
        Bytes frameControl;
        put32(frameControl, sequence++);
        put32(frameControl, width);
        put32(frameControl, height);
        put32(frameControl, 0);               // x offset
        put32(frameControl, 0);               // y offset
        put16(frameControl, delay.numerator); // delay: numerator / denominator seconds
        put16(frameControl, delay.denominator);
        frameControl.insert(frameControl.end(),
                            {0, 0}); // dispose: none; blend: source (every pixel replaced)
        chunk(out, "fcTL", frameControl);
        Bytes image = compressedImage(frames[i], grey, where);
        if (i == 0) {
            chunk(out, "IDAT", image); // the first frame is the default image every PNG reader shows
        } else {
            Bytes data;
            put32(data, sequence++);
            data.insert(data.end(), image.begin(), image.end());
            chunk(out, "fdAT", data);
        }
    }
    chunk(out, "IEND", {});

    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
    if (!file) throw Error("cannot write animation " + where + ": " + std::strerror(errno));
    if (std::fwrite(out.data(), 1, out.size(), file.get()) != out.size() || std::fflush(file.get()) != 0)
        throw Error("cannot write animation " + where + ": " + std::strerror(errno));
    if (std::fclose(file.release()) != 0)
        throw Error("cannot write animation " + where + ": " + std::strerror(errno));
}

} // namespace charcoal::io
