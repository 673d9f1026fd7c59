#include "offline/imagediff/image.h"

#include "charcoal/error.h"
#include "offline/io/exr_channels.h"
#include "offline/io/exr_precheck.h"
#include "offline/io/png.h"
#include "offline/io/quoted.h"
#include "offline/io/regular_file.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

namespace charcoal::imagediff {

namespace {

using io::quoted;

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names)
        text += (text.empty() ? "" : ",") + name;
    return text;
}

enum class FileType { Png, Exr, Unknown };

FileType sniff(const std::filesystem::path& path) {
    io::requireRegularFile(path, "image " + quoted(path), "a PNG or an OpenEXR image");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open " + quoted(path) + ": " + std::strerror(errno));
    std::array<unsigned char, 8> magic{};
    in.read(reinterpret_cast<char*>(magic.data()), magic.size());
    if (in.gcount() == 8 && png_sig_cmp(magic.data(), 0, 8) == 0) return FileType::Png;
    if (in.gcount() >= 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01)
        return FileType::Exr;
    return FileType::Unknown;
}

struct PngLayout {
    int colorType = 0;
    int bitDepth = 0;
    bool transparency = false; // a tRNS chunk: the reader gives it as an alpha channel
};

extern "C" void onLayoutError(png_structp png, png_const_charp) {
    longjmp(png_jmpbuf(png), 1);
}
extern "C" void onLayoutWarning(png_structp, png_const_charp) {
}

// Reads only the header: io::readPng16 gives every PNG as RGBA, and the comparison needs to know which of
// those channels the file really has (a gray file must not compare equal to an RGB one by accident).
bool readPngLayout(std::FILE* file, PngLayout* layout) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, onLayoutError, onLayoutWarning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        return false;
    }
    png_init_io(png, file);
    png_read_info(png, info);
    layout->colorType = png_get_color_type(png, info);
    layout->bitDepth = png_get_bit_depth(png, info);
    layout->transparency = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

Image loadPng(const std::filesystem::path& path) {
    PngLayout layout;
    {
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
        if (!file || !readPngLayout(file.get(), &layout)) throw Error("cannot read PNG " + quoted(path));
    }
    io::ImageRgba16 rgba = io::readPng16(path); // throws naming the file on a corrupt body
    const int bitDepth = layout.colorType == PNG_COLOR_TYPE_PALETTE ? 8 : layout.bitDepth;
    return imageFromIntegers(rgba, layout.bitDepth == 16 ? 16 : 8, !(layout.colorType & PNG_COLOR_MASK_COLOR),
                             (layout.colorType & PNG_COLOR_MASK_ALPHA) || layout.transparency,
                             std::to_string(bitDepth) + "-bit PNG");
}

const char* pixelTypeName(Imf::PixelType type) {
    switch (type) {
    case Imf::HALF:
        return "half";
    case Imf::FLOAT:
        return "float";
    case Imf::UINT:
        return "uint";
    default:
        return "unknown";
    }
}

// R,G,B(,A) where present, else Y(,A), else every channel in file order.
std::vector<std::string> defaultChannels(const std::vector<std::string>& names) {
    auto has = [&](const char* name) { return std::find(names.begin(), names.end(), name) != names.end(); };
    std::vector<std::string> chosen;
    if (has("R") && has("G") && has("B"))
        chosen = {"R", "G", "B"};
    else if (has("Y"))
        chosen = {"Y"};
    else
        return names;
    if (has("A")) chosen.push_back("A");
    return chosen;
}

// Reads only the channels compared, and only after the header has been checked against the limits and the
// chunk table found complete: a few kilobytes of header must not cost gigabytes.
Image loadExr(const std::filesystem::path& path, const std::vector<std::string>& wanted) {
    // The compared image is the data window: limited as composite limits its output; the display window
    // is never allocated here.
    io::precheckExr(path, {std::numeric_limits<int32_t>::max(), io::kMaxExrSide});
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        const Imath::Box2i window = header.dataWindow();
        const int64_t width = int64_t(window.max.x) - window.min.x + 1;
        const int64_t height = int64_t(window.max.y) - window.min.y + 1;
        if (width <= 0 || height <= 0) throw Error(quoted(path) + " has no pixels");
        Image image;
        image.width = uint32_t(width);
        image.height = uint32_t(height);
        image.encoding = Encoding::Linear;
        std::vector<std::string> all;
        std::string types;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            all.push_back(it.name());
            std::string type = pixelTypeName(it.channel().type);
            if (types.find(type) == std::string::npos) types += (types.empty() ? "" : "/") + type;
        }
        image.format = types + " EXR";
        image.channels = wanted.empty() ? defaultChannels(all) : wanted;
        for (const std::string& name : image.channels) {
            const Imf::Channel* channel = header.channels().findChannel(name);
            if (!channel)
                throw Error(quoted(path) + " has no channel '" + name + "' (it has " + joined(all) + ")");
            if (channel->xSampling != 1 || channel->ySampling != 1)
                throw Error("EXR " + quoted(path) + ": channel " + name +
                            " is subsampled, which charcoal diff does not compare");
        }
        const size_t count = image.channels.size();
        const uint64_t bytes = uint64_t(width) * uint64_t(height) * count * sizeof(float);
        if (bytes > kMaxImageBytes)
            throw Error("EXR " + quoted(path) + ": comparing " + std::to_string(count) + " channels of " +
                        std::to_string(width) + "x" + std::to_string(height) + " needs " +
                        std::to_string(bytes >> 20) + " MiB, over the limit of " +
                        std::to_string(kMaxImageBytes >> 20) +
                        " MiB per image (choose fewer with --channels)");
        image.pixels.assign(size_t(width) * size_t(height) * count, 0.0f);
        Imf::FrameBuffer frameBuffer;
        const size_t xStride = sizeof(float) * count;
        const size_t yStride = xStride * image.width;
        // The slice base points at pixel (0, 0) of the data window's coordinate system.
        char* base = reinterpret_cast<char*>(image.pixels.data()) - window.min.x * long(xStride) -
                     window.min.y * long(yStride);
        for (size_t c = 0; c < count; ++c)
            frameBuffer.insert(image.channels[c],
                               Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
        file.setFrameBuffer(frameBuffer);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error("cannot read EXR " + quoted(path) + ": " + e.what());
    }
}

Image selectChannels(const Image& image, const std::vector<std::string>& names,
                     const std::filesystem::path& path) {
    std::vector<int> sources;
    for (const std::string& name : names) {
        int index = image.channelIndex(name);
        if (index < 0)
            throw Error(quoted(path) + " has no channel '" + name + "' (it has " + channelsText(image) + ")");
        sources.push_back(index);
    }
    if (sources.size() == image.channels.size()) {
        bool same = true;
        for (size_t c = 0; c < sources.size(); ++c)
            same = same && sources[c] == int(c);
        if (same) return image;
    }
    Image selected; // not a copy of `image`: its pixels would double the peak
    selected.width = image.width;
    selected.height = image.height;
    selected.encoding = image.encoding;
    selected.format = image.format;
    selected.channels = names;
    size_t pixelCount = size_t(image.width) * image.height;
    selected.pixels.resize(pixelCount * names.size());
    for (size_t i = 0; i < pixelCount; ++i)
        for (size_t c = 0; c < names.size(); ++c)
            selected.pixels[i * names.size() + c] =
                image.pixels[i * image.channels.size() + size_t(sources[c])];
    return selected;
}

} // namespace

int Image::channelIndex(const std::string& name) const {
    for (size_t c = 0; c < channels.size(); ++c)
        if (channels[c] == name) return int(c);
    return -1;
}

Image loadImage(const std::filesystem::path& path, const std::vector<std::string>& channels) {
    FileType type = sniff(path);
    if (type == FileType::Unknown)
        throw Error("cannot read " + quoted(path) + ": it is neither a PNG nor an OpenEXR file");
    if (type == FileType::Exr) return loadExr(path, channels);
    Image image = loadPng(path);
    if (image.width == 0 || image.height == 0) throw Error(quoted(path) + " has no pixels");
    return selectChannels(image, channels.empty() ? defaultChannels(image.channels) : channels, path);
}

std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

std::string channelsText(const Image& image) {
    return joined(image.channels);
}

void checkComparable(const Image& actual, const std::filesystem::path& actualPath, const Image& golden,
                     const std::filesystem::path& goldenPath) {
    auto describe = [](const std::filesystem::path& path, const std::string& what) {
        return quoted(path) + " is " + what;
    };
    if (actual.width != golden.width || actual.height != golden.height)
        throw ImagesNotComparable("size mismatch: " + describe(actualPath, sizeText(actual)) + ", " +
                                  describe(goldenPath, sizeText(golden)));
    if (actual.channels != golden.channels)
        throw ImagesNotComparable("channel mismatch: " + describe(actualPath, channelsText(actual)) + ", " +
                                  describe(goldenPath, channelsText(golden)) +
                                  " (choose common channels with --channels)");
    if (actual.encoding != golden.encoding)
        throw ImagesNotComparable("encoding mismatch: " + describe(actualPath, actual.format) + ", " +
                                  describe(goldenPath, golden.format) +
                                  ": sRGB PNG values and linear EXR values are not comparable");
}

std::vector<std::string> parseChannelList(const std::string& text) {
    std::vector<std::string> names;
    if (text.empty()) return names;
    std::stringstream in(text);
    std::string name;
    while (std::getline(in, name, ','))
        if (name.empty())
            throw Error("--channels '" + text + "': empty channel name");
        else
            names.push_back(name);
    if (text.back() == ',') throw Error("--channels '" + text + "': empty channel name");
    return names;
}

Image imageFromIntegers(const io::ImageRgba16& rgba, int bitDepth, bool gray, bool alpha,
                        std::string format) {
    std::vector<int> sources = gray ? std::vector<int>{0} : std::vector<int>{0, 1, 2};
    Image image;
    image.channels = gray ? std::vector<std::string>{"Y"} : std::vector<std::string>{"R", "G", "B"};
    if (alpha) {
        sources.push_back(3);
        image.channels.push_back("A");
    }
    image.width = rgba.width;
    image.height = rgba.height;
    image.encoding = Encoding::Srgb;
    image.format = std::move(format);
    size_t pixelCount = size_t(rgba.width) * rgba.height;
    image.pixels.resize(pixelCount * sources.size());
    // Association happens on the file's integers, floor((v * a) / max), exactly as OpenImageIO's PNG reader
    // does it, so that idiff and charcoal diff see the same values; 8-bit samples come as v * 257.
    uint32_t scale = bitDepth == 16 ? 1 : 257;
    uint32_t max = 65535 / scale;
    for (size_t i = 0; i < pixelCount; ++i) {
        const uint16_t* in = &rgba.pixels[i * 4];
        uint32_t a = alpha ? in[3] / scale : max;
        float* out = &image.pixels[i * sources.size()];
        for (size_t c = 0; c < sources.size(); ++c) {
            uint32_t value = in[sources[c]] / scale;
            if (sources[c] != 3) value = value * a / max;
            // Scaled as OpenImageIO converts an integer to float, by the reciprocal in float: a value's last
            // bit then matches idiff's, so on ties between channels both name the same worst sample.
            out[c] = float(value) * (1.0f / float(max));
        }
    }
    return image;
}

} // namespace charcoal::imagediff
