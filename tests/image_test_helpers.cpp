#include "image_test_helpers.h"

#include "offline/io/png.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace charcoal::testing {

imagediff::Image makeImage(uint32_t width, uint32_t height, std::vector<std::string> channels,
                           const std::function<float(uint32_t, uint32_t, size_t)>& value,
                           imagediff::Encoding encoding) {
    imagediff::Image image;
    image.width = width;
    image.height = height;
    image.channels = std::move(channels);
    image.encoding = encoding;
    image.format = "test image";
    size_t count = image.channels.size();
    image.pixels.resize(size_t(width) * height * count);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (size_t c = 0; c < count; ++c)
                image.pixels[(size_t(y) * width + x) * count + c] = value(x, y, c);
    return image;
}

imagediff::Image uniformRgb(uint32_t width, uint32_t height, float r, float g, float b) {
    return makeImage(width, height, {"R", "G", "B"}, [&](uint32_t, uint32_t, size_t c) {
        return c == 0 ? r : c == 1 ? g : b;
    });
}

namespace {

void writeSimplified(const std::filesystem::path& path, uint32_t width, uint32_t height, uint32_t format,
                     const std::vector<uint8_t>& samples) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = width;
    image.height = height;
    image.format = format;
    if (!png_image_write_to_file(&image, path.c_str(), 0, samples.data(), 0, nullptr))
        throw std::runtime_error("cannot write test PNG " + path.string() + ": " + image.message);
}

} // namespace

void writeRgba8(const std::filesystem::path& path, uint32_t width, uint32_t height,
                const std::function<Pixel8(uint32_t, uint32_t)>& pixel) {
    io::ImageRgba8 image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            Pixel8 p = pixel(x, y);
            std::copy(p.begin(), p.end(), image.pixels.begin() + long((size_t(y) * width + x) * 4));
        }
    io::writePng(path, image);
}

void writeRgb8(const std::filesystem::path& path, uint32_t width, uint32_t height,
               const std::function<Pixel8(uint32_t, uint32_t)>& pixel) {
    std::vector<uint8_t> samples;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            Pixel8 p = pixel(x, y);
            samples.insert(samples.end(), p.begin(), p.begin() + 3);
        }
    writeSimplified(path, width, height, PNG_FORMAT_RGB, samples);
}

void writeBlankBilevel(const std::filesystem::path& path, uint32_t width, uint32_t height) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
    if (!file) throw std::runtime_error("cannot write test PNG " + path.string());
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("cannot write test PNG " + path.string());
    }
    png_init_io(png, file.get());
    png_set_compression_level(png, 9);
    png_set_IHDR(png, info, width, height, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    std::vector<png_byte> row((width + 7) / 8, 0);
    for (uint32_t y = 0; y < height; ++y)
        png_write_row(png, row.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
}

void writeGray8(const std::filesystem::path& path, uint32_t width, uint32_t height,
                const std::function<uint8_t(uint32_t, uint32_t)>& value) {
    std::vector<uint8_t> samples;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            samples.push_back(value(x, y));
    writeSimplified(path, width, height, PNG_FORMAT_GRAY, samples);
}

void writeExr(const std::filesystem::path& path, uint32_t width, uint32_t height,
              const std::vector<std::string>& channels, bool halfFloat,
              const std::function<float(uint32_t, uint32_t, size_t)>& value) {
    Imf::Header header(static_cast<int>(width), static_cast<int>(height));
    Imf::PixelType type = halfFloat ? Imf::HALF : Imf::FLOAT;
    for (const std::string& name : channels)
        header.channels().insert(name, Imf::Channel(type));
    size_t count = channels.size();
    std::vector<float> floats(size_t(width) * height * count);
    std::vector<half> halves(floats.size());
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (size_t c = 0; c < count; ++c) {
                size_t i = (size_t(y) * width + x) * count + c;
                floats[i] = value(x, y, c);
                halves[i] = half(floats[i]);
            }
    Imf::FrameBuffer frameBuffer;
    size_t sample = halfFloat ? sizeof(half) : sizeof(float);
    char* base = halfFloat ? reinterpret_cast<char*>(halves.data()) : reinterpret_cast<char*>(floats.data());
    for (size_t c = 0; c < count; ++c)
        frameBuffer.insert(channels[c],
                           Imf::Slice(type, base + c * sample, sample * count, sample * count * width));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(int(height));
}

Pixel8 patternPixel(uint32_t x, uint32_t y) {
    return {uint8_t((x * 37 + y * 11) % 251), uint8_t((x * 5 + y * 53) % 241), uint8_t((x * y * 7 + 3) % 256),
            255};
}

} // namespace charcoal::testing
