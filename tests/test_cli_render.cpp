// `charcoal render` and `charcoal textures` as a user runs them: good runs produce the file, bad input gets
// one clear message, a non-zero exit code, and leaves no file behind (nor changes an existing one).
#include "charcoal/params.h"
#include "cli_runner.h"
#include "offline/io/exr_image.h"
#include "offline/io/png.h"
#include "srgb_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <sys/stat.h>

namespace charcoal::testing {
namespace {

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

struct BadInput {
    const char* name;
    std::vector<std::string> args; // "{dir}" is replaced by the test's temp directory
    int exitCode;
    const char* message; // must appear in stderr
};

std::vector<std::string> substitute(std::vector<std::string> args, const TempDir& dir) {
    for (std::string& arg : args)
        if (size_t at = arg.find("{dir}"); at != std::string::npos) arg.replace(at, 5, dir.path().string());
    return args;
}

TEST(CliRender, WritesAPngAndAnExrUnderValidation) {
    TempDir dir;
    CliResult png =
        runCli({"render", kBunny, "-o", (dir / "bunny.png").string(), "--size", "96x64", "--validate"});
    ASSERT_EQ(png.exitCode, 0) << png.err;
    EXPECT_EQ(png.err, "") << "validation or other messages";
    io::ImageRgba8 image = io::readPng(dir / "bunny.png");
    EXPECT_EQ(image.width, 96u);
    EXPECT_EQ(image.height, 64u);
    CliResult exr = runCli({"render", kBunny, "-o", (dir / "bunny.exr").string(), "--size", "96x64", "-q"});
    ASSERT_EQ(exr.exitCode, 0) << exr.err;
    EXPECT_EQ(exr.out, "");
    EXPECT_EQ(readFile(dir / "bunny.exr").substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << "EXR magic";
    EXPECT_EQ(dir.files().size(), 2u) << "no temporary files left behind";
}

TEST(CliRender, BadInputIsRefusedAndWritesNothing) {
    const std::vector<BadInput> cases = {
        {"missing model", {"render", "{dir}/nope.obj", "-o", "{dir}/out.png"}, 1, "nope.obj"},
        {"corrupt model", {"render", "{dir}/corrupt.obj", "-o", "{dir}/out.png"}, 1, "corrupt.obj"},
        {"unknown extension", {"render", kBunny, "-o", "{dir}/out.jpg"}, 64, "unknown extension '.jpg'"},
        {"no extension", {"render", kBunny, "-o", "{dir}/out"}, 64, "no extension"},
        {"zero size", {"render", kBunny, "-o", "{dir}/out.png", "--size", "0x64"}, 64, "at least 1 pixel"},
        {"absurd size",
         {"render", kBunny, "-o", "{dir}/out.png", "--size", "100000x100000"},
         64,
         "at most 16384"},
        {"malformed size", {"render", kBunny, "-o", "{dir}/out.png", "--size", "big"}, 64, "WIDTHxHEIGHT"},
        {"output directory is a file",
         {"render", kBunny, "-o", "{dir}/corrupt.obj/out.png"},
         1,
         "not a directory"},
        {"ratio out of range",
         {"render", kBunny, "-o", "{dir}/out.png", "--ratio", "1.5"},
         64,
         "ratio = 1.5 is out of range [0, 1]"},
        {"malformed light", {"render", kBunny, "-o", "{dir}/out.png", "--light", "1,2"}, 64, "X,Y,Z"},
        {"zero light", {"render", kBunny, "-o", "{dir}/out.png", "--light", "0,0,0"}, 64, "no direction"},
        {"unknown flag", {"render", kBunny, "-o", "{dir}/out.png", "--smudge", "1"}, 64, "--smudge"},
        {"bad device",
         {"render", kBunny, "-o", "{dir}/out.png", "--device", "9", "--size", "8x8"},
         1,
         "--device 9 does not exist"},
        {"unknown paper",
         {"render", kBunny, "-o", "{dir}/out.png", "--paper", "blank"},
         64,
         "expected drawn or none"},
        {"ink layer of a debug view",
         {"render", kBunny, "-o", "{dir}/out.png", "--paper", "none", "--debug-view", "grain"},
         64,
         "--debug-view shows a stage of it instead"},
        {"textures alpha", {"textures", "--alpha", "9", "-o", "{dir}/t"}, 64, "alpha = 9"},
        {"device as the model", {"render", "/dev/zero", "-o", "{dir}/out.png"}, 1, "not a regular file"},
    };
    for (const BadInput& c : cases) {
        SCOPED_TRACE(c.name);
        TempDir dir;
        writeFile(dir / "corrupt.obj", "v 1 2\nf 1 2 3 4 5\nthis is not a mesh\n\x01\x02");
        CliResult result = runCli(substitute(c.args, dir));
        EXPECT_EQ(result.exitCode, c.exitCode) << result.err;
        EXPECT_NE(result.err.find(c.message), std::string::npos) << "stderr: " << result.err;
        EXPECT_EQ(dir.files(), std::vector<std::string>{"corrupt.obj"}) << "an output file appeared";
    }
}

// A FIFO as the model (issue #27): open() blocked before the importer's child and its time limit existed.
TEST(CliRender, AFifoModelIsRefusedBeforeItIsOpened) {
    TempDir dir;
    ASSERT_EQ(mkfifo((dir / "model.obj").c_str(), 0600), 0);
    CliResult result = runCli({"render", (dir / "model.obj").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(result.exitCode, 1) << result.err;
    EXPECT_NE(result.err.find("model.obj"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("not a regular file (it is a FIFO)"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

// `render --paper none` as `composite --paper none` (tests/test_ink_layer.cpp): the PNG's straight ink over
// the bare paper (the paper debug view's shade in the paper colour, display-referred) is the drawing
// within the two 8-bit roundings, of the ink's alpha and of the drawing (1/255 together), and the shade's
// in the half-float EXR (2^-11 near 1, an eighth of a step).
TEST(CliRender, PaperNoneIsTheInkThatOverTheBarePaperIsTheDrawing) {
    TempDir dir;
    auto render = [&](const char* name, std::vector<std::string> extra) {
        std::vector<std::string> args{"render", kBunny, "-o", (dir / name).string(), "--size", "96x64", "-q"};
        args.insert(args.end(), extra.begin(), extra.end());
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
    };
    render("drawing.png", {});
    render("ink.png", {"--paper", "none"});
    render("shade.exr", {"--debug-view", "paper"});
    const io::ImageRgba8 drawing = io::readPng(dir / "drawing.png"), ink = io::readPng(dir / "ink.png");
    const std::vector<float> shade = io::readExrRgba(dir / "shade.exr").pixels;
    ASSERT_EQ(drawing.pixels.size(), ink.pixels.size());
    ASSERT_EQ(shade.size(), ink.pixels.size());
    const charcoal::Params defaults;
    const float paperColor[] = {defaults.paperColor.x, defaults.paperColor.y, defaults.paperColor.z};
    double worst = 0;
    size_t partly = 0, bare = 0;
    for (size_t i = 0; i < ink.pixels.size() / 4; ++i) {
        const double alpha = ink.pixels[i * 4 + 3] / 255.0;
        partly += alpha > 0.0 && alpha < 1.0;
        bare += alpha == 0.0;
        const double linear = shade[i * 4];
        const double s = srgbFromLinear(linear);
        for (int c = 0; c < 3; ++c) {
            const double over = ink.pixels[i * 4 + c] / 255.0 * alpha + paperColor[c] * s * (1.0 - alpha);
            // The PNG clips the paper where its relief faces the light (a shade above 1).
            worst = std::max(worst, std::abs(std::min(over, 1.0) - drawing.pixels[i * 4 + c] / 255.0));
        }
    }
    std::printf(
        "ink over the bare paper against the drawing: worst %.2f/255; %zu pixels partly inked, %zu bare\n",
        worst * 255.0, partly, bare);
    EXPECT_LE(worst, 1.125 / 255.0);
    EXPECT_GT(partly, ink.pixels.size() / 4 / 10) << "the figure is partly inked, not opaque";
    EXPECT_GT(bare, ink.pixels.size() / 4 / 10) << "the background is no ink at all";
}

// Camera flags are checked as flags: a usage error (64) naming the flag, its value and its range, before
// the model is read (they were a "camera: ..." exit 1 from deep inside the run).
TEST(CliRender, OutOfRangeCameraFlagsAreUsageErrorsNamingTheFlagAndItsRange) {
    TempDir dir;
    const std::string out = (dir / "o.png").string();
    struct Case {
        const char* command;
        const char* flag;
        const char* value;
        const char* message;
    } cases[] = {
        {"render", "--fov", "180",
         "--fov 180: the vertical field of view must be between 1 and 170 degrees, "
         "exclusive"},
        {"render", "--fov", "0", "--fov 0: the vertical field of view must be between 1 and 170"},
        {"render", "--yaw", "nan", "--yaw nan: not a finite number; the camera's yaw must be between"},
        {"render", "--roll", "inf", "--roll inf: not a finite number"},
        {"render", "--pitch", "200000",
         "--pitch 200000: the camera's pitch must be between -100000 and 100000"},
        {"render", "--distance", "0.5",
         "--distance 0.5: expected 0 (fit the model) or a finite distance > 1"},
        {"gbuffer", "--fov", "180", "--fov 180: the vertical field of view"},
        {"sweep", "--distance", "0.5", "--distance 0.5: expected 0"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {c.command, kBunny, "-o", out, c.flag, c.value};
        if (std::string(c.command) == "gbuffer") args[3] = (dir / "o.exr").string();
        if (std::string(c.command) == "sweep") args.insert(args.end(), {"--vary", "ratio=0..1"});
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 64) << c.command << " " << c.flag << " " << c.value << ": " << r.err;
        EXPECT_NE(r.err.find(std::string("charcoal ") + c.command + ": error: " + c.message),
                  std::string::npos)
            << r.err;
    }
    EXPECT_TRUE(dir.files().empty());
    CliResult help = runCli({"render", "--help"});
    EXPECT_TRUE(help.out.find("between 1 and 170 exclusive") != std::string::npos) << help.out;
    EXPECT_TRUE(help.out.find("finite and > 1") != std::string::npos) << help.out;
}

TEST(CliRender, FailedRunLeavesAnExistingOutputUntouched) {
    TempDir dir;
    writeFile(dir / "out.png", "previous frame");
    CliResult result = runCli({"render", (dir / "missing.obj").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(readFile(dir / "out.png"), "previous frame");
    result = runCli({"render", kBunny, "-o", (dir / "out.png").string(), "--alpha", "0"});
    EXPECT_EQ(result.exitCode, 64);
    EXPECT_EQ(readFile(dir / "out.png"), "previous frame");
}

TEST(CliRender, NoVulkanDriverIsExitCodeTwoWithWhatToInstall) {
    // An ICD list naming a file that does not exist leaves the loader with no driver at all.
    TempDir dir;
    setenv("VK_ICD_FILENAMES", (dir / "none.json").c_str(), 1);
    setenv("VK_DRIVER_FILES", (dir / "none.json").c_str(), 1);
    CliResult result = runCli({"render", kBunny, "-o", (dir / "out.png").string(), "--size", "8x8"});
    unsetenv("VK_ICD_FILENAMES");
    unsetenv("VK_DRIVER_FILES");
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find("mesa-vulkan-drivers"), std::string::npos) << result.err;
    EXPECT_TRUE(dir.files().empty());
}

TEST(CliTextures, WritesThreePngsAndTheContrastNoiseIsWhiterAtTheBottom) {
    TempDir dir;
    CliResult result = runCli({"textures", "--alpha", "4.5", "-o", (dir / "t").string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    for (const char* name : {"random_noise.png", "contrast_noise.png", "paper_normals.png"})
        EXPECT_TRUE(std::filesystem::exists(dir / "t" / name)) << name;
    io::ImageRgba8 noise = io::readPng(dir / "t" / "contrast_noise.png");
    auto rowsMean = [&](uint32_t from, uint32_t to) {
        double sum = 0;
        for (uint32_t y = from; y < to; ++y)
            for (uint32_t x = 0; x < noise.width; ++x)
                sum += noise.pixels[(size_t(y) * noise.width + x) * 4];
        return sum / (double(to - from) * noise.width * 255.0);
    };
    uint32_t tenth = noise.height / 10;
    EXPECT_GT(rowsMean(noise.height - tenth, noise.height), rowsMean(0, tenth) + 0.3);
}

TEST(CliHelp, EveryCommandDocumentsItsFlags) {
    CliResult root = runCli({"--help"});
    EXPECT_EQ(root.exitCode, 0);
    EXPECT_NE(root.out.find("Exit status"), std::string::npos);
    CliResult render = runCli({"render", "--help"});
    EXPECT_EQ(render.exitCode, 0);
    for (const char* flag : {"--size",        "--yaw",         "--pitch",          "--distance",
                             "--light",       "--ambient",     "--oversaturation", "--alpha",
                             "--ratio",       "--u-scale",     "--v-scale",        "--grain-scale",
                             "--paper-scale", "--paper-light", "--paper-relief",   "--ink-color",
                             "--paper-color", "--seed",        "--device",         "--validate"})
        EXPECT_NE(render.out.find(flag), std::string::npos) << flag;
}

} // namespace
} // namespace charcoal::testing
