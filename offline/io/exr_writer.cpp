#include "offline/io/exr_writer.h"

#include "charcoal/error.h"
#include "offline/io/exr_memory.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <vector>

namespace charcoal::io {
namespace {

struct CompressionName {
    const char* name;
    Imf::Compression compression;
};

constexpr std::array<CompressionName, 10> kCompressions = {{
    {"none", Imf::NO_COMPRESSION},
    {"rle", Imf::RLE_COMPRESSION},
    {"zips", Imf::ZIPS_COMPRESSION},
    {"zip", Imf::ZIP_COMPRESSION},
    {"piz", Imf::PIZ_COMPRESSION},
    {"pxr24", Imf::PXR24_COMPRESSION},
    {"b44", Imf::B44_COMPRESSION},
    {"b44a", Imf::B44A_COMPRESSION},
    {"dwaa", Imf::DWAA_COMPRESSION},
    {"dwab", Imf::DWAB_COMPRESSION},
}};

// Attributes that describe how the pixels are laid out in a file: the new file sets its own.
bool isLayoutAttribute(const std::string& name) {
    static const char* layout[] = {
        "channels", "dataWindow", "displayWindow", "compression", "lineOrder",         "tiles",
        "type",     "name",       "chunkCount",    "version",     "maxSamplesPerPixel"};
    return std::any_of(std::begin(layout), std::end(layout), [&](const char* n) { return name == n; });
}

// Attributes that describe the colour encoding of the input's pixels. The drawing is linear Rec. 709 (the
// OpenEXR default when no chromaticities are given), whatever the input was, so keeping them would
// mislabel it for an ACES or OCIO pipeline.
bool isColourAttribute(const std::string& name) {
    static const char* colour[] = {"chromaticities", "whiteLuminance", "adoptedNeutral", "colorspace",
                                   "oiio:ColorSpace"};
    return std::any_of(std::begin(colour), std::end(colour), [&](const char* n) { return name == n; });
}

Imf::PixelType pixelType(SampleType type) {
    return type == SampleType::Uint ? Imf::UINT : type == SampleType::Half ? Imf::HALF : Imf::FLOAT;
}

} // namespace

Imf::Compression parseCompression(const std::string& name) {
    std::string names;
    for (const CompressionName& c : kCompressions) {
        if (name == c.name) return c.compression;
        names += (names.empty() ? "" : ", ") + std::string(c.name);
    }
    throw Error("--compression '" + name + "': expected one of " + names);
}

Imf::Header outputHeader(int width, int height, Imf::Compression compression, const Imf::Header* keep,
                         std::span<const std::string> drop) {
    Imath::V2i origin = keep ? keep->displayWindow().min : Imath::V2i(0, 0);
    Imath::Box2i window(origin, origin + Imath::V2i(width - 1, height - 1));
    Imf::Header header(window, window, keep ? keep->pixelAspectRatio() : 1.0f,
                       keep ? keep->screenWindowCenter() : Imath::V2f(0, 0),
                       keep ? keep->screenWindowWidth() : 1.0f, Imf::INCREASING_Y, compression);
    if (!keep) return header;
    for (auto it = keep->begin(); it != keep->end(); ++it) {
        const std::string name = it.name();
        if (isLayoutAttribute(name) || isColourAttribute(name) ||
            std::find(drop.begin(), drop.end(), name) != drop.end())
            continue;
        if (name == "pixelAspectRatio" || name == "screenWindowCenter" || name == "screenWindowWidth")
            continue;
        header.insert(name, it.attribute());
    }
    return header;
}

namespace {

// Writes the channels through `open(header)`, which makes the Imf::OutputFile (on a path or a stream).
template <typename Open>
void writeChannels(const Imf::Header& header, std::span<const OutputChannel> channels, const Open& open) {
    {
        Imf::Header withChannels = header;
        Imf::FrameBuffer frameBuffer;
        const Imath::Box2i& window = header.dataWindow();
        const int64_t width = int64_t(window.max.x) - window.min.x + 1;
        const int64_t height = int64_t(window.max.y) - window.min.y + 1;
        // OpenEXR converts types when reading but not when writing: narrow float to half here.
        std::vector<std::vector<half>> narrowed;
        narrowed.reserve(channels.size());
        for (const OutputChannel& channel : channels) {
            withChannels.channels().insert(channel.name, Imf::Channel(pixelType(channel.fileType)));
            if (channel.fileType == channel.sourceType) {
                frameBuffer.insert(channel.name,
                                   Imf::Slice::Make(pixelType(channel.sourceType), channel.base, window.min,
                                                    width, height, channel.xStride, channel.yStride));
                continue;
            }
            if (channel.fileType != SampleType::Half || channel.sourceType != SampleType::Float)
                throw Error("channel '" + channel.name + "': cannot store " +
                            sampleTypeName(channel.sourceType) + " samples as " +
                            sampleTypeName(channel.fileType));
            std::vector<half>& samples = narrowed.emplace_back(size_t(width * height));
            for (int64_t y = 0; y < height; ++y)
                for (int64_t x = 0; x < width; ++x) {
                    float value;
                    std::memcpy(&value,
                                channel.base + size_t(x) * channel.xStride + size_t(y) * channel.yStride,
                                sizeof value);
                    samples[size_t(y * width + x)] = half(value);
                }
            frameBuffer.insert(channel.name,
                               Imf::Slice::Make(Imf::HALF, samples.data(), window.min, width, height,
                                                sizeof(half), sizeof(half) * size_t(width)));
        }
        std::unique_ptr<Imf::OutputFile> file = open(withChannels);
        file->setFrameBuffer(frameBuffer);
        file->writePixels(int(height));
    }
}

} // namespace

void writeExr(const std::filesystem::path& path, const Imf::Header& header,
              std::span<const OutputChannel> channels, int threads) {
    try {
        writeChannels(header, channels, [&](const Imf::Header& withChannels) {
            return std::make_unique<Imf::OutputFile>(path.c_str(), withChannels, std::max(threads, 0));
        });
    } catch (const std::exception& e) {
        throw Error("cannot write EXR '" + path.string() + "': " + e.what());
    }
}

std::vector<char> writeExrToMemory(const std::string& name, const Imf::Header& header,
                                   std::span<const OutputChannel> channels, int threads) {
    MemoryOStream stream(name);
    try {
        writeChannels(header, channels, [&](const Imf::Header& withChannels) {
            return std::make_unique<Imf::OutputFile>(stream, withChannels, std::max(threads, 0));
        });
    } catch (const std::exception& e) {
        throw Error("cannot write EXR '" + name + "' in memory: " + e.what());
    }
    return stream.take();
}

} // namespace charcoal::io
