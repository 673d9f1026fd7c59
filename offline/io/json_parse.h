// offline/io/json_parse.h — JSON text to a document, for the files we read (presets, camera tracks): every
// error nlohmann-json can raise while parsing becomes one message, "not JSON: <what is wrong, where>". Not
// only parse_error: a number beyond a double (1e400) is an out_of_range, which the fuzzer found escaping a
// reader that caught parse_error alone. Nor any depth: a document nested deeper than kMaxJsonDepth is refused
// before it is parsed (100,000 brackets in a 200 KB preset once overflowed the stack formatting the
// message about them). Header-only: its users link nlohmann_json themselves.
#pragma once

#include "charcoal/error.h"

#include <nlohmann/json.hpp>

#include <string>

namespace charcoal::io {

// Deeper than any file we read: a preset is 3 levels, a camera track 4, a Cryptomatte manifest 1.
inline constexpr int kMaxJsonDepth = 64;

// Whether `text` nests arrays and objects more than `limit` deep, brackets inside strings not counted.
inline bool nestedDeeperThan(const std::string& text, int limit) {
    int depth = 0;
    bool inString = false, escaped = false;
    for (char c : text) {
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit) return true;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return false;
}

// `Json` is nlohmann::json or nlohmann::ordered_json. Throws charcoal::Error("<context>: not JSON: ...").
template <typename Json> Json parseJson(const std::string& text, const std::string& context) {
    if (nestedDeeperThan(text, kMaxJsonDepth))
        throw Error(context + ": nested more than " + std::to_string(kMaxJsonDepth) +
                    " arrays and objects deep, where none of the files charcoal reads has more than 4");
    try {
        return Json::parse(text);
    } catch (const typename Json::exception& e) {
        std::string what = e.what(); // "[json.exception.parse_error.101] parse error at line 1, ..."
        if (size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        throw Error(context + ": not JSON: " + what);
    }
}

} // namespace charcoal::io
