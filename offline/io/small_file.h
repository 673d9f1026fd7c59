// offline/io/small_file.h — a small text file read whole (presets, camera tracks), refused by name before
// it is opened when it is not a regular file (a FIFO with no writer would block open() for ever, /dev/zero
// would never end, a directory reads as nothing) or larger than its kind of file can be.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace charcoal::io {

// `name` is how the messages name the file ("preset file 'x.json'"); `limit` ends the message that refuses a
// larger file: "<name> is N bytes, more than the M MiB <limit>" ("a track of a million frames needs").
// Throws charcoal::Error naming the file and what was wrong.
std::string readSmallFile(const std::filesystem::path& path, const std::string& name, std::uintmax_t maxBytes,
                          const std::string& limit);

} // namespace charcoal::io
