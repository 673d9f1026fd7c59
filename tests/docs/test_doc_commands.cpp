// Every command the README and docs/*.md show is run as it is written, and must succeed: each ```sh block
// (and each ```python one, by the module's interpreter: docs/python.md),
// in its page's order, in a scratch copy of the clone's root (doc_sandbox.h), as a reader runs them from the
// clone after `export PATH=$PWD/build/bin:$PATH`; and what they write must go under out/ or /tmp, not into
// the tree. A block may opt out with a line "# not run by the tests: <reason>", for what cannot run here (a
// farm's job template, a window left open, the suite itself).
#include "doc_blocks.h"
#include "doc_sandbox.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

namespace charcoal::testing {
namespace {

const std::filesystem::path kRoot = CHARCOAL_SOURCE_DIR;

std::vector<DocBlock> allBlocks() {
    std::vector<DocBlock> blocks;
    for (const std::string& page : documentationPages(kRoot))
        for (DocBlock& block : readBlocks(kRoot, page))
            blocks.push_back(std::move(block));
    return blocks;
}

std::vector<DocBlock> runnableBlocks() {
    std::vector<DocBlock> runnable;
    for (const DocBlock& block : allBlocks())
        if ((block.language == "sh" || block.language == "python") && block.optOut.empty())
            runnable.push_back(block);
    return runnable;
}

bool startsWithCommand(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        for (const char* command :
             {"charcoal ", "charcoal_", "build/bin/", "./scripts/", "xvfb-run ", "parallel "})
            if (line.rfind(command, 0) == 0) return true;
    return false;
}

TEST(DocBlocks, FencesLanguagesAndOptOutsAreRead) {
    std::vector<DocBlock> blocks = parseBlocks("text\n```sh\ncharcoal devices\n```\n\n```text\nout\n```\n"
                                               "```sh\n# not run by the tests: a farm\nfarm submit\n```\n",
                                               "page.md");
    ASSERT_EQ(blocks.size(), 3u);
    EXPECT_EQ(blocks[0].language, "sh");
    EXPECT_EQ(blocks[0].line, 2);
    EXPECT_EQ(blocks[0].text, "charcoal devices\n");
    EXPECT_EQ(blocks[1].language, "text");
    EXPECT_EQ(blocks[2].optOut, "a farm");
    EXPECT_THROW(parseBlocks("```sh\nnever closed\n", "page.md"), std::runtime_error);
    EXPECT_THROW(parseBlocks("```sh\n# not run by the tests:\n```\n", "page.md"), std::runtime_error);
}

TEST(DocBlocks, EveryCommandIsInABlockThatIsRunOrSaysWhyNot) {
    size_t run = 0, optedOut = 0;
    for (const DocBlock& block : allBlocks()) {
        if (block.language == "sh") {
            (block.optOut.empty() ? run : optedOut)++;
        } else if (block.language.empty()) {
            EXPECT_FALSE(startsWithCommand(block.text))
                << block.page << ":" << block.line
                << " holds commands in an untagged block: tag it sh (run by "
                << "this test) or text (shown, not run)";
        }
    }
    EXPECT_GE(run, 15u) << "the pages' command blocks were not found"; // 16 when written
    // 10: the last added is docs/python.md's pip install into a venv, a five-minute build from scratch
    // (ctest's python_pip_install runs it).
    EXPECT_LE(optedOut, 10u) << "opt-outs are for what cannot run here, not for what fails";
}

TEST(DocSandboxRunner, ABlockThatFailsIsSeenToFail) {
    TempDir dir;
    DocSandbox sandbox(dir / "scratch");
    const std::filesystem::path page = sandbox.directoryFor("docs/x.md");
    EXPECT_EQ(sandbox.run("true\nfalse\ntrue\n", page).exitCode, 1) << "a failing line fails the block (-e)";
    EXPECT_EQ(sandbox.run("false | cat\n", page).exitCode, 1) << "so does a failing pipe (pipefail)";
    EXPECT_EQ(sandbox.run("charcoal render /usr/share/glmark2/models/bunny.obj -o out/x.png --size 1\n", page)
                  .exitCode,
              64);
}

TEST(DocSandboxRunner, ABlockRunsInACopyOfTheClonesRoot) {
    TempDir dir;
    DocSandbox sandbox(dir / "scratch");
    const std::filesystem::path page = sandbox.directoryFor("docs/x.md");
    auto exitOf = [&](const std::string& script) { return sandbox.run(script + "\n", page).exitCode; };
    EXPECT_EQ(exitOf("test -f tests/data/blender/cycles_multilayer.exr && test -x scripts/zzuf-meshes.sh"),
              0);
    EXPECT_EQ(exitOf("test -x build/bin/charcoal && test ! -e out"), 0)
        << "this build, and no out/ until made";
    EXPECT_EQ(exitOf("test -e bunny.obj || test -e cycles_multilayer.exr || test -e renders"), 1)
        << "a name that is not in the clone is not found";
    EXPECT_TRUE(sandbox.strays(page).empty());
    ASSERT_EQ(exitOf("mkdir -p out/gb && touch out/gb/shot.png"), 0);
    EXPECT_TRUE(sandbox.strays(page).empty()) << "out/ is where outputs go";
    ASSERT_EQ(exitOf("touch shot.png && mkdir -p gb tests/data/new && touch tests/look.py"), 0);
    EXPECT_EQ(sandbox.strays(page),
              (std::vector<std::string>{"gb", "shot.png", "tests/data/new", "tests/look.py"}))
        << "a file written into the tree is seen";
    EXPECT_FALSE(std::filesystem::exists(kRoot / "tests" / "look.py"))
        << "and lands in the copy, not the clone";
    const std::filesystem::path drawing = sandbox.directoryFor("docs/drawing.md");
    EXPECT_EQ(sandbox.run("test -f still_life.exr\n", drawing).exitCode, 0)
        << "the page still on a fixture's name finds it";
}

class DocCommands : public ::testing::TestWithParam<DocBlock> {
protected:
    static void SetUpTestSuite() {
        // ctest runs the pages in several processes side by side (tests/CMakeLists.txt): each names its own
        // scratch directory, since a sandbox starts by emptying its directory.
        const char* scratch = std::getenv("CHARCOAL_DOC_SCRATCH");
        state_ = std::make_unique<State>(std::filesystem::path(CHARCOAL_BUILD_DIR) / "tests" /
                                         (scratch != nullptr ? scratch : "doc-commands"));
    }
    static void TearDownTestSuite() { state_.reset(); }

    struct State {
        explicit State(std::filesystem::path scratch) : sandbox(std::move(scratch)) {}
        DocSandbox sandbox;
        std::map<std::string, std::filesystem::path> pages; // one directory per page, its blocks in order
    };
    static std::unique_ptr<State> state_;
};

std::unique_ptr<DocCommands::State> DocCommands::state_;

TEST_P(DocCommands, RunsAsWritten) {
    const DocBlock& block = GetParam();
    if (block.text.find("xvfb-run") != std::string::npos && !std::filesystem::exists("/usr/bin/xvfb-run"))
        GTEST_SKIP() << "no xvfb-run to open the viewer's window in (apt-get install xvfb xauth)";
    auto [at, fresh] = state_->pages.try_emplace(block.page);
    if (fresh) at->second = state_->sandbox.directoryFor(block.page);
    const std::vector<std::string> before = state_->sandbox.strays(at->second);
    CliResult r = block.language == "python" ? state_->sandbox.runPython(block.text, at->second)
                                             : state_->sandbox.run(block.text, at->second);
    EXPECT_EQ(r.exitCode, 0) << block.page << ":" << block.line << "\n"
                             << block.text << "--- stdout\n"
                             << r.out << "--- stderr\n"
                             << r.err;
    std::string wrote;
    for (const std::string& path : state_->sandbox.strays(at->second))
        if (std::find(before.begin(), before.end(), path) == before.end()) wrote += " " + path;
    EXPECT_EQ(wrote, "") << block.page << ":" << block.line
                         << " writes into the clone's tree: write under out/ "
                         << "(made with mkdir -p where needed) or /tmp\n"
                         << block.text;
}

std::string blockName(const ::testing::TestParamInfo<DocBlock>& info) {
    std::string name = info.param.page + "_line_" + std::to_string(info.param.line);
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Pages, DocCommands, ::testing::ValuesIn(runnableBlocks()), blockName);

} // namespace
} // namespace charcoal::testing
