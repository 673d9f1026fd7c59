// Files that are not what they claim: each is refused with a message naming the file and the problem.
#include "offline/io/exr_channels.h"

#include "charcoal/error.h"
#include "cli_runner.h"
#include "exr_test_files.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <half.h>

namespace charcoal::testing {
namespace {

std::string openError(const std::filesystem::path& path) {
    try {
        io::ExrFile file(path, 1);
        std::vector<io::ChannelTarget> targets;
        std::vector<float> sink(size_t(file.width()) * size_t(file.height()));
        for (const io::ExrChannel& channel : file.channels())
            targets.push_back({&channel, io::SampleType::Float, reinterpret_cast<char*>(sink.data()), 4,
                               4 * size_t(file.width()), 0});
        file.read(targets);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected charcoal::Error for " << path;
    return {};
}

std::vector<TestChannel> someChannels() {
    return {normalChannel("N.X", 0), normalChannel("N.Y", 1), normalChannel("N.Z", 2), uvChannel("uv.U", 0)};
}

class ExrInputs : public ::testing::Test {
protected:
    TempDir dir;
};

TEST_F(ExrInputs, MissingFile) {
    std::string message = openError(dir / "none.exr");
    EXPECT_NE(message.find("none.exr' does not exist"), std::string::npos) << message;
}

TEST_F(ExrInputs, NotAnExr) {
    writeFile(dir / "fake.exr", "\x89PNG\r\n\x1a\nnot an exr at all");
    std::string message = openError(dir / "fake.exr");
    EXPECT_NE(message.find("fake.exr' is not an OpenEXR file"), std::string::npos) << message;
    EXPECT_NE(message.find("magic number"), std::string::npos) << message;
    writeFile(dir / "empty.exr", "");
    EXPECT_NE(openError(dir / "empty.exr").find("is not an OpenEXR file"), std::string::npos);
}

TEST_F(ExrInputs, TruncatedPixelsAndHeader) {
    TestPart part{"", someChannels()};
    part.compression = Imf::NO_COMPRESSION; // many bytes of pixels, so the cut lands in them
    writeTestExr(dir / "t.exr", {part});
    std::string bytes = readFile(dir / "t.exr");
    writeFile(dir / "t.exr", bytes.substr(0, bytes.size() * 2 / 3));
    std::string message = openError(dir / "t.exr");
    EXPECT_NE(message.find("t.exr"), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    writeFile(dir / "h.exr", bytes.substr(0, 40)); // inside the header
    message = openError(dir / "h.exr");
    EXPECT_NE(message.find("cannot read EXR"), std::string::npos) << message;
    EXPECT_NE(message.find("h.exr"), std::string::npos) << message;
}

TEST_F(ExrInputs, ZeroSizedDataWindow) {
    writeTestExr(dir / "z.exr", {{"", someChannels()}});
    makeDataWindowEmpty(dir / "z.exr");
    std::string message = openError(dir / "z.exr");
    EXPECT_NE(message.find("z.exr"), std::string::npos) << message;
    EXPECT_NE(message.find("data window"), std::string::npos) << message;
    EXPECT_NE(message.find("at least one pixel"), std::string::npos) << message;
}

TEST_F(ExrInputs, DisplayWindowOverTheLimit) {
    // A wide display window costs nothing to write when the data window is small.
    Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(io::kMaxExrSide, 3));
    Imf::Header header(display, Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(1, 1)));
    header.channels().insert("R", Imf::Channel(Imf::HALF));
    std::vector<half> pixels(4, half(0.5f));
    Imf::FrameBuffer frameBuffer;
    frameBuffer.insert("R", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(pixels.data()), 2, 4));
    {
        Imf::OutputFile out((dir / "wide.exr").c_str(), header);
        out.setFrameBuffer(frameBuffer);
        out.writePixels(2);
    }
    std::string message = openError(dir / "wide.exr");
    EXPECT_NE(message.find("display window 16385x4 exceeds the limit of 16384 pixels per side"),
              std::string::npos)
        << message;
}

// Found by fuzz_exr_gbuffer (fuzz/regressions): files of a few hundred bytes whose string attribute claims
// 1.8 GB, which OpenEXR's C++ library allocated while reading the header. The second one the core library
// reports but recovers from (it skips the attribute), so any report of the core check must refuse it.
TEST_F(ExrInputs, AttributeLargerThanTheFile) {
    const std::filesystem::path regressions = std::filesystem::path(CHARCOAL_TEST_DATA_DIR) / ".." / ".." /
                                              "fuzz" / "regressions" / "fuzz_exr_gbuffer";
    const std::pair<const char*, const char*> cases[] = {
        {"string_attribute_1868693506_bytes.exr", "Invalid size 1868693505"},
        {"string_attribute_skipped_by_core.exr", "Invalid size 1970234369"}};
    for (const auto& [name, expected] : cases) {
        const std::filesystem::path path = regressions / name;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        std::string message = openError(path);
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    }
}

} // namespace
} // namespace charcoal::testing
