// `charcoal diff` as CI runs it: exit codes, the report block, JSON, --help.
#include "cli_runner.h"
#include "image_test_helpers.h"

#include <gtest/gtest.h>

#include <limits>

#include <sys/stat.h>

namespace charcoal::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

class DiffCli : public ::testing::Test {
protected:
    void SetUp() override {
        writeRgba8(dir / "golden.png", 8, 6, patternPixel);
        writeRgba8(dir / "same.png", 8, 6, patternPixel);
        writeRgba8(dir / "one.png", 8, 6, [](uint32_t x, uint32_t y) {
            Pixel8 p = patternPixel(x, y);
            if (x == 5 && y == 3) p[1] = uint8_t(p[1] + 40);
            return p;
        });
    }
    CliResult diff(std::vector<std::string> args) {
        args.insert(args.begin(), "diff");
        return runCli(args);
    }
    std::string path(const std::string& name) const { return (dir / name).string(); }
    TempDir dir;
};

TEST_F(DiffCli, IdenticalImagesPass) {
    CliResult r = diff({path("same.png"), path("golden.png")});
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "charcoal diff: PASS")) << r.out;
    EXPECT_TRUE(contains(r.out, "mean error      0\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "peak SNR        inf dB")) << r.out;
    EXPECT_TRUE(contains(r.out, "driver ")) << r.out;
}

TEST_F(DiffCli, OneChangedPixelFailsWarnsOrPassesByThreshold) {
    CliResult fail = diff({path("one.png"), path("golden.png"), "--diff", path("heat.png")});
    EXPECT_EQ(fail.exitCode, 2) << fail.out << fail.err;
    EXPECT_TRUE(contains(fail.out, "charcoal diff: FAILURE")) << fail.out;
    EXPECT_TRUE(contains(fail.out, "max error       0.156863 at (5, 3) channel G")) << fail.out;
    EXPECT_TRUE(contains(fail.out, "over fail       1 pixels (2.08%)")) << fail.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "heat.png"));
    CliResult warn = diff({path("one.png"), path("golden.png"), "--fail", "0.2"});
    EXPECT_EQ(warn.exitCode, 1) << warn.out;
    EXPECT_TRUE(contains(warn.out, "charcoal diff: WARNING")) << warn.out;
    CliResult pass =
        diff({path("one.png"), path("golden.png"), "--fail-percent", "2.1", "--warn-percent", "2.1"});
    EXPECT_EQ(pass.exitCode, 0) << pass.out;
    CliResult mean =
        diff({path("one.png"), path("golden.png"), "--fail", "1", "--warn", "1", "--fail-mean", "0.0001"});
    EXPECT_EQ(mean.exitCode, 2) << mean.out; // mean 0.156863 / 192 = 0.00082
}

TEST_F(DiffCli, IdiffSpellingsRunUnchanged) {
    // A CI line written for OpenImageIO's idiff, as it is: thresholds, the difference image, -q.
    CliResult fail = diff({path("one.png"), path("golden.png"), "-fail", "0.02", "-failpercent", "1", "-warn",
                           "0.004", "-warnpercent", "0.5", "-o", path("idiff.png")});
    EXPECT_EQ(fail.exitCode, 2) << fail.out << fail.err; // 1 pixel of 48 is 2.08 % > 1 %
    EXPECT_TRUE(std::filesystem::exists(dir / "idiff.png"));
    CliResult pass = diff(
        {path("one.png"), path("golden.png"), "-fail", "0.02", "-failpercent", "3", "-warnpercent", "3"});
    EXPECT_EQ(pass.exitCode, 0) << pass.out << pass.err;
    // -hardfail: the one pixel's error (0.157) alone fails the comparison the percentages let pass.
    CliResult hard = diff({path("one.png"), path("golden.png"), "-fail", "0.02", "-failpercent", "3",
                           "-warnpercent", "3", "-hardfail", "0.1"});
    EXPECT_EQ(hard.exitCode, 2) << hard.out;
    EXPECT_TRUE(contains(hard.out, "hard fail       max error 0.156863; fails above 0.1")) << hard.out;
    EXPECT_EQ(diff({path("one.png"), path("golden.png"), "-failpercent", "3", "-warnpercent", "3",
                    "-hardwarn", "0.1"})
                  .exitCode,
              1);
    // -q: the verdict is the exit status alone, as idiff -q.
    CliResult quiet = diff({path("one.png"), path("golden.png"), "-q"});
    EXPECT_EQ(quiet.exitCode, 2);
    EXPECT_EQ(quiet.out, "");
    EXPECT_EQ(quiet.err, "");
    // idiff options we have no equivalent for are refused by name, never misread as -f -a -i -l.
    CliResult perceptual = diff({path("one.png"), path("golden.png"), "-p"});
    EXPECT_EQ(perceptual.exitCode, 64);
    EXPECT_TRUE(contains(perceptual.err, "charcoal diff: error: idiff's -p has no equivalent"))
        << perceptual.err;
}

TEST_F(DiffCli, SizeAndChannelMismatchesExitThreeNamingBothImages) {
    writeRgba8(dir / "small.png", 4, 4, patternPixel);
    CliResult size = diff({path("small.png"), path("golden.png")});
    EXPECT_EQ(size.exitCode, 3);
    EXPECT_TRUE(contains(size.err, "small.png' is 4x4")) << size.err;
    EXPECT_TRUE(contains(size.err, "golden.png' is 8x6")) << size.err;
    writeRgb8(dir / "rgb.png", 8, 6, patternPixel);
    CliResult channels = diff({path("rgb.png"), path("golden.png")});
    EXPECT_EQ(channels.exitCode, 3);
    EXPECT_TRUE(contains(channels.err, "rgb.png' is R,G,B,")) << channels.err;
    EXPECT_TRUE(contains(channels.err, "golden.png' is R,G,B,A")) << channels.err;
    EXPECT_EQ(diff({path("rgb.png"), path("golden.png"), "--channels", "R,G,B"}).exitCode, 0);
}

TEST_F(DiffCli, UnreadableInputsExitFour) {
    writeFile(dir / "corrupt.png", readFile(dir / "golden.png").substr(0, 60));
    CliResult corrupt = diff({path("corrupt.png"), path("golden.png")});
    EXPECT_EQ(corrupt.exitCode, 4);
    EXPECT_TRUE(contains(corrupt.err, "corrupt.png")) << corrupt.err;
    CliResult missing = diff({path("golden.png"), path("nothing.png")});
    EXPECT_EQ(missing.exitCode, 4);
    EXPECT_TRUE(contains(missing.err, "nothing.png")) << missing.err;
    EXPECT_EQ(diff({path("golden.png"), path("golden.png"), "--channels", "Z"}).exitCode, 4);
    // A FIFO with no writer (issue #27) once hung diff in open(); a directory or a device is no image either.
    ASSERT_EQ(mkfifo((dir / "fifo.png").c_str(), 0600), 0);
    for (const std::string& special : {path("fifo.png"), dir.path().string(), std::string("/dev/zero")}) {
        CliResult r = diff({special, path("golden.png")});
        EXPECT_EQ(r.exitCode, 4) << special << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "not a regular file")) << r.err;
    }
    EXPECT_EQ(diff({path("one.png"), path("golden.png"), "--diff", path("no/such/dir/heat.png")}).exitCode,
              4);
}

// An all-NaN EXR against a real one (issue #27): once "mean error 0, PSNR inf" and a PASS with every pixel
// allowed to fail. Now a failure whatever the thresholds, its non-finite pixels counted by name.
TEST_F(DiffCli, NaNAgainstARealImageFailsWhateverTheThresholds) {
    writeExr(dir / "nan.exr", 8, 6, {"R", "G", "B"}, false,
             [](uint32_t, uint32_t, size_t) { return std::numeric_limits<float>::quiet_NaN(); });
    writeExr(dir / "real.exr", 8, 6, {"R", "G", "B"}, false, [](uint32_t, uint32_t, size_t) { return 0.5f; });
    CliResult r = diff({path("nan.exr"), path("real.exr"), "--fail-percent", "100", "--warn-percent", "100",
                        "--fail-mean", "0.001"});
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "charcoal diff: FAILURE")) << r.out;
    EXPECT_TRUE(contains(r.out, "non-finite      48 pixels (100%) with a NaN or infinity in one image only"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "mean error      0 (over the finite samples)")) << r.out;
    CliResult json = diff({path("real.exr"), path("nan.exr"), "--json"});
    EXPECT_EQ(json.exitCode, 2) << json.out;
    EXPECT_TRUE(contains(json.out, "\"non_finite_pixels\": 48")) << json.out;
    EXPECT_EQ(diff({path("nan.exr"), path("nan.exr")}).exitCode, 0); // NaN matches NaN, as in idiff
}

// A 1-bit 16384x16384 PNG of a few KB (issue #27) decoded to 4 GB in diff (74 s), and animate over such
// frames died of bad_alloc after decoding them all. Refused from the header, in a few MB.
TEST_F(DiffCli, APngBombIsRefusedBeforeItsPixelsAreAllocated) {
    writeBlankBilevel(dir / "bomb.png", 16384, 16384);
    ASSERT_LT(std::filesystem::file_size(dir / "bomb.png"), 64u << 10);
    CliResult r = diff({path("bomb.png"), path("golden.png")});
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_TRUE(contains(r.err, "bomb.png': its")) << r.err;
    EXPECT_TRUE(contains(r.err, "a decompression bomb, not a picture")) << r.err;
    std::printf("peak RSS %ld MiB\n", r.peakRssKb / 1024);
    EXPECT_LT(r.peakRssKb, 256L << 10);
    for (int frame = 1; frame <= 3; ++frame)
        std::filesystem::copy_file(dir / "bomb.png", dir / ("turn." + std::to_string(frame) + ".png"));
    CliResult animate = runCli({"animate", path("turn.#.png"), "-o", path("turn.png")});
    EXPECT_EQ(animate.exitCode, 1) << animate.err;
    EXPECT_TRUE(contains(animate.err, "a decompression bomb")) << animate.err;
    EXPECT_LT(animate.peakRssKb, 256L << 10);
    EXPECT_FALSE(std::filesystem::exists(dir / "turn.png"));
}

TEST_F(DiffCli, UsageErrorsExitSixtyFourNeverAVerdict) {
    EXPECT_EQ(diff({path("golden.png")}).exitCode, 64);
    EXPECT_EQ(diff({path("golden.png"), path("same.png"), "--fail", "x"}).exitCode, 64);
    EXPECT_EQ(diff({path("golden.png"), path("same.png"), "--fail-percent", "101"}).exitCode, 64);
    EXPECT_EQ(diff({path("golden.png"), path("same.png"), "--metric", "ssim"}).exitCode, 64);
    EXPECT_EQ(diff({path("golden.png"), path("same.png"), "--channels", "R,,G"}).exitCode, 64);
    EXPECT_EQ(diff({path("golden.png"), path("same.png"), "--frobnicate"}).exitCode, 64);
    // A heat map that cannot be a PNG is known from the command line alone: 64, as a wrong output
    // extension is for every command, not 4 (a file error).
    CliResult jpg = diff({path("golden.png"), path("one.png"), "--diff", path("dh.jpg")});
    EXPECT_EQ(jpg.exitCode, 64) << jpg.err;
    EXPECT_NE(jpg.err.find("--diff '" + path("dh.jpg") + "': the heat map is a PNG, expected a .png file"),
              std::string::npos)
        << jpg.err;
    EXPECT_FALSE(std::filesystem::exists(path("dh.jpg")));
}

TEST_F(DiffCli, JsonCarriesTheFiguresAndTheDriver) {
    CliResult r = diff({path("one.png"), path("golden.png"), "--json"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    for (const char* key :
         {"\"verdict\": \"FAILURE\"", "\"exit_code\": 2", "\"metric\": \"numeric\"",
          "\"max_error\": 0.156862", "\"worst_pixel\": {\"x\": 5, \"y\": 3, \"channel\": \"G\"",
          "\"pixels_over_fail\": 1,", "\"fraction_over_fail\": 0.0208333", "\"flip\": null", "\"driver\": "})
        EXPECT_TRUE(contains(r.out, key)) << key << "\n" << r.out;
    CliResult flip = diff({path("one.png"), path("golden.png"), "--json", "--metric", "flip"});
    EXPECT_EQ(flip.exitCode, 2) << flip.err;
    for (const char* key : {"\"metric\": \"flip\"", "\"flip\": {\"mean\": ", "\"pixels_per_degree\": 67.02"})
        EXPECT_TRUE(contains(flip.out, key)) << key << "\n" << flip.out;
    // On this machine there is a Vulkan driver (the render tests need it); without one the field is null.
    EXPECT_TRUE(contains(r.out, "\"driver\": {\"device\": ") || contains(r.out, "\"driver\": null")) << r.out;
    CliResult error = diff({path("golden.png"), path("nothing.png"), "--json"});
    EXPECT_EQ(error.exitCode, 4);
    EXPECT_TRUE(contains(error.out, "\"verdict\": \"ERROR\"")) << error.out;
}

TEST_F(DiffCli, HelpDocumentsEveryFlagAndExitCode) {
    CliResult r = runCli({"diff", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char* part :
         {"--fail T", "--fail-percent P", "--warn T", "--warn-percent P", "--fail-mean M", "--metric NAME",
          "--ppd N", "--channels LIST", "--diff FILE", "--json", "  0   PASS", "  1   WARNING",
          "  2   FAILURE", "  3   the images cannot be compared", "  4   an image", "  64  usage error"})
        EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
    EXPECT_TRUE(contains(runCli({"--help"}).out, "diff")) << "diff missing from charcoal --help";
}

} // namespace
} // namespace charcoal::testing
