#include "offline/io/png.h"

#include "charcoal/error.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <png.h>

#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace charcoal::io {
namespace {

class PngTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        directory = std::filesystem::temp_directory_path() /
                    ("charcoal-png-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::remove_all(directory, ignored);
    }
    std::filesystem::path directory;
};

std::string bytesOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

ImageRgba8 pattern8(uint32_t width, uint32_t height) {
    ImageRgba8 image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = uint8_t(i * 37 + i / 7);
    return image;
}

ImageRgba16 pattern16(uint32_t width, uint32_t height) {
    ImageRgba16 image{width, height, std::vector<uint16_t>(size_t(width) * height * 4)};
    // Distinct high and low bytes, so a byte-order mistake cannot round-trip.
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = uint16_t(0x1234 + i * 4099);
    return image;
}

TEST_F(PngTest, RoundTrips8Bit) {
    const ImageRgba8 image = pattern8(7, 5);
    writePng(directory / "a.png", image);
    const ImageRgba8 back = readPng(directory / "a.png");
    EXPECT_EQ(back.width, 7u);
    EXPECT_EQ(back.height, 5u);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(PngTest, RoundTrips16BitInHostOrder) {
    const ImageRgba16 image = pattern16(6, 9);
    writePng16(directory / "a.png", image);
    const ImageRgba16 back = readPng16(directory / "a.png");
    EXPECT_EQ(back.width, 6u);
    EXPECT_EQ(back.height, 9u);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(PngTest, ConvertsBetweenDepths) {
    ImageRgba8 image = pattern8(3, 2);
    writePng(directory / "8.png", image);
    const ImageRgba16 wide = readPng16(directory / "8.png");
    ASSERT_EQ(wide.pixels.size(), image.pixels.size());
    for (size_t i = 0; i < image.pixels.size(); ++i)
        ASSERT_EQ(wide.pixels[i], image.pixels[i] * 257);

    ImageRgba16 exact{3, 2, std::vector<uint16_t>(wide.pixels)};
    writePng16(directory / "16.png", exact);
    EXPECT_EQ(readPng(directory / "16.png").pixels, image.pixels);
}

TEST_F(PngTest, GrayAndPaletteFilesBecomeOpaqueRgba) {
    // Written with libpng's simplified API, independently of the code under test.
    const uint8_t gray[] = {0, 100, 200, 255};
    png_image description{};
    description.version = PNG_IMAGE_VERSION;
    description.width = 2;
    description.height = 2;
    description.format = PNG_FORMAT_GRAY;
    const std::string grayPath = (directory / "gray.png").string();
    ASSERT_TRUE(png_image_write_to_file(&description, grayPath.c_str(), 0, gray, 0, nullptr));
    const ImageRgba8 fromGray = readPng(grayPath);
    ASSERT_EQ(fromGray.pixels.size(), 16u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(fromGray.pixels[i * 4 + 0], gray[i]);
        EXPECT_EQ(fromGray.pixels[i * 4 + 1], gray[i]);
        EXPECT_EQ(fromGray.pixels[i * 4 + 2], gray[i]);
        EXPECT_EQ(fromGray.pixels[i * 4 + 3], 255);
    }

    const uint8_t indices[] = {0, 1, 1, 0};
    const uint8_t palette[] = {10, 20, 30, 200, 150, 100};
    description = png_image{};
    description.version = PNG_IMAGE_VERSION;
    description.width = 2;
    description.height = 2;
    description.format = PNG_FORMAT_RGB_COLORMAP;
    description.colormap_entries = 2;
    const std::string palettePath = (directory / "palette.png").string();
    ASSERT_TRUE(png_image_write_to_file(&description, palettePath.c_str(), 0, indices, 0, palette));
    const ImageRgba16 fromPalette = readPng16(palettePath);
    ASSERT_EQ(fromPalette.pixels.size(), 16u);
    for (size_t i = 0; i < 4; ++i)
        for (size_t c = 0; c < 3; ++c)
            EXPECT_EQ(fromPalette.pixels[i * 4 + c], palette[indices[i] * 3 + c] * 257);
    EXPECT_EQ(fromPalette.pixels[3], 65535);
}

TEST_F(PngTest, SameImageGivesIdenticalBytesWithSrgbAndNoTime) {
    const ImageRgba8 image = pattern8(33, 17);
    writePng(directory / "a.png", image);
    writePng(directory / "b.png", image);
    const std::string bytes = bytesOf(directory / "a.png");
    EXPECT_EQ(bytes, bytesOf(directory / "b.png"));
    EXPECT_NE(bytes.find("sRGB"), std::string::npos);
    EXPECT_EQ(bytes.find("tIME"), std::string::npos);

    writePng16(directory / "c.png", pattern16(5, 5));
    writePng16(directory / "d.png", pattern16(5, 5));
    EXPECT_EQ(bytesOf(directory / "c.png"), bytesOf(directory / "d.png"));
}

// A display's code values (an OpenColorIO display/view) are not claimed to be sRGB: no colour chunk at all.
TEST_F(PngTest, UntaggedImagesHaveNoColourChunks) {
    ImageRgba8 image = pattern8(4, 3);
    image.srgb = false;
    writePng(directory / "a.png", image);
    ImageRgba16 wide = pattern16(4, 3);
    wide.srgb = false;
    writePng16(directory / "b.png", wide);
    for (const char* file : {"a.png", "b.png"})
        for (const char* chunk : {"sRGB", "gAMA", "cHRM"})
            EXPECT_EQ(bytesOf(directory / file).find(chunk), std::string::npos) << file << " has " << chunk;
    EXPECT_EQ(readPng(directory / "a.png").pixels, image.pixels);
    EXPECT_EQ(readPng16(directory / "b.png").pixels, wide.pixels);
}

TEST_F(PngTest, TruncatedFileIsNamed) {
    writePng(directory / "whole.png", pattern8(64, 64));
    const std::string bytes = bytesOf(directory / "whole.png");
    for (size_t length : {size_t(12), size_t(40), bytes.size() / 2, bytes.size() - 4}) {
        const auto path = directory / ("cut-" + std::to_string(length) + ".png");
        writeBytes(path, bytes.substr(0, length));
        const std::string message = errorOf([&] { readPng(path); });
        EXPECT_NE(message.find("'" + path.string() + "' is not a valid PNG"), std::string::npos) << message;
        EXPECT_THROW(readPng16(path), Error);
    }
}

TEST_F(PngTest, TextFileIsNamed) {
    const auto path = directory / "notes.png";
    writeBytes(path, "this is not an image\n");
    const std::string message = errorOf([&] { readPng(path); });
    EXPECT_NE(message.find("'" + path.string() + "' is not a valid PNG"), std::string::npos) << message;
    writeBytes(path, "");
    EXPECT_NE(errorOf([&] { readPng16(path); }).find(path.string()), std::string::npos);
}

TEST_F(PngTest, CorruptPixelDataIsNamed) {
    writePng(directory / "whole.png", pattern8(32, 32));
    std::string bytes = bytesOf(directory / "whole.png");
    const size_t data = bytes.find("IDAT");
    ASSERT_NE(data, std::string::npos);
    bytes[data + 10] = char(bytes[data + 10] ^ 0x5a); // the chunk's CRC no longer matches
    const auto path = directory / "flipped.png";
    writeBytes(path, bytes);
    EXPECT_NE(errorOf([&] { readPng(path); }).find(path.string()), std::string::npos);
}

TEST_F(PngTest, MissingFileAndBadWritesAreNamed) {
    const auto missing = directory / "absent.png";
    EXPECT_NE(errorOf([&] { readPng(missing); }).find(missing.string()), std::string::npos);
    const auto nowhere = directory / "no-such-dir" / "out.png";
    EXPECT_NE(errorOf([&] { writePng(nowhere, pattern8(2, 2)); }).find(nowhere.string()), std::string::npos);
    ImageRgba8 mismatched = pattern8(4, 4);
    mismatched.pixels.pop_back();
    EXPECT_THROW(writePng(directory / "bad.png", mismatched), Error);
    EXPECT_THROW(writePng16(directory / "empty.png", ImageRgba16{}), Error);
}

} // namespace
} // namespace charcoal::io
