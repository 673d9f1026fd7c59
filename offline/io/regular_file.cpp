#include "offline/io/regular_file.h"

#include "charcoal/error.h"

namespace charcoal::io {

const char* specialFileKind(std::filesystem::file_type type) {
    using std::filesystem::file_type;
    switch (type) {
    case file_type::fifo:
        return "a FIFO";
    case file_type::character:
        return "a character device";
    case file_type::block:
        return "a block device";
    case file_type::socket:
        return "a socket";
    case file_type::directory:
        return "a directory";
    default:
        return nullptr;
    }
}

void requireRegularFile(const std::filesystem::path& path, const std::string& subject,
                        const std::string& expected) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found) throw Error(subject + " does not exist");
    if (error) throw Error(subject + ": " + error.message());
    if (status.type() == std::filesystem::file_type::regular) return;
    const char* kind = specialFileKind(status.type());
    throw Error(subject + " is not a regular file (it is " +
                (kind ? kind : "neither a file nor a directory") + "), expected " + expected);
}

} // namespace charcoal::io
