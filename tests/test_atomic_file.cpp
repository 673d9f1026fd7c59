#include "offline/io/atomic_file.h"

#include "charcoal/error.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace charcoal::io {
namespace {

class AtomicFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        directory = std::filesystem::temp_directory_path() /
                    ("charcoal-atomic-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::permissions(directory, std::filesystem::perms::owner_all,
                                     std::filesystem::perm_options::add, ignored);
        std::filesystem::remove_all(directory, ignored);
    }

    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(directory))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    std::filesystem::path directory;
};

std::string contentsOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("test could not write " + path.string());
}

TEST_F(AtomicFileTest, SuccessRenamesTheTemporaryIntoPlace) {
    const auto path = directory / "out.png";
    std::filesystem::path seen;
    writeAtomically(path, [&](const std::filesystem::path& tempPath) {
        seen = tempPath;
        EXPECT_FALSE(std::filesystem::exists(path)) << "the output must not appear before it is complete";
        writeText(tempPath, "finished");
    });
    EXPECT_EQ(contentsOf(path), "finished");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.png"});

    // Same directory, hidden, tagged with the pid, and not ending in the real extension.
    EXPECT_EQ(seen.parent_path(), directory);
    const std::string name = seen.filename().string();
    EXPECT_EQ(name.rfind(".out.png.tmp-" + std::to_string(::getpid()) + "-", 0), 0u) << name;
    EXPECT_NE(seen.extension(), ".png");
}

TEST_F(AtomicFileTest, ReplacesAnExistingOutputAndUsesFreshNames) {
    const auto path = directory / "out.txt";
    writeText(path, "old");
    std::filesystem::path first, second;
    writeAtomically(path, [&](const std::filesystem::path& tempPath) {
        first = tempPath;
        writeText(tempPath, "new");
    });
    writeAtomically(path, [&](const std::filesystem::path& tempPath) {
        second = tempPath;
        writeText(tempPath, "newer");
    });
    EXPECT_EQ(contentsOf(path), "newer");
    EXPECT_NE(first, second);
    EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
}

// Issue #27: the rename once turned a FIFO, a device or a symlink at the output into a plain file, with
// exit 0 and no word. A symlink is written through (it stays a link, to the new bytes); a FIFO or a device
// is refused by name, before anything is written, and left as it was.
TEST_F(AtomicFileTest, ASymlinkIsWrittenThroughAndAFifoOrDeviceIsRefused) {
    std::filesystem::create_directory(directory / "renders");
    writeText(directory / "renders" / "042.png", "old");
    std::filesystem::create_symlink("renders/042.png", directory / "latest.png");
    writeAtomically(directory / "latest.png", [&](const std::filesystem::path& tempPath) {
        EXPECT_EQ(tempPath.parent_path(), directory / "renders") << "beside the link's target";
        writeText(tempPath, "new");
    });
    EXPECT_TRUE(std::filesystem::is_symlink(directory / "latest.png"));
    EXPECT_EQ(contentsOf(directory / "renders" / "042.png"), "new");
    // A dangling link makes its target.
    std::filesystem::create_symlink("renders/043.png", directory / "next.png");
    writeAtomically(directory / "next.png",
                    [&](const std::filesystem::path& tempPath) { writeText(tempPath, "made"); });
    EXPECT_TRUE(std::filesystem::is_symlink(directory / "next.png"));
    EXPECT_EQ(contentsOf(directory / "renders" / "043.png"), "made");

    ASSERT_EQ(::mkfifo((directory / "pipe.png").c_str(), 0600), 0);
    bool wrote = false;
    const std::string fifo = errorOf([&] {
        writeAtomically(directory / "pipe.png", [&](const std::filesystem::path&) { wrote = true; });
    });
    EXPECT_NE(fifo.find("pipe.png': it is a FIFO, not a file"), std::string::npos) << fifo;
    EXPECT_FALSE(wrote);
    EXPECT_TRUE(std::filesystem::is_fifo(directory / "pipe.png"));
    EXPECT_NE(errorOf([&] { checkOutputWritable(directory / "pipe.png"); }).find("is a FIFO"),
              std::string::npos);
    std::filesystem::create_symlink("/dev/null", directory / "null.png");
    const std::string device = errorOf([&] { checkOutputWritable(directory / "null.png"); });
    EXPECT_NE(device.find("'/dev/null' is a character device, not a file"), std::string::npos) << device;
    EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

TEST_F(AtomicFileTest, ExceptionLeavesNoTemporaryAndKeepsTheExistingBytes) {
    const auto path = directory / "out.png";
    writeText(path, "previous good output");
    EXPECT_THROW(writeAtomically(path,
                                 [&](const std::filesystem::path& tempPath) {
                                     writeText(tempPath, "half a fi");
                                     throw std::logic_error("renderer failed");
                                 }),
                 std::logic_error);
    EXPECT_EQ(contentsOf(path), "previous good output");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.png"});

    // And with no previous output, nothing appears at all.
    const auto fresh = directory / "fresh.png";
    EXPECT_THROW(writeAtomically(fresh, [](const std::filesystem::path&) { throw Error("no device"); }),
                 Error);
    EXPECT_FALSE(std::filesystem::exists(fresh));
    EXPECT_EQ(entries(), std::vector<std::string>{"out.png"});
}

// A run killed in the middle of a write (a farm scheduler's SIGTERM, Ctrl-C) leaves the existing output as
// it was and no temporary file, and still dies of that signal. In a child process, killed from inside
// write() so the signal lands while the temporary file exists.
TEST_F(AtomicFileTest, SignalDuringAWriteRemovesTheTemporaryAndKeepsTheExistingBytes) {
    const auto path = directory / "out.exr";
    writeText(path, "previous good output");
    for (int signal : {SIGTERM, SIGINT, SIGHUP}) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            removeTemporariesOnSignal();
            writeAtomically(path, [&](const std::filesystem::path& tempPath) {
                writeText(tempPath, "half a fi");
                ::raise(signal);
            });
            ::_exit(0); // not reached: the signal ends the process
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status)) << "signal " << signal << ": the child exited with " << status;
        EXPECT_EQ(WTERMSIG(status), signal);
        EXPECT_EQ(contentsOf(path), "previous good output");
        EXPECT_EQ(entries(), std::vector<std::string>{"out.exr"}) << "signal " << signal;
    }
}

TEST_F(AtomicFileTest, WritingIntoAMissingDirectoryNamesIt) {
    const auto missing = directory / "nope";
    bool called = false;
    const std::string message =
        errorOf([&] { writeAtomically(missing / "out.png", [&](const auto&) { called = true; }); });
    EXPECT_NE(message.find("'" + missing.string() + "'"), std::string::npos) << message;
    EXPECT_FALSE(called);
}

TEST_F(AtomicFileTest, CheckOutputWritableAcceptsAWritableDirectory) {
    EXPECT_NO_THROW(checkOutputWritable(directory / "out.png"));
    writeText(directory / "existing.png", "x");
    EXPECT_NO_THROW(checkOutputWritable(directory / "existing.png"));
}

TEST_F(AtomicFileTest, CheckOutputWritableNamesAMissingDirectory) {
    const auto missing = directory / "missing";
    const std::string message = errorOf([&] { checkOutputWritable(missing / "out.png"); });
    EXPECT_NE(message.find("'" + missing.string() + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(AtomicFileTest, CheckOutputWritableNamesAFileUsedAsADirectory) {
    const auto file = directory / "plain.txt";
    writeText(file, "x");
    const std::string message = errorOf([&] { checkOutputWritable(file / "out.png"); });
    EXPECT_NE(message.find("'" + file.string() + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("not a directory"), std::string::npos) << message;
}

TEST_F(AtomicFileTest, CheckOutputWritableRefusesADirectoryAsTheOutput) {
    std::filesystem::create_directory(directory / "sub");
    EXPECT_THROW(checkOutputWritable(directory / "sub"), Error);
}

TEST_F(AtomicFileTest, CheckOutputWritableNamesAReadOnlyDirectory) {
    if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
    const auto locked = directory / "locked";
    std::filesystem::create_directory(locked);
    std::filesystem::permissions(locked,
                                 std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const std::string message = errorOf([&] { checkOutputWritable(locked / "out.png"); });
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
    EXPECT_NE(message.find("'" + locked.string() + "'"), std::string::npos) << message;
}

TEST_F(AtomicFileTest, SameFileSeesThroughEverySpelling) {
    writeText(directory / "in.png", "input");
    std::filesystem::create_directory(directory / "sub");
    std::filesystem::create_symlink(directory / "in.png", directory / "link.png");
    std::filesystem::create_hard_link(directory / "in.png", directory / "hard.png");
    EXPECT_TRUE(sameFile(directory / "in.png", directory / "sub" / ".." / "in.png"));
    EXPECT_TRUE(sameFile(directory / "in.png", directory / "link.png"));
    EXPECT_TRUE(sameFile(directory / "in.png", directory / "hard.png"));
    EXPECT_TRUE(sameFile(directory / "new.png", directory / "sub" / ".." / "new.png")); // neither exists
    EXPECT_FALSE(sameFile(directory / "in.png", directory / "new.png"));
    const std::string message =
        errorOf([&] { checkNotAnInput(directory / "link.png", {directory / "in.png"}); });
    EXPECT_NE(message.find("would overwrite its own input '" + (directory / "in.png").string() + "'"),
              std::string::npos)
        << message;
    EXPECT_NO_THROW(checkNotAnInput(directory / "out.png", {directory / "in.png"}));
}

TEST_F(AtomicFileTest, AllOrNothingLeavesNoneWhenTheLastWriteFails) {
    writeText(directory / "b.txt", "old b");
    const std::string message = errorOf([&] {
        writeAllAtomically(
            {{directory / "a.txt", [](const std::filesystem::path& temp) { writeText(temp, "a"); }},
             {directory / "b.txt", [](const std::filesystem::path& temp) { writeText(temp, "b"); }},
             {directory / "c.txt", [](const std::filesystem::path& temp) {
                  throw Error("cannot write '" + temp.string() + "': No space left on device");
              }}});
    });
    EXPECT_EQ(message, "cannot write '" + (directory / "c.txt").string() + "': No space left on device");
    EXPECT_EQ(entries(), std::vector<std::string>{"b.txt"});
    EXPECT_EQ(contentsOf(directory / "b.txt"), "old b");
}

} // namespace
} // namespace charcoal::io
