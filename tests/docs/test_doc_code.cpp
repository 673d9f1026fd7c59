// Every C++ and C block of README.md and docs/integration.md compiles: each is wrapped as doc_code.h says (after a prelude,
// at namespace scope or as the body of the function its "<!-- compiled inside: ... -->" comment names) and
// compiled with the project's warning flags and -Werror against the public headers, C++20 for ```cpp and
// C11 for ```c. The page shows code for readers to copy; this keeps it code.
#include "cli_runner.h"
#include "doc_blocks.h"
#include "doc_code.h"

#include <gtest/gtest.h>

#include <sstream>

namespace charcoal::testing {
namespace {

const std::filesystem::path kRoot = CHARCOAL_SOURCE_DIR;
const std::filesystem::path kWork = std::filesystem::path(CHARCOAL_BUILD_DIR) / "tests" / "doc-code";

// CMake's lists, joined with '|' (tests/CMakeLists.txt).
std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> items;
    std::istringstream in(list);
    for (std::string item; std::getline(in, item, '|');)
        if (!item.empty()) items.push_back(item);
    return items;
}

// Compiles the unit (kept under kWork, for reading when it fails): the compiler's result and messages.
CliResult compile(const DocCodeUnit& unit) {
    std::filesystem::create_directories(kWork);
    const std::filesystem::path file = kWork / unit.fileName;
    writeFile(file, unit.source);
    std::vector<std::string> args{unit.language == "c" ? "-std=c11" : "-std=c++20"};
    for (const std::string& flag : split(CHARCOAL_DOC_FLAGS))
        args.push_back(flag);
    // Warnings are errors; but an excerpt shows a value without always using it.
    args.insert(args.end(), {"-Werror", "-Wno-unused", "-fsyntax-only"});
    for (const std::string& dir : split(CHARCOAL_DOC_INCLUDES))
        args.push_back("-I" + dir);
    args.insert(args.end(), {"-x", unit.language, file.string()});
    return runProgram(CHARCOAL_DOC_CXX, args);
}

// The README's library example and the integration guide: the pages an engine programmer copies from.
std::vector<DocBlock> codeBlocks() {
    std::vector<DocBlock> code;
    for (const char* page : {"README.md", "docs/integration.md"})
        for (DocBlock& block : readBlocks(kRoot, page))
            if (isCode(block)) code.push_back(std::move(block));
    return code;
}

TEST(DocCode, EveryCodeBlockOfTheReadmeAndTheIntegrationGuideCompiles) {
    size_t cpp = 0, c = 0;
    for (const DocBlock& block : codeBlocks()) {
        (block.language == "c" ? c : cpp)++;
        const DocCodeUnit unit = wrapBlock(block);
        const CliResult result = compile(unit);
        EXPECT_EQ(result.exitCode, 0) << block.page << ":" << block.line << " (" << block.language
                                      << ") does not compile; " << (kWork / unit.fileName).string() << ":\n"
                                      << result.err << result.out;
    }
    EXPECT_GE(cpp, 16u) << "the pages' C++ blocks were not found"; // 18 when written
    EXPECT_GE(c, 1u) << "the guide's C block was not found";
}

TEST(DocCode, ABlockThatDoesNotCompileFailsAndNamesItsLine) {
    const std::vector<DocBlock> blocks =
        parseBlocks("text\n\n```cpp\ncharcoal::Context context(notDeclared);\n```\n"
                    "```c\ncharcoal::Params params; /* C++, not C */\n```\n",
                    "docs/broken.md");
    ASSERT_EQ(blocks.size(), 2u);
    const CliResult cpp = compile(wrapBlock(blocks[0]));
    EXPECT_NE(cpp.exitCode, 0);
    EXPECT_NE(cpp.err.find("docs/broken.md:4"), std::string::npos) << cpp.err;
    EXPECT_NE(cpp.err.find("notDeclared"), std::string::npos) << cpp.err;
    const CliResult c = compile(wrapBlock(blocks[1]));
    EXPECT_NE(c.exitCode, 0) << "a ```c block is compiled as C";
    EXPECT_NE(c.err.find("docs/broken.md:7"), std::string::npos) << c.err;
}

TEST(DocCode, AFragmentIsCompiledInsideTheFunctionItsCommentNames) {
    const std::vector<DocBlock> blocks =
        parseBlocks("* in a list:\n\n  <!-- compiled inside: void f(charcoal::Context& context, "
                    "const charcoal::FrameInfo& frame) -->\n  ```cpp\n  context.record(frame);\n  ```\n",
                    "docs/fragment.md");
    ASSERT_EQ(blocks.size(), 1u);
    EXPECT_EQ(blocks[0].text, "context.record(frame);\n") << "the list item's indentation is not the code's";
    const DocCodeUnit unit = wrapBlock(blocks[0]);
    EXPECT_NE(unit.source.find("void f(charcoal::Context& context, const charcoal::FrameInfo& frame) {\n"),
              std::string::npos)
        << unit.source;
    const CliResult result = compile(unit);
    EXPECT_EQ(result.exitCode, 0) << result.err;
}

} // namespace
} // namespace charcoal::testing
