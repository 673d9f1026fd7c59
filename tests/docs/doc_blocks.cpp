#include "doc_blocks.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace charcoal::testing {

std::vector<DocBlock> parseBlocks(const std::string& markdown, const std::string& page) {
    std::vector<DocBlock> blocks;
    std::istringstream in(markdown);
    std::string line;
    bool inside = false;
    DocBlock block;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.rfind("```", 0) == 0) {
            if (!inside) {
                block = DocBlock{page, number, line.substr(3), "", ""};
                inside = true;
            } else {
                blocks.push_back(block);
                inside = false;
            }
            continue;
        }
        if (!inside) continue;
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
