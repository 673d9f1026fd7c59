// Tiny files whose headers claim huge images: each is refused before its pixels are allocated, so the
// command's peak memory stays far below what the header claims (docs/robustness.md).
#include "cli_runner.h"
#include "offline/io/png.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>

#include <half.h>

#include <cstdio>

namespace charcoal::testing {
namespace {

constexpr long kPeakLimitKb = 1 << 20; // 1 GiB

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// 'PATH' as messages quote it (appended: GCC 12 warns falsely, -Wrestrict, on "'" + s + "'").
std::string quoted(const std::filesystem::path& path) {
    std::string text = "'";
    text += path.string();
    text += "'";
    return text;
}

// Prints the figure too: docs/robustness.md quotes it.
void expectPeakBelow(const CliResult& r, long limitKb) {
    std::printf("peak RSS %ld MiB (limit %ld MiB)\n", r.peakRssKb / 1024, limitKb / 1024);
    EXPECT_LT(r.peakRssKb, limitKb) << "peak RSS " << r.peakRssKb << " KiB";
}

// An EXR header and its chunk table, no pixels: what OpenEXR leaves when a render dies right after
// opening its output (the table's offsets are still zero).
void writeHeaderOnly(const std::filesystem::path& path, int width, int height,
                     const std::vector<std::string>& channels, Imf::Compression compression) {
    Imf::Header header(width, height);
    header.compression() = compression;
    for (const std::string& name : channels)
        header.channels().insert(name, Imf::Channel(Imf::HALF));
    Imf::OutputFile file(path.c_str(), header); // closed without writing a line
}

const std::vector<std::string> kGBufferChannels = {"A", "N.X", "N.Y", "N.Z", "uv.U", "uv.V"};

std::vector<std::string> manyChannels(int count) {
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i)
        names.push_back("layer" + std::to_string(i / 3) + "." + "XYZ"[i % 3]);
    return names;
}

class HostileHeaders : public ::testing::Test {
protected:
    TempDir dir;

    void expectNoOutput() const {
        for (const std::string& name : dir.files())
            EXPECT_TRUE(name.ends_with(".exr") && !contains(name, ".tmp-")) << "left behind: " << name;
    }
};

TEST_F(HostileHeaders, HeaderOnly16kExrIntoComposite) {
    writeHeaderOnly(dir / "h.exr", 16384, 16384, kGBufferChannels, Imf::NO_COMPRESSION);
    EXPECT_LT(std::filesystem::file_size(dir / "h.exr"), 140u * 1024);
    CliResult r = runCli({"composite", (dir / "h.exr").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, quoted(dir / "h.exr"))) << r.err;
    EXPECT_TRUE(contains(r.err, "pixel data is missing")) << r.err;
    expectPeakBelow(r, kPeakLimitKb);
    expectNoOutput();
}

// --keep-going opens the device and decodes each frame: four failures must not add up.
TEST_F(HostileHeaders, KeepGoingOverHeaderOnlyFramesDoesNotAccumulate) {
    for (int frame = 1; frame <= 4; ++frame)
        writeHeaderOnly(dir / ("h.000" + std::to_string(frame) + ".exr"), 16384, 16384, kGBufferChannels,
                        Imf::NO_COMPRESSION);
    CliResult r = runCli({"composite", (dir / "h.####.exr").string(), "-o", (dir / "o.####.png").string(),
                          "--keep-going", "--progress", "none"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.out, "4 frames: 0 done, 0 skipped, 4 failed")) << r.out;
    expectPeakBelow(r, kPeakLimitKb);
    expectNoOutput();
}

TEST_F(HostileHeaders, ThreeHundredChannel2kExrIntoDiff) {
    writeHeaderOnly(dir / "a.exr", 2048, 2048, manyChannels(303), Imf::ZIP_COMPRESSION);
    writeHeaderOnly(dir / "b.exr", 2048, 2048, manyChannels(303), Imf::ZIP_COMPRESSION);
    EXPECT_LT(std::filesystem::file_size(dir / "a.exr"), 32u * 1024);
    CliResult r = runCli({"diff", (dir / "a.exr").string(), (dir / "b.exr").string()});
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_TRUE(contains(r.err, quoted(dir / "a.exr"))) << r.err;
    EXPECT_TRUE(contains(r.err, "pixel data is missing")) << r.err;
    expectPeakBelow(r, kPeakLimitKb);
}

TEST_F(HostileHeaders, HundredThousandSquaredHeaderIntoCompositeAndDiff) {
    writeHeaderOnly(dir / "big.exr", 100000, 100000, kGBufferChannels, Imf::ZIP_COMPRESSION);
    CliResult composite = runCli({"composite", (dir / "big.exr").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(composite.exitCode, 1) << composite.err;
    EXPECT_TRUE(contains(composite.err, "exceeds the limit of 16384 pixels per side")) << composite.err;
    expectPeakBelow(composite, kPeakLimitKb);
    CliResult diff = runCli({"diff", (dir / "big.exr").string(), (dir / "big.exr").string()});
    EXPECT_EQ(diff.exitCode, 4) << diff.err;
    EXPECT_TRUE(contains(diff.err, "exceeds the limit of 16384 pixels per side")) << diff.err;
    EXPECT_FALSE(contains(diff.err, "bad_alloc")) << diff.err;
    expectPeakBelow(diff, kPeakLimitKb);
    expectNoOutput();
}

// PNG's CRC-32 (ISO 3309), for chunks the test rewrites.
uint32_t crc32(const std::string& bytes) {
    uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void putBigEndian(std::string& bytes, size_t at, uint32_t value) {
    for (int i = 0; i < 4; ++i)
        bytes[at + size_t(i)] = char((value >> (24 - 8 * i)) & 0xff);
}

// A real 4x4 PNG whose IHDR now claims 16384x16384: 2 GiB of RGBA16 that its few bytes cannot hold.
// A G-buffer EXR whose data window is the one pixel (100, 100), in the display window (0, 0)-(maxX, maxY).
void writeOnePixelExr(const std::filesystem::path& path, int maxX, int maxY) {
    Imf::Header header(Imath::Box2i({0, 0}, {maxX, maxY}), Imath::Box2i({100, 100}, {100, 100}));
    std::vector<float> value(kGBufferChannels.size(), 0.5f);
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < kGBufferChannels.size(); ++c) {
        header.channels().insert(kGBufferChannels[c], Imf::Channel(Imf::FLOAT));
        // The one pixel at (100, 100): OpenEXR addresses base + x * xStride + y * yStride.
        char* base = reinterpret_cast<char*>(&value[c]) - 100 * sizeof(float) - 100 * sizeof(float);
        frame.insert(kGBufferChannels[c], Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(1);
}

// Issue #27: a 1x1 data window in an 8192x8192 display window took composite 75 s and 7.5 GB (16384x16384
// ran out of device memory with a message naming neither the file nor the size). Refused from the header.
TEST_F(HostileHeaders, AHugeDisplayWindowRoundOnePixelIsRefusedNamingBoth) {
    writeOnePixelExr(dir / "window.exr", 8191, 8191);
    CliResult r = runCli({"composite", (dir / "window.exr").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(contains(r.err, quoted(dir / "window.exr") +
                                    ": display window 8192x8192 around a data window "
                                    "of 1x1"))
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    expectPeakBelow(r, kPeakLimitKb);
}

// Issue #27: a data window wholly outside the display window composited to blank paper, exit 0, no word.
// Still drawn (a crop set wrong is not damage), but said, with both windows.
TEST_F(HostileHeaders, ADataWindowOutsideTheDisplayWindowIsSaid) {
    writeOnePixelExr(dir / "outside.exr", 63, 47);
    CliResult r = runCli({"composite", (dir / "outside.exr").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "warning: " + quoted(dir / "outside.exr") +
                                    " holds no pixel of its picture: its data window (100, 100)-(100, 100), "
                                    "display window (0, 0)-(63, 47) do not meet"))
        << r.err;
}

TEST_F(HostileHeaders, PngClaiming16kIntoDiff) {
    io::writePng(dir / "small.png", {4, 4, std::vector<uint8_t>(64, 128)});
    std::string bytes = readFile(dir / "small.png");
    ASSERT_EQ(bytes.substr(12, 4), "IHDR");
    putBigEndian(bytes, 16, 16384);
    putBigEndian(bytes, 20, 16384);
    putBigEndian(bytes, 29, crc32(bytes.substr(12, 17)));
    writeFile(dir / "big.png", bytes);
    CliResult r = runCli({"diff", (dir / "big.png").string(), (dir / "small.png").string()});
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_TRUE(contains(r.err, "cannot hold the 16384x16384 image")) << r.err;
    expectPeakBelow(r, kPeakLimitKb);
}

// A complete file of 303 channels: --channels reads one of them, not all 303.
TEST_F(HostileHeaders, DiffReadsOnlyTheChannelsItCompares) {
    const int side = 1024;
    const std::vector<std::string> names = manyChannels(303);
    {
        Imf::Header header(side, side);
        header.compression() = Imf::ZIP_COMPRESSION;
        for (const std::string& name : names)
            header.channels().insert(name, Imf::Channel(Imf::HALF));
        // Every channel reads the same row of zeros (y stride 0): the file costs one row of memory to write.
        std::vector<half> zeros(side, half(0.0f));
        Imf::FrameBuffer frameBuffer;
        for (const std::string& name : names)
            frameBuffer.insert(name,
                               Imf::Slice(Imf::HALF, reinterpret_cast<char*>(zeros.data()), sizeof(half), 0));
        Imf::OutputFile file((dir / "wide.exr").c_str(), header);
        file.setFrameBuffer(frameBuffer);
        file.writePixels(side);
    }
    CliResult r =
        runCli({"diff", (dir / "wide.exr").string(), (dir / "wide.exr").string(), "--channels", "layer7.Y"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // All 303 channels as floats would be 303 * 1024^2 * 4 bytes = 1212 MiB per image.
    expectPeakBelow(r, 300 * 1024);
}

} // namespace
} // namespace charcoal::testing
