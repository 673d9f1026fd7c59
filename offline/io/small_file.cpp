#include "offline/io/small_file.h"

#include "charcoal/error.h"
#include "offline/io/regular_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace charcoal::io {

std::string readSmallFile(const std::filesystem::path& path, const std::string& name, std::uintmax_t maxBytes,
                          const std::string& limit) {
    requireRegularFile(path, name, "a JSON file");
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) throw Error(name + ": " + error.message());
    if (size > maxBytes)
        throw Error(name + " is " + std::to_string(size) + " bytes, more than the " +
                    std::to_string(maxBytes >> 20) + " MiB " + limit);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open the " + name + ": " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error("cannot read the " + name);
    return text.str();
}

} // namespace charcoal::io
