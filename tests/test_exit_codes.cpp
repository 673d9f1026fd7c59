// The exit-code matrix (README "The command line", cli_common.h): every malformed argument of every command
// is 64, every bad input is 1 (diff keeps its own 3 and 4), and every message has the one prefix style
// "charcoal COMMAND: error: " (the viewer's "charcoal_viewer: error: ").
#include "charcoal/error.h"
#include "cli_runner.h"
#include "tools/charcoal/cli_common.h"

#include <gtest/gtest.h>

#include <exception>
#include <new>
#include <regex>
#include <sstream>

namespace charcoal::testing {
namespace {

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

struct Case {
    std::vector<std::string> args; // "{dir}" is the case's temp directory
    int exitCode;
};

std::vector<std::string> substitute(std::vector<std::string> args, const TempDir& dir) {
    for (std::string& arg : args)
        for (size_t at; (at = arg.find("{dir}")) != std::string::npos;)
            arg.replace(at, 5, dir.path().string());
    return args;
}

// Every line on stderr is "PROGRAM: error: ..." or "PROGRAM: warning: ...", and there is an error line.
void expectOnePrefixStyle(const std::string& err, const std::string& program) {
    static const std::regex line("(charcoal( [a-z]+)?|charcoal_viewer): (error|warning): .+");
    std::stringstream in(err);
    std::string text;
    bool error = false;
    while (std::getline(in, text)) {
        EXPECT_TRUE(std::regex_match(text, line)) << "'" << text << "'";
        error = error || text.rfind(program + ": error: ", 0) == 0;
    }
    EXPECT_TRUE(error) << "no '" << program << ": error: ' line in: " << err;
}

void runMatrix(const std::string& programPath, const std::vector<Case>& cases) {
    for (const Case& c : cases) {
        TempDir dir;
        writeFile(dir / "corrupt.obj", "v 1 2\nf 1 2 3 4 5\n\x01\x02");
        writeFile(dir / "corrupt.exr", "not an EXR file");
        writeFile(dir / "file", "x");
        writeFile(dir / "bad.json", R"({"charcoal_preset": 1, "params": {"ratio": 7}})");
        std::vector<std::string> args = substitute(c.args, dir);
        std::string shown;
        for (const std::string& arg : c.args)
            shown += " " + arg;
        SCOPED_TRACE(shown);
        CliResult r = runProgram(programPath, args);
        EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
        const bool viewer = programPath != CHARCOAL_CLI_PATH;
        const bool command = !viewer && !c.args.empty() && c.args[0].find('-') != 0 &&
                             std::regex_match(c.args[0], std::regex("[a-z]+")) && c.args[0] != "rendr";
        expectOnePrefixStyle(r.err, viewer    ? "charcoal_viewer"
                                    : command ? "charcoal " + c.args[0]
                                              : "charcoal");
    }
}

TEST(ExitCodes, MalformedArgumentsAreSixtyFour) {
    const std::string out = "{dir}/o.png", exr = "{dir}/o.exr", in = "{dir}/in.####.exr";
    const std::string zeros = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0", seq = "{dir}/g.####.exr";
    runMatrix(CHARCOAL_CLI_PATH,
              {
                  {{}, 64},
                  {{"rendr", kBunny}, 64},
                  {{"render", kBunny, "-o", out, "--sise", "512x512"}, 64},
                  {{"render", kBunny, "-o", out, "--size", "100"}, 64},
                  {{"render", kBunny, "-o", out, "--size", "0x5"}, 64},
                  {{"render", kBunny, "-o", out, "--size", "20000x20"}, 64},
                  {{"render", kBunny, "-o", out, "--alpha", "abc"}, 64},
                  {{"render", kBunny, "-o", out, "--alpha", "99"}, 64},
                  {{"render", kBunny, "-o", out, "--light", "1,2"}, 64},
                  {{"render", kBunny, "-o", out, "--light", "0,0,0"}, 64},
                  {{"render", kBunny, "-o", out, "--paper-light", "0,0,-1"}, 64},
                  {{"render", kBunny, "-o", out, "--grain", "fine"}, 64},
                  {{"render", kBunny, "-o", out, "--seed", "-1"}, 64},
                  {{"render", kBunny, "-o", out, "--up", "x"}, 64},
                  {{"render", kBunny, "-o", out, "--yaw", "left"}, 64},
                  {{"render", kBunny, "-o", out, "--yaw", "nan"}, 64},
                  {{"render", kBunny, "-o", out, "--pitch", "1e6"}, 64},
                  {{"render", kBunny, "-o", out, "--roll", "inf"}, 64},
                  {{"render", kBunny, "-o", out, "--fov", "0"}, 64},
                  {{"render", kBunny, "-o", out, "--fov", "180"}, 64},
                  {{"render", kBunny, "-o", out, "--distance", "0.5"}, 64},
                  {{"gbuffer", kBunny, "-o", exr, "--fov", "nan"}, 64},
                  {{"gbuffer", kBunny, "-o", seq, "--frames", "1-2", "--turntable-period", "0"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "ratio=0..1", "--distance", "-3"}, 64},
                  {{"render", kBunny, "-o", out, "--device", "first"}, 64},
                  {{"render", kBunny, "-o", "{dir}/o.jpg"}, 64},
                  {{"render", kBunny}, 64},
                  {{"render", "-o", out}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--frames", "1..x"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--frames", ""}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--frames", "3-1"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--progress", "fancy"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--bit-depth", "12"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--threads", "0"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.exr", "--exr-type", "double"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.exr", "--compression", "lzma"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--profile", "maya"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--normal-space", "tangent"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--intensity", "magic"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--channel", "nonsense"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--camera", "1,2,3"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--passthrough"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--exposure", "nan"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--fov", "0"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--fov", "nan"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.exr", "--bit-depth", "12"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--paper-anchor", "1,2"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--camera", zeros}, 64},
                  {{"animate", "{dir}/f.####.png", "-o", out, "--fps", "0.5"}, 64},
                  {{"composite", in, "-o", "{dir}/o.####.png", "--ratio", "2"}, 64},
                  {{"composite", "{dir}/in.exr", "-o", out, "--frames", "1-3"}, 64},
                  {{"composite", "{dir}/in.exr", "-o", "{dir}/o.####.png"}, 64},
                  {{"composite", in, "-o", "{dir}/o.jpg"}, 64},
                  {{"gbuffer", kBunny, "-o", exr, "--pixel-type", "double"}, 64},
                  {{"gbuffer", kBunny, "-o", out}, 64},
                  {{"gbuffer", kBunny, "-o", "{dir}/g.####.exr"}, 64},
                  {{"gbuffer", kBunny, "-o", "{dir}/g.####.exr", "--frames", "1-x"}, 64},
                  {{"gbuffer", kBunny, "-o", exr, "--size", "x"}, 64},
                  {{"sweep", kBunny, "-o", out}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "ratio"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "ratoi=0..1"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "ratio=0..9"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "ratio=0.5"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "light=1,2"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "grain=fine,classic"}, 64},
                  {{"sweep", kBunny, "-o", out, "--vary", "ratio=0..1", "--vary", "alpha=1,2", "--vary",
                    "seed=1,2"},
                   64},
                  {{"sweep", kBunny, "-o", "{dir}/o.jpg", "--vary", "ratio=0..1"}, 64},
                  {{"diff", "{dir}/a.png", "{dir}/b.png", "--fail", "x"}, 64},
                  {{"diff", "{dir}/a.png", "{dir}/b.png", "--fail-percent", "200"}, 64},
                  {{"diff", "{dir}/a.png", "{dir}/b.png", "--metric", "ssim"}, 64},
                  {{"diff", "{dir}/a.png", "{dir}/b.png", "-p"}, 64},
                  {{"diff", "{dir}/a.png"}, 64},
                  {{"diff", "{dir}/a.png", "{dir}/b.png", "--diff", "{dir}/dh.jpg"}, 64},
                  {{"textures", "--alpha", "0", "-o", "{dir}/t"}, 64},
                  {{"textures", "--seed", "x", "-o", "{dir}/t"}, 64},
                  {{"textures"}, 64},
                  {{"presets", "a", "b"}, 64},
                  {{"devices", "extra"}, 64},
              });
}

// Issue #27: out-of-memory and Vulkan failures of a frame named no input; every frame's message now names
// its file, once.
TEST(ExitCodes, AFramesFailureNamesItsFileOnce) {
    const std::string file = "/renders/shot.0007.exr";
    EXPECT_EQ(tools::frameFailureMessage(std::make_exception_ptr(std::bad_alloc()), file),
              "'/renders/shot.0007.exr': out of memory");
    EXPECT_EQ(
        tools::frameFailureMessage(
            std::make_exception_ptr(Error("vkCreateBuffer failed with VK_ERROR_OUT_OF_DEVICE_MEMORY")), file),
        "'/renders/shot.0007.exr': vkCreateBuffer failed with VK_ERROR_OUT_OF_DEVICE_MEMORY");
    EXPECT_EQ(tools::frameFailureMessage(
                  std::make_exception_ptr(Error("input '/renders/shot.0007.exr' does not exist")), file),
              "input '/renders/shot.0007.exr' does not exist");
    EXPECT_EQ(tools::frameFailureMessage(std::make_exception_ptr(42), file),
              "'/renders/shot.0007.exr': unknown error");
}

TEST(ExitCodes, BadInputIsOne) {
    const std::string out = "{dir}/o.png";
    runMatrix(
        CHARCOAL_CLI_PATH,
        {
            {{"render", "{dir}/missing.obj", "-o", out}, 1},
            {{"render", "{dir}/corrupt.obj", "-o", out}, 1},
            {{"render", kBunny, "-o", "{dir}/file/o.png"}, 1},
            {{"render", kBunny, "-o", out, "--preset", "{dir}/missing.json"}, 1},
            {{"render", kBunny, "-o", out, "--preset", "{dir}/bad.json"}, 1},
            {{"render", kBunny, "-o", out, "--size", "16384x16384"}, 1},
            {{"render", kBunny, "-o", out, "--device", "99", "--size", "8x8"}, 1},
            {{"composite", "{dir}/missing.exr", "-o", out}, 1},
            {{"composite", "{dir}/corrupt.exr", "-o", out}, 1},
            {{"composite", "{dir}/none.####.exr", "-o", "{dir}/o.####.png"}, 1},
            {{"composite", "{dir}/none.####.exr", "--frames", "1-2", "-o", "{dir}/o.####.png"}, 1},
            {{"composite", "{dir}/corrupt.exr", "-o", "{dir}/corrupt.exr"}, 1},
            {{"composite", "{dir}/corrupt.exr", "-o", out, "--preset", "{dir}/bad.json"}, 1},
            {{"gbuffer", "{dir}/missing.obj", "-o", "{dir}/g.exr"}, 1},
            {{"gbuffer", kBunny, "-o", "{dir}/file/g.exr"}, 1},
            {{"sweep", "{dir}/missing.obj", "-o", out, "--vary", "ratio=0..1"}, 1},
            {{"sweep", "{dir}/corrupt.exr", "-o", out, "--vary", "ratio=0..1"}, 1},
            {{"textures", "-o", "{dir}/file"}, 1},
            {{"presets", "{dir}/bad.json"}, 1},
            {{"presets", "no-such-preset"}, 1},
            // diff's verdicts are 0-2, so its bad input has codes of its own: 4 unreadable, 3 not comparable.
            {{"diff", "{dir}/missing.png", "{dir}/missing.png"}, 4},
        });
}

#ifdef CHARCOAL_VIEWER_PATH
TEST(ExitCodes, TheViewersMalformedArgumentsAreSixtyFourBeforeAnyWindow) {
    runMatrix(CHARCOAL_VIEWER_PATH, {
                                        {{"--sise", "512x512"}, 64},
                                        {{"--size", "100"}, 64},
                                        {{"--frames", "0"}, 64},
                                        {{"--alpha", "abc"}, 64},
                                        {{"--ratio", "3"}, 64},
                                        {{"--fov", "180"}, 64},
                                        {{"--yaw", "nan"}, 64},
                                        {{"--resize-at", "x", "10x10"}, 64},
                                        {{"{dir}/corrupt.exr", "--yaw", "90"}, 64},
                                        {{"{dir}/corrupt.exr", "--frame", "3"}, 64},
                                        {{kBunny, "--frames", "-3"}, 64},
                                        {{kBunny, "--resize-at", "10", "300x300", "--frames", "3"}, 64},
                                        {{kBunny, "--screenshot", ""}, 64},
                                        {{kBunny, "--screenshot", "{dir}/shot.jpg"}, 64},
                                        {{kBunny, "--window-screenshot", "{dir}/window.exr"}, 64},
                                        {{"--preset", "{dir}/bad.json"}, 1},
                                    });
}
#endif

} // namespace
} // namespace charcoal::testing
