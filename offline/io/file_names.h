// offline/io/file_names.h — what a file's name says it is.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace charcoal::io {

// The name's extension, dot included, in lower case (".PNG" and ".png" both ".png"; "" without one): the
// output and input types are decided by it, whatever the case the user typed.
inline std::string lowercaseExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

} // namespace charcoal::io
