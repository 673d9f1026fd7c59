// The command line as a new user meets it (issue 12): output folders made and said, the size limit said up
// front, a progress bar that fits the terminal, defaults that agree with the pass, help that fits the
// command, no "frame 0" for a single file.
#include "cli_runner.h"
#include "offline/io/png.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Three frames of our own G-buffer, to composite.
void writeGBufferFrames(const TempDir& dir) {
    CliResult g = runCli({"gbuffer", kBunny, "--frames", "1-3", "--turntable", "--size", "48x32", "-q", "-o",
                          (dir / "gb" / "b.####.exr").string()});
    ASSERT_EQ(g.exitCode, 0) << g.err;
}

TEST(CliOutputs, MissingOutputDirectoriesAreCreatedAndSaid) {
    TempDir dir;
    CliResult render =
        runCli({"render", kBunny, "--size", "48x32", "-o", (dir / "a" / "b" / "r.png").string()});
    ASSERT_EQ(render.exitCode, 0) << render.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "a" / "b" / "r.png"));
    EXPECT_TRUE(contains(render.out, "(created " + (dir / "a").string() + "/)")) << render.out;

    CliResult gbuffer = runCli({"gbuffer", kBunny, "--frames", "1-2", "--size", "48x32", "-o",
                                (dir / "gb" / "b.####.exr").string()});
    ASSERT_EQ(gbuffer.exitCode, 0) << gbuffer.err;
    EXPECT_TRUE(contains(gbuffer.out, "(created " + (dir / "gb").string() + "/)")) << gbuffer.out;

    // The README's sequence: 'out/shot.####.png' into a directory that does not exist yet.
    CliResult composite = runCli({"composite", (dir / "gb" / "b.####.exr").string(), "--frames", "1-2", "-o",
                                  (dir / "out" / "shot.####.png").string()});
    ASSERT_EQ(composite.exitCode, 0) << composite.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "shot.0002.png"));
    EXPECT_TRUE(contains(composite.out, "(created " + (dir / "out").string() + "/)")) << composite.out;

    // A path through a file is still refused before any work.
    writeFile(dir / "file", "x");
    CliResult blocked = runCli({"render", kBunny, "-o", (dir / "file" / "r.png").string()});
    EXPECT_EQ(blocked.exitCode, 1);
    EXPECT_TRUE(contains(blocked.err, "charcoal render: error: ")) << blocked.err;
    EXPECT_TRUE(contains(blocked.err, "not a directory")) << blocked.err;
}

TEST(CliOutputs, ASizeTheDeviceCannotReadBackIsRefusedUpFrontWithTheLimit) {
    TempDir dir;
    auto start = std::chrono::steady_clock::now();
    CliResult r = runCli({"render", kBunny, "--size", "16384x16384", "-o", (dir / "huge.png").string()});
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, 1) << r.err;
    // Said in the tools' words with the largest size that fits, not a raw VK_ERROR_OUT_OF_DEVICE_MEMORY.
    EXPECT_TRUE(
        contains(r.err, "charcoal render: error: --size 16384x16384 needs a 4096 MiB readback buffer"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "at most ")) << r.err;
    EXPECT_FALSE(contains(r.err, "VK_ERROR")) << r.err;
    EXPECT_LT(seconds, 20.0) << "refused before allocating anything";
    EXPECT_TRUE(dir.files().empty());
}

// The bar's redraws, split at the carriage returns that start each one, escape codes removed.
std::vector<std::string> barRedraws(const std::string& out) {
    std::vector<std::string> redraws;
    std::stringstream in(out);
    std::string piece;
    while (std::getline(in, piece, '\r')) {
        piece = piece.substr(0, piece.find('\n'));
        if (size_t escape = piece.find("\033[K"); escape != std::string::npos) piece.erase(escape, 3);
        if (piece.rfind("[", 0) == 0) redraws.push_back(piece);
    }
    return redraws;
}

TEST(CliProgress, TheBarFitsTheTerminalWidth) {
    TempDir dir;
    writeGBufferFrames(dir);
    for (int columns : {50, 30, 120}) {
        SCOPED_TRACE(columns);
        setenv("COLUMNS", std::to_string(columns).c_str(), 1);
        std::string output = (dir / "o").string();
        output += std::to_string(columns); // appended: GCC 12 warns falsely (-Wrestrict) about "o" + string
        CliResult r = runCli({"composite", (dir / "gb" / "b.####.exr").string(), "--progress", "bar", "-o",
                              output + "/b.####.png"});
        unsetenv("COLUMNS");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::vector<std::string> redraws = barRedraws(r.out);
        ASSERT_EQ(redraws.size(), 3u) << r.out;
        for (const std::string& line : redraws)
            EXPECT_LT(int(line.size()), columns) << "'" << line << "' would wrap";
        EXPECT_TRUE(contains(redraws.back(), "100%")) << redraws.back();
        if (columns >= 80) {
            EXPECT_TRUE(contains(redraws.back(), "frames/s")) << "room for every figure";
        }
    }
}

TEST(CliProgress, ASingleFileHasNoFrameNumber) {
    TempDir dir;
    writeGBufferFrames(dir);
    CliResult r = runCli({"composite", (dir / "gb" / "b.0001.exr").string(), "-o", (dir / "d.png").string(),
                          "--progress", "lines"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "progress: 100% (1/1) done " + (dir / "d.png").string())) << r.out;
    EXPECT_FALSE(contains(r.out, "frame 0")) << r.out;
}

TEST(CliFrames, BlendersDottedRangeIsAccepted) {
    TempDir dir;
    CliResult g = runCli({"gbuffer", kBunny, "--frames", "1..3", "--size", "32x24", "-q", "-o",
                          (dir / "b.####.exr").string()});
    ASSERT_EQ(g.exitCode, 0) << g.err;
    CliResult c = runCli({"composite", (dir / "b.####.exr").string(), "--frames", "2..3", "-q", "-o",
                          (dir / "c.####.png").string()});
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c.0001.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "c.0003.png"));
}

// gbuffer decides its output's type from the extension whatever its case, as render and composite do
// (io::lowercaseExtension), and refuses any other type before the GPU, naming the file.
TEST(CliOutputs, GBufferTakesAnExrExtensionInAnyCase) {
    TempDir dir;
    for (const char* name : {"a.EXR", "b.Exr"}) {
        CliResult g = runCli({"gbuffer", kBunny, "--size", "16x12", "-q", "-o", (dir / name).string()});
        EXPECT_EQ(g.exitCode, 0) << name << ": " << g.err;
    }
    CliResult png = runCli({"gbuffer", kBunny, "--size", "16x12", "-q", "-o", (dir / "c.png").string()});
    EXPECT_EQ(png.exitCode, 64);
    EXPECT_TRUE(contains(png.err, "c.png' must be an .exr file")) << png.err;
    std::vector<std::string> files = dir.files();
    std::sort(files.begin(), files.end());
    EXPECT_EQ(files, (std::vector<std::string>{"a.EXR", "b.Exr"}));
}

TEST(CliDefaults, TexturesDefaultToThePassesAlpha) {
    TempDir dir;
    CliResult help = runCli({"textures", "--help"});
    EXPECT_TRUE(contains(help.out, "[default 2, the pass's]")) << help.out;
    ASSERT_EQ(runCli({"textures", "-q", "-o", (dir / "default").string()}).exitCode, 0);
    ASSERT_EQ(runCli({"textures", "-q", "--alpha", "2", "-o", (dir / "two").string()}).exitCode, 0);
    EXPECT_EQ(readFile(dir / "default" / "contrast_noise.png"), readFile(dir / "two" / "contrast_noise.png"));
}

TEST(CliHelp, DevicesHelpSaysWhatDevicesCanReturn) {
    CliResult help = runCli({"devices", "--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(contains(help.out, "the devices were listed")) << help.out;
    EXPECT_FALSE(contains(help.out, "bad input")) << "devices reads no input: " << help.out;
}

// `charcoal devices` marks the device a command would open: CHARCOAL_DEVICE's when set; one that names no
// device is reported (exit 1), as render would fail on it, after the list.
TEST(CliDevices, TheMarkFollowsCharcoalDeviceAndABadOneIsReported) {
    const char* before = std::getenv("CHARCOAL_DEVICE");
    const std::string saved = before ? before : "";
    auto marked = [](const std::string& out) {
        std::vector<std::string> rows;
        std::stringstream in(out);
        for (std::string line; std::getline(in, line);)
            if (line.size() > 6 && line[6] == '*') rows.push_back(line.substr(0, line.find(' ')));
        return rows;
    };
    setenv("CHARCOAL_DEVICE", "0", 1);
    CliResult zero = runCli({"devices"});
    setenv("CHARCOAL_DEVICE", "99", 1);
    CliResult missing = runCli({"devices"});
    setenv("CHARCOAL_DEVICE", "gpu", 1);
    CliResult malformed = runCli({"devices"});
    if (before)
        setenv("CHARCOAL_DEVICE", saved.c_str(), 1);
    else
        unsetenv("CHARCOAL_DEVICE");
    EXPECT_EQ(zero.exitCode, 0) << zero.err;
    EXPECT_EQ(marked(zero.out), std::vector<std::string>{"0"}) << zero.out;
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    EXPECT_TRUE(contains(missing.err, "charcoal devices: error: CHARCOAL_DEVICE=99 names no device"))
        << missing.err;
    EXPECT_TRUE(marked(missing.out).empty()) << "no device is the one used: " << missing.out;
    EXPECT_TRUE(contains(missing.out, "INDEX")) << "the list is still printed: " << missing.out;
    EXPECT_EQ(malformed.exitCode, 1) << malformed.err;
    EXPECT_TRUE(contains(malformed.err, "CHARCOAL_DEVICE='gpu' is not a device index")) << malformed.err;
}

TEST(CliHelp, UnknownFlagsGetTheNearestFlag) {
    CliResult r = runCli({"render", kBunny, "-o", "x.png", "--sise", "512x512"});
    EXPECT_EQ(r.exitCode, 64);
    EXPECT_EQ(r.err, "charcoal render: error: unknown flag --sise (did you mean --size?)\n");
    r = runCli({"composite", "in.exr", "-o", "x.png", "--frame", "1"});
    EXPECT_EQ(r.err, "charcoal composite: error: unknown flag --frame (did you mean --frames?)\n");
    r = runCli({"rendr", kBunny});
    EXPECT_EQ(r.err, "charcoal: error: unknown command 'rendr' (did you mean render?)\n");
}

// A value of the wrong type or outside a whole-number range is said as every refusal is: the flag, its
// value and what it takes (CLI11 alone says "Could not convert: --seed = -1").
TEST(CliHelp, WrongNumbersNameTheFlagTheValueAndWhatItTakes) {
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"render", kBunny, "-o", "x.png", "--seed", "-1"},
         "charcoal render: error: --seed -1: expected a whole number from 0 to 4294967295\n"},
        {{"render", kBunny, "-o", "x.png", "--seed", "4294967296"},
         "charcoal render: error: --seed 4294967296: expected a whole number from 0 to 4294967295\n"},
        {{"animate", "f.####.png", "-o", "x.png", "--loops", "-1"},
         "charcoal animate: error: --loops -1: expected a whole number from 0 to 4294967295\n"},
        {{"composite", "in.exr", "-o", "x.png", "--threads", "2.5"},
         "charcoal composite: error: --threads 2.5: expected a whole number from 1 to 256\n"},
        {{"render", kBunny, "-o", "x.png", "--ratio", "0.1", "--ratio", "0.2"},
         "charcoal render: error: --ratio given 2 times: give it once\n"},
    };
    for (const auto& [args, message] : cases) {
        CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 64) << r.err;
        EXPECT_EQ(r.err, message);
    }
}

#ifdef CHARCOAL_BENCH_COMPOSITE_PATH
TEST(CliHelp, TheCompositeBenchmarkAnswersHelpAndRefusesUnknownFlags) {
    auto start = std::chrono::steady_clock::now();
    CliResult help = runProgram(CHARCOAL_BENCH_COMPOSITE_PATH, {"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(contains(help.out, "--frames")) << help.out;
    EXPECT_TRUE(contains(help.out, "--keep")) << help.out;
    CliResult typo = runProgram(CHARCOAL_BENCH_COMPOSITE_PATH, {"--frmes", "3"});
    EXPECT_EQ(typo.exitCode, 64);
    EXPECT_EQ(typo.err, "charcoal_bench_composite: error: unknown flag --frmes (did you mean --frames?)\n");
    CliResult size = runProgram(CHARCOAL_BENCH_COMPOSITE_PATH, {"--size", "big"});
    EXPECT_EQ(size.exitCode, 64);
    // Neither started the benchmark (minutes): both answered at once.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}
#endif

} // namespace
} // namespace charcoal::testing
