// No command loses data: an output that is one of its inputs is refused, a multi-file command writes all
// or nothing, a failed write names the file the user asked for and the system's reason, and a resumed
// sequence cleans up after a killed one (docs/robustness.md).
#include "cli_runner.h"
#include "exr_test_files.h"
#include "offline/io/png.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

namespace charcoal::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void writeSmallPng(const std::filesystem::path& path, uint8_t value) {
    io::writePng(path, {4, 4, std::vector<uint8_t>(64, value)});
}

// A PID that belonged to a process which has ended: a child that exits at once, reaped.
pid_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

class NoDataLoss : public ::testing::Test {
protected:
    TempDir dir;
};

TEST_F(NoDataLoss, DiffRefusesAHeatMapOverItsInputHoweverSpelled) {
    writeSmallPng(dir / "a.png", 10);
    writeSmallPng(dir / "b.png", 200);
    std::filesystem::create_directory(dir / "sub");
    const std::string before = readFile(dir / "a.png");
    const std::string spellings[] = {(dir / "a.png").string(), (dir / "sub" / ".." / "a.png").string(),
                                     (dir / "." / "b.png").string()};
    for (const std::string& heatMap : spellings) {
        CliResult r = runCli({"diff", (dir / "a.png").string(), (dir / "b.png").string(), "--diff", heatMap});
        EXPECT_EQ(r.exitCode, 4) << heatMap << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "would overwrite its own input")) << r.err;
    }
    EXPECT_EQ(readFile(dir / "a.png"), before);
    EXPECT_EQ(io::readPng(dir / "b.png").pixels, std::vector<uint8_t>(64, 200));
}

// A file-size limit fails writes with EFBIG, as a full disk fails them with ENOSPC: the third texture
// (paper_normals.png, 786 KB) does not fit in 400 KB, the first two (263 and 86 KB) do.
TEST_F(NoDataLoss, TexturesWriteAllOrNothingAndNameTheFinalPath) {
    CliResult r = runCli({"textures", "-o", (dir / "t").string()}, {400 * 1024});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(contains(r.err, "cannot write image '" + (dir / "t" / "paper_normals.png").string() +
                                    "': File too large"))
        << r.err;
    EXPECT_FALSE(contains(r.err, ".tmp-")) << r.err;
    EXPECT_EQ(dir.files(), std::vector<std::string>{}) << "a failed run left files behind";
    // Without the limit all three arrive.
    r = runCli({"textures", "-o", (dir / "t").string(), "-q"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(dir.files().size(), 3u);
}

TEST_F(NoDataLoss, TexturesAlphaOutOfRangeNamesTheFlag) {
    CliResult r = runCli({"textures", "--alpha", "99", "-o", (dir / "t").string()});
    EXPECT_EQ(r.exitCode, 64); // a malformed argument (README: exit status)
    EXPECT_TRUE(contains(r.err, "--alpha = 99 is out of range [0.1, 8]")) << r.err;
    EXPECT_FALSE(contains(r.err, "make")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "t"));
}

TEST_F(NoDataLoss, SkipExistingRemovesTheTemporariesOfAKilledRun) {
    std::vector<TestChannel> channels = {normalChannel("N.X", 0), normalChannel("N.Y", 1),
                                         normalChannel("N.Z", 2), uvChannel("uv.U", 0),
                                         uvChannel("uv.V", 1),    coverageChannel("A")};
    writeTestExr(dir / "s.0001.exr", {{"", channels}});
    writeTestExr(dir / "s.0002.exr", {{"", channels}});
    const std::string dead = std::to_string(deadPid()), alive = std::to_string(::getpid());
    // What SIGKILL leaves: the temporaries of frames being written. Ours and dead: removed; alive (a run
    // still writing) or another output's: kept.
    writeFile(dir / (".o.0002.png.tmp-" + dead + "-0"), "half a frame");
    writeFile(dir / (".o.0001.png.tmp-" + dead + "-3"), "half a frame");
    writeFile(dir / (".o.0002.png.tmp-" + alive + "-1"), "being written");
    writeFile(dir / (".notes.txt.tmp-" + dead + "-0"), "someone else's");
    CliResult r = runCli({"composite", (dir / "s.####.exr").string(), "-o", (dir / "o.####.png").string(),
                          "--skip-existing", "--progress", "none"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / (".o.0002.png.tmp-" + dead + "-0")));
    EXPECT_FALSE(std::filesystem::exists(dir / (".o.0001.png.tmp-" + dead + "-3")));
    EXPECT_TRUE(std::filesystem::exists(dir / (".o.0002.png.tmp-" + alive + "-1")));
    EXPECT_TRUE(std::filesystem::exists(dir / (".notes.txt.tmp-" + dead + "-0")));
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0001.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "o.0002.png"));
}

} // namespace
} // namespace charcoal::testing
