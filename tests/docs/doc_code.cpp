#include "doc_code.h"

#include <stdexcept>

namespace charcoal::testing {

bool isCode(const DocBlock& block) {
    return block.language == "cpp" || block.language == "c++" || block.language == "c";
}

DocCodeUnit wrapBlock(const DocBlock& block) {
    const bool c = block.language == "c";
    std::string signature;
    if (block.comment.rfind(kCompiledInside, 0) == 0) {
        signature = block.comment.substr(std::string(kCompiledInside).size());
        signature.erase(0, signature.find_first_not_of(' '));
        if (signature.empty())
            throw std::runtime_error(block.page + ":" + std::to_string(block.line) +
                                     ": '<!-- compiled inside: -->' needs the function it is the body of");
    }
    std::string name = block.page + "_" + std::to_string(block.line) + (c ? ".c" : ".cpp");
    for (char& ch : name)
        if (ch == '/') ch = '_';
    std::string source = c ? "#include \"doc_code_prelude_c.h\"\n" : "#include \"doc_code_prelude.h\"\n";
    if (!c) source += "namespace sample {\n";
    if (!signature.empty()) source += signature + " {\n";
    // The block's first line is the one after its opening fence.
    source += "#line " + std::to_string(block.line + 1) + " \"" + block.page + "\"\n" + block.text;
    if (!signature.empty()) source += "}\n";
    if (!c) source += "} // namespace sample\n";
    return {name, c ? "c" : "c++", source};
}

} // namespace charcoal::testing
