#include "offline/io/png.h"

#include "charcoal/error.h"
#include "offline/io/quoted.h"

#include <png.h>

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace charcoal::io {
namespace {

// libpng reports errors by calling a handler that must not return. Throwing through libpng's C frames is
// undefined, so the handler records the message and longjmps to a setjmp in one of the small functions
// below; they hold only trivially destructible locals (nothing for longjmp to skip) and return false, and
// the C++ caller throws. Everything with a destructor lives in the caller's frame, which longjmp never
// crosses.
struct ErrorSink {
    char message[256] = "unknown libpng error";
    int writeErrno = 0; // set when writing the file failed: the message then gives the system's reason
};

extern "C" void onPngError(png_structp png, png_const_charp message) {
    auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
    std::snprintf(sink->message, sizeof sink->message, "%s", message ? message : "unknown libpng error");
    png_longjmp(png, 1);
}

// Our own write callback instead of libpng's fwrite one, which reports only "Write Error": this one keeps
// errno (ENOSPC, EFBIG, EIO) so the message can say why.
struct WriteTarget {
    std::FILE* file;
    ErrorSink* sink;
};

extern "C" void onPngWrite(png_structp png, png_bytep data, size_t length) {
    auto* target = static_cast<WriteTarget*>(png_get_io_ptr(png));
    if (std::fwrite(data, 1, length, target->file) == length) return;
    target->sink->writeErrno = errno ? errno : EIO;
    png_error(png, "write failed");
}

extern "C" void onPngFlush(png_structp png) {
    std::fflush(static_cast<WriteTarget*>(png_get_io_ptr(png))->file);
}

// Warnings (an unknown chunk, a bad gamma value) leave the image readable; silence keeps stdout clean.
extern "C" void onPngWarning(png_structp, png_const_charp) {
}

constexpr uint64_t maxPixels = uint64_t(1) << 28;
constexpr uint32_t maxSide = uint32_t(1) << 20;

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

struct ReadStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~ReadStructs() { png_destroy_read_struct(&png, &info, nullptr); }
};

struct WriteStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~WriteStructs() { png_destroy_write_struct(&png, &info); }
};

struct Header {
    png_uint_32 width = 0, height = 0;
    size_t rowBytes = 0;
    int channels = 0, bitDepth = 0;
    uint64_t storedBytes = 0; // the file's own rows before inflating: height * (1 + row bytes as stored)
};

// Deflate's best ratio: a stream of N bytes inflates to at most about 1032 N (258-byte matches coded in
// two bits). A file smaller than its image over this cannot hold the image, whatever its header says.
constexpr uint64_t kMaxDeflateRatio = 1032;
// And the pixels widen as they are decoded to RGBA: 8 times at most for an 8-bit grey or palette image read
// as RGBA16. A file that is at deflate's limit and widens more than that (a 1-bit 16384x16384 page of 32 KB
// decodes to 1 GiB of RGBA8) is a decompression bomb, not a picture: refused before the pixels are
// allocated, as `diff` and `animate` once spent 4 and 8 GB on one.
constexpr uint64_t kMaxDecodedRatio = kMaxDeflateRatio * 8;

// Reads the header and sets the transforms to RGBA at `bitDepth` (8 or 16) in host byte order.
bool readHeader(png_structp png, png_infop info, int bitDepth, Header* header) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_sig_bytes(png, 8);
    png_set_user_limits(png, maxSide, maxSide);
    png_read_info(png, info);
    const uint64_t storedRowBits =
        uint64_t(png_get_image_width(png, info)) * png_get_channels(png, info) * png_get_bit_depth(png, info);
    header->storedBytes = uint64_t(png_get_image_height(png, info)) * (1 + (storedRowBits + 7) / 8);
    png_set_expand(png); // palette to RGB, gray below 8 bits to 8, tRNS to alpha
    if (bitDepth == 8)
        png_set_scale_16(png);
    else
        png_set_expand_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, bitDepth == 8 ? 0xff : 0xffff, PNG_FILLER_AFTER); // only where alpha is missing
    if (bitDepth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    header->width = png_get_image_width(png, info);
    header->height = png_get_image_height(png, info);
    header->rowBytes = png_get_rowbytes(png, info);
    header->channels = png_get_channels(png, info);
    header->bitDepth = png_get_bit_depth(png, info);
    return true;
}

bool readRows(png_structp png, png_infop info, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, info); // reads up to IEND, so a file truncated after the pixels is caught too
    return true;
}

bool writeRows(png_structp png, png_infop info, png_uint_32 width, png_uint_32 height, int bitDepth,
               bool srgb, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, width, height, bitDepth, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    // Fixed rather than zlib's "default", which a different zlib build could interpret differently. Level 3
    // measured faster and smaller than 6 on rendered frames (1920x1080: 177 vs 382 ms, 1.24 vs 1.34 MB).
    png_set_compression_level(png, 3);
    png_write_info(png, info);
    if (bitDepth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

// Decodes `path` into width * height * 4 samples of `Sample` (uint8_t or uint16_t).
template <typename Image, typename Sample> Image read(const std::filesystem::path& path) {
    constexpr int bitDepth = int(sizeof(Sample)) * 8;
    File file(std::fopen(path.c_str(), "rb"));
    if (!file) throw Error("cannot read image " + quoted(path) + ": " + std::strerror(errno));
    png_byte signature[8] = {};
    const size_t got = std::fread(signature, 1, sizeof signature, file.get());
    if (got < sizeof signature && std::ferror(file.get()))
        throw Error("cannot read image " + quoted(path) + ": " + std::strerror(errno));
    if (got < sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0)
        throw Error(quoted(path) + " is not a valid PNG: it does not start with the PNG signature");

    ErrorSink sink;
    ReadStructs structs;
    structs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, onPngError, onPngWarning);
    if (structs.png) structs.info = png_create_info_struct(structs.png);
    if (!structs.info) throw Error("cannot read image " + quoted(path) + ": libpng could not allocate");
    png_init_io(structs.png, file.get());

    Header header;
    if (!readHeader(structs.png, structs.info, bitDepth, &header))
        throw Error(quoted(path) + " is not a valid PNG: " + sink.message);
    if (header.channels != 4 || header.bitDepth != bitDepth ||
        header.rowBytes != size_t(header.width) * 4 * sizeof(Sample))
        throw Error("cannot read image " + quoted(path) + ": libpng did not convert it to RGBA" +
                    std::to_string(bitDepth));
    if (uint64_t(header.width) * header.height > maxPixels)
        throw Error("cannot read image " + quoted(path) + ": " + std::to_string(header.width) + "x" +
                    std::to_string(header.height) + " exceeds the limit of 2^28 pixels");
    // Before the pixels are allocated: a 100-byte file claiming 16384x16384 must not cost 2 GiB.
    std::error_code sizeError;
    const uint64_t fileBytes = std::filesystem::file_size(path, sizeError);
    if (!sizeError && header.storedBytes > fileBytes * kMaxDeflateRatio)
        throw Error(quoted(path) + " is not a valid PNG: " + std::to_string(fileBytes) +
                    " bytes cannot hold the " + std::to_string(header.width) + "x" +
                    std::to_string(header.height) + " image its header claims (truncated?)");
    const uint64_t decodedBytes = uint64_t(header.width) * header.height * 4 * sizeof(Sample);
    if (!sizeError && decodedBytes > fileBytes * kMaxDecodedRatio)
        throw Error("cannot read image " + quoted(path) + ": its " + std::to_string(fileBytes) +
                    " bytes would decode to " + std::to_string(decodedBytes) + " bytes of RGBA" +
                    std::to_string(bitDepth) + " (" + std::to_string(header.width) + "x" +
                    std::to_string(header.height) + "), more than " + std::to_string(kMaxDecodedRatio) +
                    " times the file: a decompression bomb, not a picture");

    Image image;
    image.width = header.width;
    image.height = header.height;
    image.pixels.resize(size_t(header.width) * header.height * 4);
    std::vector<png_bytep> rows(header.height);
    for (size_t y = 0; y < rows.size(); ++y)
        rows[y] = reinterpret_cast<png_bytep>(image.pixels.data() + y * header.width * 4);
    if (!readRows(structs.png, structs.info, rows.data()))
        throw Error(quoted(path) + " is not a valid PNG: " + sink.message +
                    (std::feof(file.get()) ? " (the file ends early: truncated?)" : ""));
    return image;
}

template <typename Image> void write(const std::filesystem::path& path, const Image& image) {
    using Sample = typename decltype(image.pixels)::value_type;
    constexpr int bitDepth = int(sizeof(Sample)) * 8;
    if (image.width == 0 || image.height == 0 || image.width > maxSide || image.height > maxSide)
        throw Error("cannot write image " + quoted(path) + ": size " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " is invalid, expected 1 to 2^20 pixels a side");
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw Error("cannot write image " + quoted(path) + ": " + std::to_string(image.pixels.size()) +
                    " samples do not match " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " RGBA");

    File file(std::fopen(path.c_str(), "wb"));
    if (!file) throw Error("cannot write image " + quoted(path) + ": " + std::strerror(errno));
    ErrorSink sink;
    WriteStructs structs;
    structs.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, onPngError, onPngWarning);
    if (structs.png) structs.info = png_create_info_struct(structs.png);
    if (!structs.info) throw Error("cannot write image " + quoted(path) + ": libpng could not allocate");
    WriteTarget target{file.get(), &sink};
    png_set_write_fn(structs.png, &target, onPngWrite, onPngFlush);

    // libpng copies each row before transforming it, so handing it our const samples is safe.
    std::vector<png_bytep> rows(image.height);
    for (size_t y = 0; y < rows.size(); ++y)
        rows[y] = reinterpret_cast<png_bytep>(const_cast<Sample*>(image.pixels.data() + y * image.width * 4));
    if (!writeRows(structs.png, structs.info, image.width, image.height, bitDepth, image.srgb, rows.data()))
        throw Error("cannot write image " + quoted(path) + ": " +
                    (sink.writeErrno ? std::string(std::strerror(sink.writeErrno))
                                     : "libpng: " + std::string(sink.message)));
    // A full disk may only show when the buffered tail is flushed.
    if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
        throw Error("cannot write image " + quoted(path) + ": " + std::strerror(errno));
    if (std::fclose(file.release()) != 0)
        throw Error("cannot write image " + quoted(path) + ": " + std::strerror(errno));
}

} // namespace

void writePng(const std::filesystem::path& path, const ImageRgba8& image) {
    write(path, image);
}

void writePng16(const std::filesystem::path& path, const ImageRgba16& image) {
    write(path, image);
}

ImageRgba8 readPng(const std::filesystem::path& path) {
    return read<ImageRgba8, uint8_t>(path);
}

ImageRgba16 readPng16(const std::filesystem::path& path) {
    return read<ImageRgba16, uint16_t>(path);
}

} // namespace charcoal::io
