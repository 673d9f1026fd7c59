// Tiny files whose headers claim huge images: each is refused before its pixels are allocated, so the
// command's peak memory stays far below what the header claims (docs/robustness.md).
#include "cli_runner.h"
#include "exr_test_files.h"
#include "offline/io/png.h"
#include "offline/raster/isolated_import.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>

#include <half.h>

#include <cstdio>
#include <limits>
#include <utility>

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

// --- The largest claims each format allows (issue #27's stress of the memory bound) -------------------
// For every kind of input, a file far under 1 MB whose header claims the most the format can say: each is
// refused by name, or handled, in under 1 GiB of peak memory (the child's, wait4's, with the importer's).

void putLittleEndian(std::string& bytes, size_t at, int32_t value) {
    for (int i = 0; i < 4; ++i)
        bytes[at + size_t(i)] = char((uint32_t(value) >> (8 * i)) & 0xff);
}

// Rewrites the box2i attribute `name` of an EXR header in place.
void patchBox(std::string& bytes, const std::string& name, Imath::Box2i box) {
    const std::string key = name + std::string(1, '\0') + "box2i" + std::string(1, '\0');
    const size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos) << name;
    const size_t value = at + key.size() + 4; // after the attribute's size
    putLittleEndian(bytes, value, box.min.x);
    putLittleEndian(bytes, value + 4, box.min.y);
    putLittleEndian(bytes, value + 8, box.max.x);
    putLittleEndian(bytes, value + 12, box.max.y);
}

// OpenEXR's windows are int32 boxes; its core library takes coordinates up to half the range either way.
TEST_F(HostileHeaders, TheLargestWindowsAnExrCanClaimAreRefusedInLittleMemory) {
    writeHeaderOnly(dir / "small.exr", 16, 16, kGBufferChannels, Imf::ZIP_COMPRESSION);
    const std::string original = readFile(dir / "small.exr");
    const int32_t most = std::numeric_limits<int32_t>::max() / 2 - 1;
    const Imath::Box2i huge({-most, -most}, {most, most});
    struct Claim {
        const char* file;
        bool data, display;
    };
    for (const Claim& claim :
         {Claim{"data.exr", true, false}, Claim{"display.exr", false, true}, Claim{"both.exr", true, true}}) {
        std::string bytes = original;
        if (claim.data) patchBox(bytes, "dataWindow", huge);
        if (claim.display) patchBox(bytes, "displayWindow", huge);
        writeFile(dir / claim.file, bytes);
        ASSERT_LT(bytes.size(), 1u << 20);
        CliResult composite =
            runCli({"composite", (dir / claim.file).string(), "-o", (dir / "out.png").string()});
        EXPECT_EQ(composite.exitCode, 1) << claim.file << ": " << composite.err;
        EXPECT_TRUE(contains(composite.err, quoted(dir / claim.file))) << composite.err;
        expectPeakBelow(composite, kPeakLimitKb);
        CliResult diff = runCli({"diff", (dir / claim.file).string(), (dir / "small.exr").string()});
        EXPECT_EQ(diff.exitCode, 4) << claim.file << ": " << diff.err;
        EXPECT_TRUE(contains(diff.err, quoted(dir / claim.file))) << diff.err;
        expectPeakBelow(diff, kPeakLimitKb);
    }
    expectNoOutput();
}

// PNG's sides are 31-bit: 2^31 - 1 each, 2^62 pixels claimed by a 70-byte file, into diff and animate.
TEST_F(HostileHeaders, TheLargestImageAPngCanClaimIsRefusedInLittleMemory) {
    io::writePng(dir / "small.png", {4, 4, std::vector<uint8_t>(64, 128)});
    std::string bytes = readFile(dir / "small.png");
    putBigEndian(bytes, 16, 0x7fffffffu);
    putBigEndian(bytes, 20, 0x7fffffffu);
    putBigEndian(bytes, 29, crc32(bytes.substr(12, 17)));
    writeFile(dir / "huge.png", bytes);
    CliResult diff = runCli({"diff", (dir / "huge.png").string(), (dir / "small.png").string()});
    EXPECT_EQ(diff.exitCode, 4) << diff.err;
    EXPECT_TRUE(contains(diff.err, quoted(dir / "huge.png"))) << diff.err;
    expectPeakBelow(diff, kPeakLimitKb);
    writeFile(dir / "f.0001.png", readFile(dir / "small.png"));
    writeFile(dir / "f.0002.png", bytes);
    CliResult animate = runCli({"animate", (dir / "f.####.png").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(animate.exitCode, 1) << animate.err;
    EXPECT_TRUE(contains(animate.err, quoted(dir / "f.0002.png"))) << animate.err;
    expectPeakBelow(animate, kPeakLimitKb);
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

// Each model format's counts at their largest, with a few bytes of body: the importer (in its child, under
// its address-space limit) must fail on the missing data, not reserve what the counts claim.
TEST_F(HostileHeaders, TheLargestCountsAModelCanClaimAreRefusedInLittleMemory) {
    if (!raster::importMemoryLimited()) GTEST_SKIP() << "no address-space limit under AddressSanitizer";
    std::string stl(80, ' ');
    stl += std::string("\xff\xff\xff\xff", 4); // 2^32 - 1 triangles
    stl += std::string(50, '\0');              // and one of them
    const std::vector<std::pair<std::string, std::string>> models = {
        {"counts.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4294967295\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 4294967295\n"
                       "property list uchar int vertex_indices\nend_header\n" +
                           std::string(64, '\0')},
        {"counts_ascii.ply", "ply\nformat ascii 1.0\nelement vertex 4294967295\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 4294967295\n"
                             "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                             "3 0 1 2\n"},
        {"counts.off", "OFF\n2147483647 2147483647 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
        {"counts.stl", stl},
    };
    for (const auto& [name, bytes] : models) {
        writeFile(dir / name, bytes);
        CliResult r = runCli({"render", (dir / name).string(), "-o", (dir / "out.png").string(), "-q"});
        EXPECT_EQ(r.exitCode, 1) << name << ": " << r.err;
        EXPECT_TRUE(contains(r.err, quoted(dir / name))) << r.err;
        expectPeakBelow(r, kPeakLimitKb);
        EXPECT_FALSE(std::filesystem::exists(dir / "out.png")) << name;
    }
}

// JSON claims no sizes, but a megabyte can nest a million deep or hold half a million values: presets and
// camera tracks both refuse either by name, in little memory.
TEST_F(HostileHeaders, AMegabyteOfJsonIsRefusedInLittleMemory) {
    const size_t megabyte = 1u << 20;
    std::string wide = "[";
    while (wide.size() < megabyte - 2)
        wide += "0,";
    wide += "0]";
    writeFile(dir / "deep.json", std::string(megabyte, '['));
    writeFile(dir / "wide.json", wide);
    writeTestExr(dir / "frame.exr", {TestPart{"",
                                              {normalChannel("N.X", 0), normalChannel("N.Y", 1),
                                               normalChannel("N.Z", 2), coverageChannel("A")}}});
    for (const char* json : {"deep.json", "wide.json"}) {
        const std::string file = (dir / json).string();
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{"presets", file},
              std::vector<std::string>{"composite", (dir / "frame.exr").string(), "-o",
                                       (dir / "out.png").string(), "--camera-track", file}}) {
            CliResult r = runCli(args);
            EXPECT_EQ(r.exitCode, 1) << args[0] << " " << json << ": " << r.err;
            EXPECT_TRUE(contains(r.err, quoted(dir / json))) << r.err;
            expectPeakBelow(r, kPeakLimitKb);
        }
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

} // namespace
} // namespace charcoal::testing
