// offline/io/json_parse.h — JSON text to a document, for the files we read (presets, camera tracks): every
// error nlohmann-json can raise while parsing becomes one message, "not JSON: <what is wrong, where>". Not
// only parse_error: a number beyond a double (1e400) is an out_of_range, which the fuzzer found escaping a
// reader that caught parse_error alone. Header-only: its users link nlohmann_json themselves.
#pragma once

#include "charcoal/error.h"

#include <nlohmann/json.hpp>

#include <string>

namespace charcoal::io {

// `Json` is nlohmann::json or nlohmann::ordered_json. Throws charcoal::Error("<context>: not JSON: ...").
template <typename Json> Json parseJson(const std::string& text, const std::string& context) {
    try {
        return Json::parse(text);
    } catch (const typename Json::exception& e) {
        std::string what = e.what(); // "[json.exception.parse_error.101] parse error at line 1, ..."
        if (size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        throw Error(context + ": not JSON: " + what);
    }
}

} // namespace charcoal::io
