#include "offline/io/quoted.h"

namespace charcoal::io {

std::string quoted(const std::filesystem::path& path) {
    // Appended, not "'" + path.string() + "'": GCC 12 warns falsely of overlapping copies (-Wrestrict)
    // wherever that expression is inlined.
    std::string out = "'";
    out += path.string();
    out += "'";
    return out;
}

} // namespace charcoal::io
