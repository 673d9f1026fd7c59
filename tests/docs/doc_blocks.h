// The fenced code blocks of a Markdown page, for the tests that run the documentation's commands
// (test_doc_commands.cpp) and compile its code (test_doc_code.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace charcoal::testing {

// What a `sh` block says when the tests must not run it: a comment line "# not run by the tests: <reason>".
inline constexpr const char* kOptOut = "# not run by the tests:";

struct DocBlock {
    std::string page;     // "README.md", "docs/composite.md"
    int line = 0;         // of the opening fence
    std::string language; // after the opening fence: "sh", "text", "cmake"; empty when none
    std::string text;     // the lines between the fences, without the opening fence's indentation
    // The HTML comment on the line just before the opening fence, invisible on the rendered page: "<!-- x -->"
    // gives "x". How a code block says how it is compiled (test_doc_code.cpp); empty when there is none.
    std::string comment;
    std::string optOut; // the reason after kOptOut, empty when the block is to be run
};

// Every fenced block of `markdown` (a page of the tree named `page`), indented ones (in a list item)
// included. Throws std::runtime_error for an unclosed fence or an opt-out line without a reason.
std::vector<DocBlock> parseBlocks(const std::string& markdown, const std::string& page);
std::vector<DocBlock> readBlocks(const std::filesystem::path& root, const std::string& page);

// README.md and every docs/*.md of the tree at `root`, README first, then by name.
std::vector<std::string> documentationPages(const std::filesystem::path& root);

} // namespace charcoal::testing
