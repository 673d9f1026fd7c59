// A page's ```cpp and ```c blocks as translation units, for the test that compiles them (test_doc_code.cpp).
//
// A block is compiled after a prelude (doc_code_prelude.h for C++, doc_code_prelude_c.h for C) that brings
// the public headers and declares the names the page's excerpts use. It is compiled where the page's reader
// would put it: at namespace scope (`namespace sample` in C++, the sample's), or, when the line before its
// fence is the comment
//     <!-- compiled inside: SIGNATURE -->
// as the body of SIGNATURE, whose parameters are the variables a fragment uses. The comment is invisible on
// the rendered page. #line directives make a compiler's message name the page and its line.
#pragma once

#include "doc_blocks.h"

#include <string>

namespace charcoal::testing {

inline constexpr const char* kCompiledInside = "compiled inside:";

struct DocCodeUnit {
    std::string fileName; // "docs_integration.md_143.cpp"
    std::string language; // what the compiler's -x takes: "c++" or "c"
    std::string source;
};

// Whether the block is code this test compiles (cpp, c++ or c).
bool isCode(const DocBlock& block);
DocCodeUnit wrapBlock(const DocBlock& block);

} // namespace charcoal::testing
