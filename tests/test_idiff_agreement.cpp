// charcoal diff's figures against OpenImageIO's idiff on real renders: mean, RMS, peak SNR and max
// error within 1 %, the worst pixel at the same place. Skipped (with a message) without idiff
// (Debian: openimageio-tools, installed by scripts/install-deps.sh).
#include "cli_runner.h"
#include "image_test_helpers.h"

#include "offline/io/exr_image.h"
#include "offline/io/png.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>

namespace charcoal::testing {
namespace {

const char* const kBunny = "/usr/share/glmark2/models/bunny.obj";

struct Figures {
    double mean = -1, rms = -1, psnr = -1, max = -1;
    int x = -1, y = -1;
    std::string channel;
};

bool haveIdiff() {
    return std::system("command -v idiff >/dev/null 2>&1") == 0;
}

std::string capture(const std::string& command) {
    std::string out;
    std::FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
        out.append(buffer, n);
    pclose(pipe);
    return out;
}

double match(const std::string& text, const std::string& pattern) {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern))) return -1;
    return std::stod(m[1]);
}

//   Mean error = 0.00317244 / RMS error = ... / Peak SNR = ... / Max error  = 0.0470588 @ (105, 51, R)
Figures idiff(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::string out = capture("idiff -v '" + a.string() + "' '" + b.string() + "' 2>&1");
    Figures f{match(out, R"(Mean error = ([0-9.e+-]+))"), match(out, R"(RMS error = ([0-9.e+-]+))"),
              match(out, R"(Peak SNR = ([0-9.e+-]+))"), match(out, R"(Max error  = ([0-9.e+-]+))")};
    std::smatch m;
    if (std::regex_search(out, m, std::regex(R"(@ \((\d+), (\d+), (\w+)\))")))
        f.x = std::stoi(m[1]), f.y = std::stoi(m[2]), f.channel = m[3];
    EXPECT_GE(f.mean, 0) << "cannot read idiff's report:\n" << out;
    return f;
}

Figures ours(const std::filesystem::path& a, const std::filesystem::path& b) {
    CliResult r = runCli({"diff", a.string(), b.string()});
    EXPECT_LE(r.exitCode, 2) << r.err;
    Figures f{match(r.out, R"(mean error +([0-9.e+-]+))"), match(r.out, R"(RMS error +([0-9.e+-]+))"),
              match(r.out, R"(peak SNR +([0-9.e+-]+))"), match(r.out, R"(max error +([0-9.e+-]+))")};
    std::smatch m;
    if (std::regex_search(r.out, m, std::regex(R"(at \((\d+), (\d+)\) channel (\w+))")))
        f.x = std::stoi(m[1]), f.y = std::stoi(m[2]), f.channel = m[3];
    return f;
}

void expectAgreement(const std::string& pair, const std::filesystem::path& a,
                     const std::filesystem::path& b) {
    Figures theirs = idiff(a, b), mine = ours(a, b);
    auto close = [](double x, double y) { return std::fabs(x - y) <= 0.01 * std::fabs(y); };
    EXPECT_TRUE(close(mine.mean, theirs.mean))
        << pair << " mean " << mine.mean << " vs idiff " << theirs.mean;
    EXPECT_TRUE(close(mine.rms, theirs.rms)) << pair << " RMS " << mine.rms << " vs idiff " << theirs.rms;
    EXPECT_TRUE(close(mine.psnr, theirs.psnr))
        << pair << " PSNR " << mine.psnr << " vs idiff " << theirs.psnr;
    EXPECT_TRUE(close(mine.max, theirs.max)) << pair << " max " << mine.max << " vs idiff " << theirs.max;
    EXPECT_EQ(mine.x, theirs.x) << pair;
    EXPECT_EQ(mine.y, theirs.y) << pair;
    EXPECT_EQ(mine.channel, theirs.channel) << pair;
    std::printf(
        "%-34s mean %-11.6g (idiff %-11.6g) RMS %-11.6g (%-11.6g) PSNR %-8.5g (%-8.5g) max %-9.6g (%-9.6g) "
        "at %d,%d %s\n",
        pair.c_str(), mine.mean, theirs.mean, mine.rms, theirs.rms, mine.psnr, theirs.psnr, mine.max,
        theirs.max, mine.x, mine.y, mine.channel.c_str());
}

class IdiffAgreement : public ::testing::Test {
protected:
    void SetUp() override {
        if (!haveIdiff())
            GTEST_SKIP() << "idiff is not installed (apt-get install openimageio-tools): skipped";
    }
    void renderTo(const std::string& name, const std::vector<std::string>& extra = {}) {
        std::vector<std::string> args{"render", kBunny,    "-o", (dir / name).string(),
                                      "--size", "256x256", "-q"};
        args.insert(args.end(), extra.begin(), extra.end());
        CliResult r = runCli(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    TempDir dir;
};

TEST_F(IdiffAgreement, EightBitRenders) {
    renderTo("default.png");
    renderTo("ratio.png", {"--ratio", "0.65"});
    renderTo("seed.png", {"--seed", "2"});
    renderTo("paper.png", {"--paper-relief", "0.8"});
    expectAgreement("8-bit PNG, --ratio 0.65", dir / "ratio.png", dir / "default.png");
    expectAgreement("8-bit PNG, --seed 2", dir / "seed.png", dir / "default.png");
    expectAgreement("8-bit PNG, --paper-relief 0.8", dir / "paper.png", dir / "default.png");
}

TEST_F(IdiffAgreement, HalfFloatExrRendersAndSixteenBitPngs) {
    renderTo("default.exr");
    renderTo("alpha.exr", {"--alpha", "2.1"});
    expectAgreement("half EXR, --alpha 2.1", dir / "alpha.exr", dir / "default.exr");
    // The same renders as 16-bit PNGs (linear values scaled, not encoded: any 16-bit data will do).
    for (const char* name : {"default", "alpha"}) {
        io::ImageRgbaFloat exr = io::readExrRgba(dir / (std::string(name) + ".exr"));
        io::ImageRgba16 png{exr.width, exr.height, {}};
        for (float v : exr.pixels)
            png.pixels.push_back(uint16_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535)));
        io::writePng16(dir / (std::string(name) + "16.png"), png);
    }
    expectAgreement("16-bit PNG, --alpha 2.1", dir / "alpha16.png", dir / "default16.png");
}

TEST_F(IdiffAgreement, PngsWithPartialAlpha) {
    // Both tools associate alpha on reading a PNG, on the file's integers. One white-on-black pixel makes
    // the worst error unique, so both must name the same place.
    writeRgba8(dir / "a.png", 64, 48, [](uint32_t x, uint32_t y) {
        Pixel8 p = patternPixel(x, y);
        p[3] = uint8_t((x * 4 + y * 3) % 200 + 20);
        return x == 20 && y == 10 ? Pixel8{255, 255, 255, 255} : p;
    });
    writeRgba8(dir / "b.png", 64, 48, [](uint32_t x, uint32_t y) {
        Pixel8 p = patternPixel(x + (y % 3 == 0), y);
        p[3] = uint8_t((x * 4 + y * 3) % 200 + 20 + (x % 5 == 0 ? 9 : 0));
        return x == 20 && y == 10 ? Pixel8{0, 0, 0, 255} : p;
    });
    expectAgreement("8-bit PNG with alpha, synthetic", dir / "a.png", dir / "b.png");
}

} // namespace
} // namespace charcoal::testing
