#include "doc_blocks.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace charcoal::testing {
namespace {

// "x" of a line "<!-- x -->" (surrounding spaces ignored), else empty.
std::string commentOf(const std::string& line) {
    const size_t open = line.find("<!--"), close = line.rfind("-->");
    if (open == std::string::npos || close == std::string::npos || close < open + 4) return "";
    if (line.find_first_not_of(' ') != open) return "";
    std::string text = line.substr(open + 4, close - open - 4);
    text.erase(0, text.find_first_not_of(' '));
    text.erase(text.find_last_not_of(' ') + 1);
    return text;
}

} // namespace

std::vector<DocBlock> parseBlocks(const std::string& markdown, const std::string& page) {
    std::vector<DocBlock> blocks;
    std::istringstream in(markdown);
    std::string line;
    bool inside = false;
    DocBlock block;
    size_t indent = 0;    // of the opening fence: a block in a list item is indented with it
    std::string previous; // the line before, for the block's comment
    for (int number = 1; std::getline(in, line); previous = line, ++number) {
        const size_t fence = line.find_first_not_of(' ');
        if (fence != std::string::npos && line.compare(fence, 3, "```") == 0) {
            if (!inside) {
                block = DocBlock{page, number, line.substr(fence + 3), "", commentOf(previous), ""};
                indent = fence;
                inside = true;
            } else {
                blocks.push_back(block);
                inside = false;
            }
            continue;
        }
        if (!inside) continue;
        const size_t spaces =
            fence == std::string::npos ? line.size() : fence; // a blank line has none to keep
        line.erase(0, std::min(indent, spaces));
        block.text += line + "\n";
        if (line.rfind(kOptOut, 0) == 0) {
            std::string reason = line.substr(std::string(kOptOut).size());
            reason.erase(0, reason.find_first_not_of(' '));
            if (reason.empty())
                throw std::runtime_error(page + ":" + std::to_string(number) +
                                         ": an opt-out must say why the block is not run");
            block.optOut = reason;
        }
    }
    if (inside)
        throw std::runtime_error(page + ":" + std::to_string(block.line) + ": the block is never closed");
    return blocks;
}

std::vector<DocBlock> readBlocks(const std::filesystem::path& root, const std::string& page) {
    std::ifstream in(root / page);
    if (!in) throw std::runtime_error("cannot read " + (root / page).string());
    std::ostringstream text;
    text << in.rdbuf();
    return parseBlocks(text.str(), page);
}

std::vector<std::string> documentationPages(const std::filesystem::path& root) {
    std::vector<std::string> pages;
    for (const auto& entry : std::filesystem::directory_iterator(root / "docs"))
        if (entry.path().extension() == ".md") pages.push_back("docs/" + entry.path().filename().string());
    std::sort(pages.begin(), pages.end());
    pages.insert(pages.begin(), "README.md");
    return pages;
}

} // namespace charcoal::testing
