#include "offline/io/exr_channels.h"

#include "charcoal/error.h"
#include "offline/io/exr_memory.h"
#include "offline/io/exr_precheck.h"
#include "offline/io/quoted.h"
#include "offline/io/regular_file.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputPart.h>
#include <ImfMultiPartInputFile.h>
#include <ImfPartType.h>
#include <ImfVersion.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>

namespace charcoal::io {
namespace {

SampleType sampleType(Imf::PixelType type) {
    switch (type) {
    case Imf::UINT:
        return SampleType::Uint;
    case Imf::HALF:
        return SampleType::Half;
    default:
        return SampleType::Float;
    }
}

Imf::PixelType pixelType(SampleType type) {
    switch (type) {
    case SampleType::Uint:
        return Imf::UINT;
    case SampleType::Half:
        return Imf::HALF;
    default:
        return Imf::FLOAT;
    }
}

// OpenEXR's own error for a non-EXR file is "Cannot determine image file type": say what was expected.
void checkMagic(const std::filesystem::path& path) {
    requireRegularFile(path, "input " + quoted(path), "an OpenEXR image");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open input " + quoted(path) + ": " + std::strerror(errno));
    char magic[4] = {};
    if (!in.read(magic, sizeof magic) || !Imf::isImfMagic(magic))
        throw Error("input " + quoted(path) +
                    " is not an OpenEXR file: it does not start with the EXR magic number 76 2f 31 01");
}

void fillTarget(const ChannelTarget& target, int width, int height) {
    const size_t bytes = sampleBytes(target.type);
    char sample[4] = {};
    if (target.type == SampleType::Float) {
        float value = float(target.fill);
        std::memcpy(sample, &value, 4);
    } else if (target.type == SampleType::Uint) {
        uint32_t value = uint32_t(std::clamp(target.fill, 0.0, 4294967295.0));
        std::memcpy(sample, &value, 4);
    } else {
        half value = half(float(target.fill));
        std::memcpy(sample, &value, 2);
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            std::memcpy(target.base + size_t(x) * target.xStride + size_t(y) * target.yStride, sample, bytes);
}

} // namespace

size_t sampleBytes(SampleType type) {
    return type == SampleType::Half ? 2 : 4;
}

const char* sampleTypeName(SampleType type) {
    switch (type) {
    case SampleType::Uint:
        return "uint";
    case SampleType::Half:
        return "half";
    default:
        return "float";
    }
}

ExrFile::ExrFile(const std::filesystem::path& path, int threads) : path_(path) {
    checkMagic(path);
    // Headers, windows and chunk table against the file's size, before OpenEXR's C++ library trusts them.
    precheckExr(path, {kMaxExrSide, kMaxExrDataSide, kFreeExrDisplayPixels, kMaxExrDisplayOverData});
    try {
        file_ = std::make_unique<Imf::MultiPartInputFile>(path.c_str(), std::max(threads, 0));
    } catch (const std::exception& e) {
        throw Error(
            "cannot read EXR " + quoted(path) + ": " + e.what() +
            (std::strstr(e.what(), "data window") ? " (the data window must hold at least one pixel)" : ""));
    }
    readLayout();
}

ExrFile::ExrFile(const std::string& name, std::vector<char> bytes, int threads) : path_(name) {
    memory_ = std::make_unique<MemoryIStream>(name, std::move(bytes));
    try {
        file_ = std::make_unique<Imf::MultiPartInputFile>(*memory_, std::max(threads, 0));
    } catch (const std::exception& e) {
        throw Error("cannot read EXR " + quoted(path_) + ": " + e.what());
    }
    readLayout();
}

void ExrFile::readLayout() {
    const std::filesystem::path& path = path_;
    const Imath::Box2i display = file_->header(0).displayWindow();
    width_ = int(int64_t(display.max.x) - display.min.x + 1); // within kMaxExrSide: precheckExr
    height_ = int(int64_t(display.max.y) - display.min.y + 1);
    for (int part = 0; part < file_->parts(); ++part) {
        const Imf::Header& header = file_->header(part);
        if (header.hasType() && Imf::isDeepData(header.type()))
            throw Error("input " + quoted(path) + ": part " + std::to_string(part) + " holds deep data (" +
                        header.type() + "); charcoal composites flat images only");
        // Before anyone allocates for the pixels: a 131 KB header claiming 16384x16384 would otherwise
        // cost gigabytes before the read finds nothing behind it.
        if (!file_->partComplete(part))
            throw Error("cannot read EXR " + quoted(path) + ", part " + std::to_string(part) +
                        ": pixel data is missing (a truncated file or an unfinished render)");
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
                throw Error("input " + quoted(path) + ": channel '" + it.name() + "' is subsampled (" +
                            std::to_string(it.channel().xSampling) + "x" +
                            std::to_string(it.channel().ySampling) + "), expected one sample per pixel");
            channels_.push_back({it.name(), part, sampleType(it.channel().type)});
        }
    }
}

ExrFile::~ExrFile() = default;
ExrFile::ExrFile(ExrFile&&) noexcept = default;
ExrFile& ExrFile::operator=(ExrFile&&) noexcept = default;

int ExrFile::partCount() const {
    return file_->parts();
}

const Imf::Header& ExrFile::header(int part) const {
    return file_->header(part);
}

std::string ExrFile::partName(int part) const {
    const Imf::Header& header = file_->header(part);
    return header.hasName() ? header.name() : std::string();
}

void ExrFile::read(std::span<const ChannelTarget> targets) const {
    std::map<int, std::vector<ChannelTarget>> byPart;
    for (const ChannelTarget& target : targets)
        byPart[target.channel->part].push_back(target);
    for (auto& [part, partTargets] : byPart)
        readPart(part, partTargets);
}

void ExrFile::readPart(int part, std::span<const ChannelTarget> targets) const {
    std::string names;
    for (const ChannelTarget& target : targets)
        names += (names.empty() ? "'" : ", '") + target.channel->name + "'";
    auto failure = [&](const std::string& why) {
        return Error("cannot read EXR " + quoted(path_) + ", part " + std::to_string(part) + " (channels " +
                     names + "): " + why);
    };
    const Imath::Box2i display = file_->header(0).displayWindow();
    const Imath::Box2i data = file_->header(part).dataWindow();
    if (!(data.min == display.min && data.max == display.max))
        for (const ChannelTarget& target : targets)
            fillTarget(target, width_, height_);
    Imath::Box2i inside(Imath::V2i(std::max(data.min.x, display.min.x), std::max(data.min.y, display.min.y)),
                        Imath::V2i(std::min(data.max.x, display.max.x), std::min(data.max.y, display.max.y)));
    if (inside.isEmpty()) return; // the whole data window is overscan: every pixel is background
    if (!file_->partComplete(part))
        throw failure("pixel data is missing (a truncated file or an unfinished render)");

    const bool overscan = data.min.x < display.min.x || data.max.x > display.max.x;
    const int64_t dataWidth = int64_t(data.max.x) - data.min.x + 1;
    const int64_t rows = int64_t(inside.max.y) - inside.min.y + 1;
    // With overscan in x, OpenEXR writes whole data-window rows: decode into scratch rows and copy the
    // inside.
    std::vector<std::vector<char>> scratch(overscan ? targets.size() : 0);
    Imf::FrameBuffer frameBuffer;
    for (size_t i = 0; i < targets.size(); ++i) {
        const ChannelTarget& t = targets[i];
        const Imf::PixelType type = pixelType(t.type);
        if (overscan) {
            const size_t bytes = sampleBytes(t.type);
            scratch[i].resize(size_t(dataWidth * rows) * bytes);
            frameBuffer.insert(t.channel->name,
                               Imf::Slice::Make(type, scratch[i].data(), Imath::V2i(data.min.x, inside.min.y),
                                                dataWidth, rows, bytes, bytes * size_t(dataWidth)));
        } else {
            char* first = t.base + size_t(inside.min.x - display.min.x) * t.xStride +
                          size_t(inside.min.y - display.min.y) * t.yStride;
            frameBuffer.insert(t.channel->name, Imf::Slice::Make(type, first, inside.min,
                                                                 int64_t(inside.max.x) - inside.min.x + 1,
                                                                 rows, t.xStride, t.yStride, 1, 1, t.fill));
        }
    }
    try {
        Imf::InputPart input(*file_, part);
        input.setFrameBuffer(frameBuffer);
        input.readPixels(inside.min.y, inside.max.y);
    } catch (const std::exception& e) {
        const bool cut = std::strstr(e.what(), "end of file") || std::strstr(e.what(), "End of file");
        throw failure(std::string(e.what()) +
                      (cut ? " (the file is truncated: an unfinished copy or render?)" : ""));
    }
    if (!overscan) return;
    for (size_t i = 0; i < targets.size(); ++i) {
        const ChannelTarget& t = targets[i];
        const size_t bytes = sampleBytes(t.type);
        for (int64_t row = 0; row < rows; ++row)
            for (int x = inside.min.x; x <= inside.max.x; ++x)
                std::memcpy(t.base + size_t(x - display.min.x) * t.xStride +
                                size_t(row + inside.min.y - display.min.y) * t.yStride,
                            scratch[i].data() + size_t(row * dataWidth + (x - data.min.x)) * bytes, bytes);
    }
}

} // namespace charcoal::io
