// Animated PNGs (offline/io/apng.h): the file is a PNG whose first frame every PNG reader shows, with the
// APNG chunks in the order and numbering the specification asks, each frame's pixels recoverable.
#include "offline/io/apng.h"

#include "charcoal/error.h"
#include "cli_runner.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <utility>

namespace charcoal::testing {
namespace {

struct Chunk {
    std::string type;
    std::vector<uint8_t> data;
};

uint32_t get32(const uint8_t* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}
uint32_t get16(const uint8_t* p) {
    return uint32_t(p[0]) << 8 | uint32_t(p[1]);
}

// Every chunk after the signature, its CRC checked.
std::vector<Chunk> chunksOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    EXPECT_EQ(std::memcmp(bytes.data(), signature, 8), 0);
    std::vector<Chunk> chunks;
    for (size_t at = 8; at + 12 <= bytes.size();) {
        const uint32_t length = get32(&bytes[at]);
        Chunk chunk{std::string(bytes.begin() + ptrdiff_t(at) + 4, bytes.begin() + ptrdiff_t(at) + 8),
                    std::vector<uint8_t>(bytes.begin() + ptrdiff_t(at) + 8,
                                         bytes.begin() + ptrdiff_t(at + 8 + length))};
        EXPECT_EQ(get32(&bytes[at + 8 + length]), uint32_t(crc32(0, &bytes[at + 4], uInt(4 + length))))
            << chunk.type;
        chunks.push_back(std::move(chunk));
        at += 12 + length;
    }
    return chunks;
}

io::ImageRgba8 frame(uint32_t w, uint32_t h, int seed, bool grey) {
    io::ImageRgba8 image{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
    for (size_t p = 0; p < size_t(w) * h; ++p) {
        const uint8_t v = uint8_t((p * 37 + size_t(seed) * 101) % 251);
        image.pixels[p * 4] = v;
        image.pixels[p * 4 + 1] = grey ? v : uint8_t(v / 2);
        image.pixels[p * 4 + 2] = grey ? v : uint8_t(255 - v);
        image.pixels[p * 4 + 3] = 255;
    }
    return image;
}

// The frame's raw scanlines from the deflated data, unfiltered (Paeth only, as the writer uses).
std::vector<uint8_t> unfiltered(const std::vector<uint8_t>& deflated, uint32_t w, uint32_t h,
                                size_t channels) {
    std::vector<uint8_t> raw((w * channels + 1) * h);
    uLongf size = uLongf(raw.size());
    EXPECT_EQ(uncompress(raw.data(), &size, deflated.data(), uLong(deflated.size())), Z_OK);
    std::vector<uint8_t> out(size_t(w) * h * channels);
    const size_t stride = size_t(w) * channels;
    for (uint32_t y = 0; y < h; ++y) {
        EXPECT_EQ(raw[y * (stride + 1)], 4) << "row " << y << " is not Paeth-filtered";
        for (size_t i = 0; i < stride; ++i) {
            const int a = i >= channels ? out[y * stride + i - channels] : 0;
            const int b = y > 0 ? out[(y - 1) * stride + i] : 0;
            const int c = y > 0 && i >= channels ? out[(y - 1) * stride + i - channels] : 0;
            const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
            const int predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
            out[y * stride + i] = uint8_t(raw[y * (stride + 1) + 1 + i] + predictor);
        }
    }
    return out;
}

// Whole rates are 1/N s; the video rates as typed are exact fractions; anything else the nearest fraction
// of 16-bit terms; and what is written is what a player reads back from each fcTL.
TEST(Apng, FrameDelaysAreExactFractionsOfASecond) {
    const std::pair<double, io::FrameDelay> cases[] = {
        {12, {1, 12}},         {1, {1, 1}},          {1000, {1, 1000}},   {7.5, {2, 15}},
        {23.976, {125, 2997}}, {29.97, {100, 2997}}, {59.94, {50, 2997}}, {24000.0 / 1001.0, {1001, 24000}},
    };
    for (const auto& [fps, delay] : cases) {
        const io::FrameDelay got = io::frameDelay(fps);
        EXPECT_EQ(got, delay) << fps << " fps gave " << got.numerator << "/" << got.denominator;
    }
    // An irrational rate: the simplest fraction within a float's precision (a part in 10^7).
    const io::FrameDelay pi = io::frameDelay(3.14159265358979);
    EXPECT_NEAR(double(pi.numerator) / pi.denominator, 1 / 3.14159265358979, 1e-7 / 3.14159265358979);
    EXPECT_THROW(io::frameDelay(0.5), Error);
    EXPECT_THROW(io::frameDelay(std::numeric_limits<double>::quiet_NaN()), Error);

    TempDir dir;
    std::vector<io::ImageRgba8> frames = {frame(3, 2, 1, true), frame(3, 2, 2, true)};
    io::writeApng(dir / "ntsc.png", frames, {29.97, 0});
    for (const Chunk& c : chunksOf(dir / "ntsc.png"))
        if (c.type == "fcTL") {
            EXPECT_EQ(get16(c.data.data() + 20), 100u);
            EXPECT_EQ(get16(c.data.data() + 22), 2997u);
        }
}

TEST(Apng, FramesInOrderFirstFrameForEveryReaderGreyStoredAsGrey) {
    TempDir dir;
    std::vector<io::ImageRgba8> frames = {frame(7, 5, 1, true), frame(7, 5, 2, true), frame(7, 5, 3, true)};
    io::writeApng(dir / "a.png", frames, {10, 0});
    // Any PNG reader: the first frame, exactly.
    io::ImageRgba8 first = io::readPng(dir / "a.png");
    EXPECT_EQ(first.pixels, frames[0].pixels);
    std::vector<Chunk> chunks = chunksOf(dir / "a.png");
    std::vector<std::string> types;
    for (const Chunk& c : chunks)
        types.push_back(c.type);
    EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "sRGB", "acTL", "fcTL", "IDAT", "fcTL", "fdAT", "fcTL",
                                               "fdAT", "IEND"}));
    EXPECT_EQ(chunks[0].data[9], 0) << "grey frames are stored as 8-bit grey";
    EXPECT_EQ(get32(chunks[2].data.data()), 3u);     // frames
    EXPECT_EQ(get32(chunks[2].data.data() + 4), 0u); // loops: forever
    // Sequence numbers run 0, 1, 2... over fcTL and fdAT; each frame's pixels come back.
    EXPECT_EQ(get32(chunks[3].data.data()), 0u);
    EXPECT_EQ(get32(chunks[5].data.data()), 1u);
    EXPECT_EQ(get32(chunks[6].data.data()), 2u);
    EXPECT_EQ(get32(chunks[7].data.data()), 3u);
    EXPECT_EQ(get32(chunks[8].data.data()), 4u);
    EXPECT_EQ(chunks[3].data[20] << 8 | chunks[3].data[21], 1); // delay 1 / 10 s
    EXPECT_EQ(chunks[3].data[22] << 8 | chunks[3].data[23], 10);
    for (int f = 1; f < 3; ++f) {
        const Chunk& data = chunks[size_t(4 + 2 * f)];
        std::vector<uint8_t> pixels = unfiltered({data.data.begin() + 4, data.data.end()}, 7, 5, 1);
        for (size_t p = 0; p < pixels.size(); ++p)
            ASSERT_EQ(pixels[p], frames[size_t(f)].pixels[p * 4]) << "frame " << f << " pixel " << p;
    }
}

TEST(Apng, ColourFramesAreRgbaAndSizesMustAgree) {
    TempDir dir;
    std::vector<io::ImageRgba8> frames = {frame(4, 3, 1, false), frame(4, 3, 2, false)};
    io::writeApng(dir / "c.png", frames, {});
    std::vector<Chunk> chunks = chunksOf(dir / "c.png");
    EXPECT_EQ(chunks[0].data[9], 6) << "colour is stored as RGBA";
    EXPECT_EQ(unfiltered(chunks[4].data, 4, 3, 4), frames[0].pixels);
    frames.push_back(frame(5, 3, 3, false));
    try {
        io::writeApng(dir / "bad.png", frames, {});
        ADD_FAILURE() << "frames of different sizes were written";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("frame 3 is 5x3, frame 1 4x3"), std::string::npos) << e.what();
    }
}

TEST(Apng, TheCommandAnimatesASequenceAndRefusesItsOwnInput) {
    TempDir dir;
    for (int f = 1; f <= 3; ++f)
        io::writePng(dir / ("f." + std::to_string(f) + ".png"), frame(6, 4, f, true));
    CliResult r =
        runCli({"animate", (dir / "f.@.png").string(), "-o", (dir / "anim.png").string(), "--fps", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("3 frames, 6x4, 5 fps"), std::string::npos) << r.out;
    EXPECT_EQ(io::readPng(dir / "anim.png").pixels, frame(6, 4, 1, true).pixels);
    r = runCli({"animate", (dir / "f.@.png").string(), "-o", (dir / "f.2.png").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("would overwrite its own input frame 2"), std::string::npos) << r.err;
}

} // namespace
} // namespace charcoal::testing
